/* timeline.h - which frames a render makes and the shape weights of each:
 * frame n shows time n/fps; mouth weights come from the key stream
 * (keys_at, linear between keys), expressions are constant, and a blink
 * shape (if the character has one) closes the eyes now and then on a fixed,
 * natural-looking rhythm.
 */
#ifndef IFACE_TIMELINE_H
#define IFACE_TIMELINE_H

#include <stdbool.h>

#include "render/character.h"
#include "streams/keys.h"

struct timeline {
	double fps;
	long first, last;                /* frame numbers, inclusive */
	const struct key_seq *keys;
	int key_shape[MAX_SHAPES];       /* character shape of each key-stream shape */
	float constant[MAX_SHAPES];      /* expression weights per character shape */
	int blink;                       /* character shape, or -1 */
	int nshapes;
};

/* Frames from start to end seconds (end < 0: the length of the audio when
 * audio_duration > 0, else up to and including the last key).  Dies naming
 * a key-stream shape the character lacks. */
void timeline_init(struct timeline *tl, const struct character *ch, const struct key_seq *keys,
                   double fps, double start, double end, double audio_duration, bool blink);
/* "NAME" or "NAME:WEIGHT" (--expression): set a constant weight; dies if
 * the character has no such shape. */
void timeline_expression(struct timeline *tl, const struct character *ch, const char *spec);
/* The weights of frame n, one per character shape. */
void timeline_weights(const struct timeline *tl, long n, float *w);
/* The weights of the first frame from start with no key at all (the mouth
 * closed, the expressions held, the first frame's blink): what a renderer
 * waiting for its keys draws beforehand (render_job_prestart). */
void timeline_rest_weights(const struct character *ch, double fps, double start, bool blink,
                           const char *const *expressions, int nexpressions, float *w);
/* The blink weight at time t (0 open, 1 closed). */
double blink_weight(double t);

#endif
