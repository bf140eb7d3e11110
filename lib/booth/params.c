/* params.c - the tuning page's settings and where each goes (params.h). */
#include "booth/params.h"

#include <math.h>

const struct booth_param booth_params[BOOTH_NPARAMS] = {
	{ "lead", "iface-visemes", "Lead", "the mouth starts to open this long before the first sound after a silence",
	  "ms", 0, 1000, 300 },
	{ "release", "iface-visemes", "Release", "the mouth is closed this long after the last sound before a silence",
	  "ms", 0, 1000, 300 },
	{ "cut", "iface-stylize", "Cut", "removes this share of the inner keys, fastest mouth first", "%", 0, 100, 100 },
	{ "power", "iface-stylize", "Power", "scales the mouth toward the loudness of the voice", "%", 0, 100, 100 },
	{ "decay", "iface-stylize", "Decay", "makes each key lag toward the previous pose", "%", 0, 100, 100 },
};

double booth_param_default(int i)
{
	if (i == BOOTH_LEAD)
		return VISEMES_DEFAULT_LEAD_MS;
	if (i == BOOTH_RELEASE)
		return VISEMES_DEFAULT_RELEASE_MS;
	return stylize_param_default(i - BOOTH_CUT);
}

static double *field(struct character *ch, int i)
{
	switch (i) {
	case BOOTH_LEAD: return &ch->lead;
	case BOOTH_RELEASE: return &ch->release;
	case BOOTH_CUT: return &ch->cut;
	case BOOTH_POWER: return &ch->power;
	default: return &ch->decay;
	}
}

double booth_character_param(const struct character *ch, int i)
{
	return *field((struct character *)ch, i);
}

void booth_set_character_param(struct character *ch, int i, double v)
{
	*field(ch, i) = v;
}

static double pick(const struct character *ch, const double given[BOOTH_NPARAMS], int i)
{
	double v = given[i];
	if (isnan(v) && ch)
		v = booth_character_param(ch, i);
	return isnan(v) ? booth_param_default(i) : v;
}

void booth_visemes_options(const struct character *ch, const double given[BOOTH_NPARAMS], struct visemes_options *o)
{
	o->lead = pick(ch, given, BOOTH_LEAD) / 1000;
	o->release = pick(ch, given, BOOTH_RELEASE) / 1000;
}

void booth_stylize_given(const double given[BOOTH_NPARAMS], double out[STYLIZE_NPARAMS])
{
	for (int i = 0; i < STYLIZE_NPARAMS; i++)
		out[i] = given[BOOTH_CUT + i] / 100;   /* NAN stays NAN */
}
