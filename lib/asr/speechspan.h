/* speechspan.h - where the line is in a booth take, from its level
 * envelope: a prior that keeps the forced alignment's phones off the
 * lead-in and the tail (issue 16).
 *
 * In a booth take the target talker is the one close to the microphone:
 * at 10 and 5 dB the line is 14-20 dB louder at its peaks than the babble
 * of other talkers around it, yet babble frames score better as speech
 * phones than as silB/silE, and the alignment spreads the transcript over
 * the noise before and after the line.  The take's level envelope says
 * where the line is:
 *   1. the envelope: each frame's power averaged over the `smooth` frames
 *      either side (log of the mean of exp(energy));
 *   2. the noise level N: its SPEECH_SPAN_NOISE_QUANTILE quantile (the
 *      recorder runs 0.3-1.5 s before and after the line); the line's
 *      level P: its SPEECH_SPAN_PEAK_QUANTILE quantile (both over the
 *      frames that are not digital silence);
 *   3. when P - N is at least `min_contrast` (natural log of power), the
 *      loud frames are those whose envelope is at least `level` of the way
 *      from N to P (`end_level` for the core below) and at most
 *      SPEECH_SPAN_MAX_DEPTH under P, and the span
 *      runs from the first loud frame to the last (a burst of babble as
 *      loud widens it: the phones' prior then does less, never more); the
 *      line's core: the runs of loud frames (runs less than
 *      SPEECH_SPAN_GAP apart: one run) are weighed by their loudness over
 *      that level (the sum of envelope - level), and the core runs from
 *      the first to the last run with at least SPEECH_SPAN_CORE_SHARE of
 *      the loudest run's (the line's phrases, not the short bursts of
 *      babble around them);
 *   4. the cost of a phone frame: 0 within the span widened by
 *      `lead_margin` seconds before it and `tail_margin` after (a line's
 *      first and last morae are often no louder than the babble: a
 *      devoiced "su", a weak "i"), rising linearly over `ramp` seconds to
 *      `weight` (natural log, per frame) beyond.
 *   5. the cost of an end silence (silE) frame: `end_weight` x `weight` on
 *      a loud frame of the core (its envelope and its own energy over the
 *      level), else 0: the line's loud frames are not the take's silence
 *      (the noise-adapted end silence otherwise took in a sentence's last
 *      words).  The begin silence pays nothing: a loud sound effect in the
 *      lead-in, as loud as the line, then pulled the phones into it, and
 *      the line's start was rarely cut.
 * The decoder (align_options.phone_cost, end_cost) subtracts the costs
 * from the score of the phone and end-silence states at that frame;
 * silB and the pauses (sp) pay nothing.
 * Where the noise is as loud as the line (0 dB) the contrast is small and
 * no prior is made; on a clean take the span covers the speech with room to
 * spare, so the alignment does not move.
 */
#ifndef IFACE_SPEECHSPAN_H
#define IFACE_SPEECHSPAN_H

#include <stdbool.h>
#include <stddef.h>

#define SPEECH_SPAN_WEIGHT 30.0
#define SPEECH_SPAN_LEVEL 0.5
#define SPEECH_SPAN_END_LEVEL 0.5
#define SPEECH_SPAN_SMOOTH 2
/* 10 dB as a natural log of power */
#define SPEECH_SPAN_MIN_CONTRAST 2.302585
#define SPEECH_SPAN_LEAD_MARGIN 0.25
#define SPEECH_SPAN_TAIL_MARGIN 0.8
#define SPEECH_SPAN_RAMP 0.2
#define SPEECH_SPAN_END_WEIGHT 1.0
/* loud frames are at most this far under the peak (30 dB), whatever the
 * noise level */
#define SPEECH_SPAN_MAX_DEPTH 6.907755
/* frames within this of the take's least energy are digital silence,
 * left out of the levels (a take padded with zeros: its room tone is as
 * far above them as the line) */
#define SPEECH_SPAN_DIGITAL_SILENCE 0.01
#define SPEECH_SPAN_NOISE_QUANTILE 0.2
#define SPEECH_SPAN_PEAK_QUANTILE 0.95
/* step 3: loud runs less than this apart (seconds) are one; a run with
 * less than this share of the loudest run's loudness is not the line */
#define SPEECH_SPAN_GAP 0.3
/* step 3: a run with this share of the loudest run's loudness is the line's */
#define SPEECH_SPAN_CORE_SHARE 0.25
/* fewer frames than this: no prior (a take shorter than 0.3 s) */
#define SPEECH_SPAN_MIN_FRAMES 30

struct speech_span_options {
	double weight;          /* the cost beyond the ramp (0: no prior) */
	double level;           /* loud: this share of the way from noise to peak */
	int smooth;             /* frames each side of the envelope's mean */
	double min_contrast;    /* peak - noise needed for a prior (natural log of power) */
	double lead_margin, tail_margin, ramp;   /* seconds */
	double end_weight;      /* the end silence's cost on a loud frame of the core, x weight */
	double end_level;       /* the core's loud frames: this share of the way from noise to peak */
};

void speech_span_options_default(struct speech_span_options *opt);

struct speech_span {
	bool found;             /* a prior was made (cost non-NULL) */
	size_t first, last;     /* the loud frames' span [first, last] */
	size_t core_from, core_to;   /* the line's core [core_from, core_to] */
	double noise, peak;     /* N and P (natural log of power) */
	float *cost;            /* per phone frame, >= 0; NULL when !found */
	float *end_cost;        /* per end silence frame, >= 0; NULL when !found */
};

/* The span and its costs from the nframes frames' log energies (energy:
 * natural log of each frame's power; frame_rate frames a second).
 * Fills *out; out->found is false (and cost NULL) for a take too short,
 * one whose contrast is under opt->min_contrast, or weight 0. */
void speech_span_find(const float *energy, size_t nframes, double frame_rate, const struct speech_span_options *opt,
                      struct speech_span *out);
void speech_span_free(struct speech_span *s);

#endif
