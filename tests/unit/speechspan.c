/* tests/unit/speechspan.c - the speech-span prior (asr/speechspan.h) on
 * synthetic envelopes of 100 frames a second: babble-like noise (a level
 * that wanders by +-1, natural log of power) with a line 4 (17 dB) louder
 * from frame 120 to 300 whose first and last 10 frames are only as loud as
 * the noise's peaks.  The span is the line's loud frames, the cost is 0
 * within the margins and the weight beyond the ramp, rising in between;
 * a take whose line is as loud as its noise (0 dB), a silent one, a short
 * one and weight 0 get no prior; speech from the first frame costs
 * nothing there; a burst of noise as loud as the line widens the span;
 * digital silence after the noise is left out of the levels. */
#include <math.h>
#include <stdlib.h>

#include "asr/speechspan.h"
#include "check.h"

enum { T = 500, FROM = 120, TO = 300, RATE = 100 };

/* the noise's level at frame t: a slow wander within +-1 */
static float noise_level(size_t t)
{
	return (float)(10 + sin(0.21 * (double)t) * cos(0.037 * (double)t));
}

static void take(float *e, size_t n, double line_gain, size_t from, size_t to)
{
	for (size_t t = 0; t < n; t++) {
		e[t] = noise_level(t);
		if (t >= from && t < to) {
			/* the line's first and last 10 frames: weak morae */
			bool weak = t < from + 10 || t + 10 >= to;
			float line = (float)(10 + (weak ? 1 : line_gain));
			e[t] = (float)log(exp(e[t]) + exp(line));
		}
	}
}

int main(void)
{
	struct speech_span_options opt;
	speech_span_options_default(&opt);
	float e[T];
	struct speech_span s;

	take(e, T, 4, FROM, TO);
	speech_span_find(e, T, RATE, &opt, &s);
	CHECK("a line 17 dB over babble: a prior", s.found && s.cost);
	CHECK("its span starts in the line's first 12 frames", s.found && s.first >= FROM && s.first <= FROM + 12);
	CHECK("and ends in its last 12", s.found && s.last + 12 >= TO - 1 && s.last <= TO);
	if (s.found) {
		double lead = opt.lead_margin * RATE, tail = opt.tail_margin * RATE, ramp = opt.ramp * RATE;
		CHECK("no cost within the span", s.cost[(s.first + s.last) / 2] == 0 && s.cost[s.first] == 0 && s.cost[s.last] == 0);
		CHECK("no cost within the lead margin", s.cost[s.first - (size_t)lead] == 0);
		CHECK("no cost within the tail margin", s.cost[s.last + (size_t)tail] == 0);
		CHECK("the full weight before the margin and ramp", s.cost[0] == (float)opt.weight);
		CHECK("the full weight after them", s.cost[T - 1] == (float)opt.weight);
		size_t mid = s.last + (size_t)(tail + ramp / 2);
		CHECK("half the weight half-way up the ramp", fabs(s.cost[mid] - opt.weight / 2) < 0.1 * opt.weight);
		CHECK("the noise level near the noise's", s.noise > 8.5 && s.noise < 11);
		CHECK("the peak near the line's", s.peak > 13.5 && s.peak < 14.5);
	}
	speech_span_free(&s);
	CHECK("freed", s.cost == NULL && !s.found);

	take(e, T, 0.3, FROM, TO);
	speech_span_find(e, T, RATE, &opt, &s);
	CHECK("a line as loud as the babble: no prior", !s.found && s.cost == NULL);
	speech_span_free(&s);

	for (size_t t = 0; t < T; t++)
		e[t] = 3;
	speech_span_find(e, T, RATE, &opt, &s);
	CHECK("a silent take: no prior", !s.found);
	speech_span_free(&s);

	take(e, T, 4, FROM, TO);
	speech_span_find(e, SPEECH_SPAN_MIN_FRAMES - 1, RATE, &opt, &s);
	CHECK("a take shorter than the least: no prior", !s.found);
	speech_span_find(e, 0, RATE, &opt, &s);
	CHECK("an empty take: no prior", !s.found);
	struct speech_span_options off = opt;
	off.weight = 0;
	speech_span_find(e, T, RATE, &off, &s);
	CHECK("weight 0: no prior", !s.found);

	take(e, T, 4, 0, TO);
	speech_span_find(e, T, RATE, &opt, &s);
	CHECK("speech from the first frame: the span from it", s.found && s.first <= 12 && s.cost[0] == 0);
	speech_span_free(&s);

	take(e, T, 4, FROM, TO);
	for (size_t t = 20; t < 40; t++)
		e[t] = 14;
	speech_span_find(e, T, RATE, &opt, &s);
	CHECK("a burst as loud as the line widens the span", s.found && s.first <= 20 && s.cost[20] == 0);
	speech_span_free(&s);
	take(e, T, 4, FROM, TO);
	for (size_t t = 350; t < T; t++)
		e[t] = -5;   /* digital silence: every frame at the take's least energy */
	speech_span_find(e, T, RATE, &opt, &s);
	CHECK("digital silence is left out of the noise level", s.found && s.noise > 8.5);
	CHECK("and the room tone before it is not the line", s.found && s.last <= TO);
	speech_span_free(&s);
	return CHECK_DONE();
}
