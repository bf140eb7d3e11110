/* tests/unit/noiseadapt_plausible.c - the guard of the noise adaptation
 * (noise_adapt_plausible, noiseadapt.h) against rounds that squeeze the
 * line's phones between a grown begin and end silence.  The case is the
 * one bench-noise found (seed 4, a 9-second Common Voice sentence under
 * fan noise at 0 dB, denoised): a right first pass of 107 phones at 17.7 a
 * second, then a round at 25.7 a second (1.45 times faster) whose silences
 * took 1.7 s of the line's start and 2.2 s of its end; it must be refused.
 * A round that pulls a spread first pass together to a normal rate, and one
 * a little faster than its first pass, must be kept.  The segmentation
 * kit's monophone model gives the silence models' names. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "asr/acmodel.h"
#include "asr/noiseadapt.h"
#include "check.h"

#define NFRAMES 935
#define NPHONES 107

/* silB over [0, start), the phones evenly over [start, end), silE after */
static void squeeze_result(struct align_result *r, long start, long end)
{
	memset(r, 0, sizeof *r);
	r->segs = calloc(NPHONES + 2, sizeof *r->segs);
	r->count = NPHONES + 2;
	snprintf(r->segs[0].name, sizeof r->segs[0].name, "silB");
	r->segs[0].first = 0;
	r->segs[0].frames = start;
	for (int i = 0; i < NPHONES; i++) {
		struct align_seg *g = &r->segs[1 + i];
		long a = start + (end - start) * i / NPHONES, b = start + (end - start) * (i + 1) / NPHONES;
		snprintf(g->name, sizeof g->name, "a");
		snprintf(g->model, sizeof g->model, "a");
		g->first = a;
		g->frames = b - a;
	}
	struct align_seg *e = &r->segs[NPHONES + 1];
	snprintf(e->name, sizeof e->name, "silE");
	e->first = end;
	e->frames = NFRAMES - end;
}

/* the frames that the round makes silence are quiet (the loudness test
 * lets them through), the others as loud as speech */
static bool judged(const struct hmm_set *set, long s0, long e0, long s1, long e1)
{
	float energy[NFRAMES];
	for (long t = 0; t < NFRAMES; t++)
		energy[t] = (t >= s0 && t < s1) || (t >= e1 && t < e0) ? -2.0f : 0.0f;
	struct align_result before, after;
	squeeze_result(&before, s0, e0);
	squeeze_result(&after, s1, e1);
	bool ok = noise_adapt_plausible(set, energy, NFRAMES, &before, &after);
	free(before.segs);
	free(after.segs);
	return ok;
}

int main(void)
{
	struct hmm_set set;
	char *list = acmodel_load_source(&set, "acoustic-models/julius-segkit/hmmdefs_monof_mix16_gid.binhmm", NULL);
	/* 107 phones over 6.03 s, then over 4.17 s (17.7 -> 25.7 a second) */
	CHECK("a round squeezing the phones 1.45 times to 25.7 a second is refused",
	      !judged(&set, 90, 693, 260, 677));
	/* a spread first pass (107 over 8.0 s: 13.4 a second) pulled together
	 * to 6.0 s (17.8 a second): the line found, not squeezed */
	CHECK("a round pulling a spread pass together to 17.8 a second is kept", judged(&set, 50, 850, 150, 750));
	/* 16.2 -> 19.5 a second (1.2 times): a little faster is kept */
	CHECK("a round 1.2 times faster, to 19.5 a second, is kept", judged(&set, 90, 750, 150, 699));
	hmm_free(&set);
	free(list);
	return CHECK_DONE();
}
