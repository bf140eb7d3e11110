/* timeline.c - frames and their weights (see timeline.h). */
#include "render/timeline.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/textin.h"

void timeline_init(struct timeline *tl, const struct character *ch, const struct key_seq *keys,
                   double fps, double start, double end, double audio_duration, bool blink)
{
	memset(tl, 0, sizeof *tl);
	tl->fps = fps;
	tl->keys = keys;
	tl->nshapes = ch->nshapes;
	for (int i = 0; i < keys->nshapes; i++) {
		tl->key_shape[i] = character_shape_index(ch, keys->shapes[i]);
		if (tl->key_shape[i] < 0)
			die_input(keys->source ? keys->source : "stdin", 0,
			          "the key stream's shape '%s' is not one of character '%s' (see its character.conf 'shapes')",
			          keys->shapes[i], ch->name);
	}
	tl->blink = blink ? character_shape_index(ch, "blink") : -1;
	const double eps = 1e-9;
	tl->first = (long)ceil(start * fps - eps);
	if (end < 0 && audio_duration > 0)
		end = audio_duration;
	if (end >= 0) {
		if (end < start)
			die_usage("--end %g is before --start %g", end, start);
		/* frames whose time lies in [start, end); a single one if they are equal */
		tl->last = (long)ceil(end * fps - eps) - 1;
		if (tl->last < tl->first)
			tl->last = tl->first;
	} else {
		double t = keys->count ? keys->keys[keys->count - 1].time : 0;
		tl->last = (long)floor(t * fps + eps);
		if (tl->last < tl->first)
			tl->last = tl->first;
	}
}

void timeline_rest_weights(const struct character *ch, double fps, double start, bool blink,
                           const char *const *expressions, int nexpressions, float *w)
{
	struct key_seq none;
	struct timeline rest;
	keys_init(&none, 0, NULL);
	timeline_init(&rest, ch, &none, fps, start, -1, 0, blink);
	for (int i = 0; i < nexpressions; i++)
		timeline_expression(&rest, ch, expressions[i]);
	timeline_weights(&rest, rest.first, w);
	keys_free(&none);
}

void timeline_expression(struct timeline *tl, const struct character *ch, const char *spec)
{
	char name[64];
	double w = 1;
	const char *colon = strchr(spec, ':');
	size_t len = colon ? (size_t)(colon - spec) : strlen(spec);
	if (len >= sizeof name)
		len = sizeof name - 1;
	memcpy(name, spec, len);
	name[len] = '\0';
	if (colon && (!parse_double(colon + 1, &w) || w < 0 || w > 1))
		die_usage("--expression %s: the weight must be a number from 0 to 1", spec);
	int s = character_shape_index(ch, name);
	if (s < ch->nmouth)
		die_usage("--expression %s: character '%s' has no expression '%s' (character.conf 'expressions'%s)",
		          spec, ch->name, name, s >= 0 ? " lists expressions, 'shapes' the mouth" : "");
	tl->constant[s] = (float)w;
}

double blink_weight(double t)
{
	/* blinks 0.16 s long, every 2.7 to 5.2 s, the same for every run */
	static const double gap[] = { 3.1, 4.3, 2.7, 5.2, 3.6 };
	const double len = 0.16;
	double at = 1.8;
	for (int k = 0; at <= t; k++) {
		if (t < at + len)
			return 1 - fabs(2 * (t - at) / len - 1);
		at += gap[k % 5];
	}
	return 0;
}

void timeline_weights(const struct timeline *tl, long n, float *w)
{
	double t = n / tl->fps, kw[MAX_SHAPES];
	memcpy(w, tl->constant, sizeof(float) * tl->nshapes);
	if (tl->keys->count) {
		keys_at(tl->keys, t, kw);
		for (int i = 0; i < tl->keys->nshapes; i++)
			w[tl->key_shape[i]] = (float)kw[i];
	}
	if (tl->blink >= 0)
		w[tl->blink] = fmaxf(w[tl->blink], (float)blink_weight(t));
}
