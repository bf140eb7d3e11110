/* params.c - the tuning page's settings and where each goes (params.h). */
#include "booth/params.h"

#include <math.h>

const struct booth_param booth_params[BOOTH_NPARAMS] = {
	{ "lead", "iface-visemes", "Lead", "the mouth starts to open this long before the first sound after a silence",
	  "ms", 0, 1000, 300, true, false },
	{ "release", "iface-visemes", "Release", "the mouth is closed this long after the last sound before a silence",
	  "ms", 0, 1000, 300, true, false },
	{ "min-frames", "iface-visemes", "Min frames",
	  "mouth shapes at least this many frames apart, every key on a frame (0: the phones' own times)", "frames", 0, 10, 10,
	  false, true },
	{ "cut", "iface-stylize", "Cut", "removes this share of the inner keys, fastest mouth first", "%", 0, 100, 100, true, false },
	{ "power", "iface-stylize", "Power", "scales the mouth toward the loudness of the voice", "%", 0, 100, 100, true, false },
	{ "decay", "iface-stylize", "Decay", "makes each key lag toward the previous pose", "%", 0, 100, 100, true, false },
};

double booth_param_default(int i)
{
	if (i == BOOTH_LEAD)
		return VISEMES_DEFAULT_LEAD_MS;
	if (i == BOOTH_RELEASE)
		return VISEMES_DEFAULT_RELEASE_MS;
	if (i == BOOTH_MIN_FRAMES)
		return VISEMES_DEFAULT_MIN_FRAMES;
	return stylize_param_default(i - BOOTH_CUT);
}

/* Where the character keeps parameter i (NULL: character.conf has no key
 * for it) */
static double *field(struct character *ch, int i)
{
	switch (i) {
	case BOOTH_MIN_FRAMES: return NULL;
	case BOOTH_LEAD: return &ch->lead;
	case BOOTH_RELEASE: return &ch->release;
	case BOOTH_CUT: return &ch->cut;
	case BOOTH_POWER: return &ch->power;
	default: return &ch->decay;
	}
}

double booth_character_param(const struct character *ch, int i)
{
	const double *f = field((struct character *)ch, i);
	return f ? *f : NAN;
}

void booth_set_character_param(struct character *ch, int i, double v)
{
	double *f = field(ch, i);
	if (f)
		*f = v;
}

static double pick(const struct character *ch, const double given[BOOTH_NPARAMS], int i)
{
	double v = given[i];
	if (isnan(v) && ch)
		v = booth_character_param(ch, i);
	return isnan(v) ? booth_param_default(i) : v;
}

void booth_visemes_options(const struct character *ch, const double given[BOOTH_NPARAMS], struct visemes_options *o,
                           int *min_frames)
{
	o->lead = pick(ch, given, BOOTH_LEAD) / 1000;
	o->release = pick(ch, given, BOOTH_RELEASE) / 1000;
	*min_frames = (int)lround(pick(ch, given, BOOTH_MIN_FRAMES));
}

void booth_stylize_given(const double given[BOOTH_NPARAMS], double out[STYLIZE_NPARAMS])
{
	for (int i = 0; i < STYLIZE_NPARAMS; i++)
		out[i] = given[BOOTH_CUT + i] / 100;   /* NAN stays NAN */
}
