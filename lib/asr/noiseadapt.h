/* noiseadapt.h - noise-adaptive decoding: the silence and pause models
 * re-estimated on the take itself (issue 16).
 *
 * The acoustic models were trained on clean read speech, so in a booth
 * take the noise before and after the line (babble of other talkers, game
 * music) often matches a speech model better than silB/silE/sp, and the
 * forced alignment puts whole runs of vowels into it.  So, after a first
 * pass:
 *   1. the take's noise frames: the frames that the pass labelled silB,
 *      silE or sp (any silence or pause model), the first and last
 *      `edge_frames` of the take (the recorder runs before and after the
 *      line; an end is left out when the energy model below is split and
 *      its mean energy there is in the loud class: speech to the first or
 *      last sample), and, when a two-class model of the frames' log energy finds
 *      a quiet class well apart from the loud one (`energy_split` pooled
 *      standard deviations), the frames of the quiet class that lie in a
 *      stretch of quiet (`quiet_share` of the frames within `quiet_context`
 *      frames on either side quiet too: not a closure or a weak last mora
 *      among the line's loud frames);
 *   2. a Gaussian mixture (`components` diagonal Gaussians, EM, the
 *      features the model decodes: cepstra, deltas, delta energy) fitted to
 *      them, each variance at least `var_share` of those frames' variance
 *      in its dimension;
 *   3. a copy of the model whose begin and end silences (and the short
 *      pause sp with `pauses`) output
 *          (1 - weight) x their own mixture + weight x the take's mixture,
 *      the speech states' mixtures untouched;
 *   4. the frame's log energy as one more feature (Julius' models have
 *      none: MFCC_E_N_D_Z keeps only its delta, so a talker 30 dB under
 *      the line looks to them like the line itself): every Gaussian of the
 *      copy gets one more dimension, a Gaussian of the log energy fitted to
 *      the take's noise frames (the adapted silences' Gaussians, the take's
 *      own) or to its other frames (speech Gaussians, and sp's unless
 *      adapted: a pause inside the line is not as quiet as the take's
 *      noise, and given the noise's energy it took in dips between words,
 *      which moved the Julius-conformant alignment of clean speech), its log-likelihood
 *      scaled by `energy_weight` (0: no energy dimension).  Where noise and
 *      speech are equally loud (0 dB) the two Gaussians nearly agree and
 *      the term does little; where the noise is quieter it keeps the
 *      speech off the lead-in;
 *   5. the decoding again with the copy (and the features with the energy
 *      added); steps 1-5 `rounds` times (each round's noise frames from the
 *      previous round's alignment).
 * A take with fewer than `min_frames` noise frames is left as it was; a
 * round whose alignment makes loud frames silence is undone
 * (noise_adapt_plausible).
 * The model the decoders share is never written: the copy owns its
 * Gaussian arrays and its states array (and the changed states' mixtures),
 * and points into the original for the rest.  Models that score their own states (CMU Sphinx) are not
 * adapted.
 */
#ifndef IFACE_NOISEADAPT_H
#define IFACE_NOISEADAPT_H

#include <stdbool.h>
#include <stddef.h>

#include "asr/align.h"
#include "asr/hmm.h"

#define NOISE_ADAPT_COMPONENTS 4
#define NOISE_ADAPT_WEIGHT 0.5
#define NOISE_ADAPT_EDGE_FRAMES 10
#define NOISE_ADAPT_ROUNDS 2
#define NOISE_ADAPT_MIN_FRAMES 20
#define NOISE_ADAPT_VAR_SHARE 0.1
#define NOISE_ADAPT_MAX_COMPONENTS 16
#define NOISE_ADAPT_ENERGY_WEIGHT 1.0
/* quiet frames count as noise when the take's two energy classes are this
 * many standard deviations apart */
#define NOISE_ADAPT_ENERGY_SPLIT 1.0
#define NOISE_ADAPT_ENERGY_SPLIT_OFF 1e9
/* ... those of them, that is, that lie in a stretch of quiet: at least this
 * share of the frames within this many frames (10 ms: 250 ms) on either
 * side quiet too (scripts/bench-noise, doc/benchmarks.md issue 16 "end-cut") */
#define NOISE_ADAPT_QUIET_CONTEXT 25
#define NOISE_ADAPT_QUIET_SHARE 0.9
/* noise_adapt_plausible: frames a round may turn into silence unchecked,
 * and how much quieter than the phones' frames they must be (0.5: 2.2 dB) */
#define NOISE_ADAPT_MAX_LOUD_FRAMES 20
#define NOISE_ADAPT_LOUD_MARGIN 0.5
/* ... nor squeeze the phones to more than 18 a second (10 ms frames) and
 * 1.3 times the rate before (the clean recordings: 7-20 a second; 1.5 let
 * a denoised fan-noise take's round squeeze a right first pass 1.45 times,
 * to 25.7 a second: tests/unit/noiseadapt_plausible.c, doc/benchmarks.md) */
#define NOISE_ADAPT_MAX_RATE 18.0
#define NOISE_ADAPT_MAX_SQUEEZE 1.3
/* the smallest variance of a log-energy Gaussian (natural log of power) */
#define NOISE_ADAPT_ENERGY_VAR_MIN 0.25

struct noise_adapt_options {
	int components;
	double weight;
	int edge_frames;
	int rounds;
	int min_frames;
	double var_share;
	double energy_weight;
	double energy_split;    /* NOISE_ADAPT_ENERGY_SPLIT; NOISE_ADAPT_ENERGY_SPLIT_OFF: no quiet-class frames */
	int quiet_context;      /* NOISE_ADAPT_QUIET_CONTEXT */
	double quiet_share;     /* NOISE_ADAPT_QUIET_SHARE (0: every quiet frame) */
	bool pauses;            /* the short pause (sp) adapted too, not only silB/silE (default: not) */
};

void noise_adapt_options_default(struct noise_adapt_options *opt);

/* A noise-adapted copy of a model (above). */
struct noise_model {
	struct hmm_set set;     /* set->dim is the original's, + 1 with the energy */
	float *frames;          /* the features the copy decodes (with the energy), or NULL: the original's */
	int *changed;           /* the silence and pause states given new mixtures */
	size_t nchanged;
	size_t noise_frames;    /* frames the take's mixture was fitted to */
};

/* Whether set can be adapted (its states are Gaussian mixtures of its own). */
bool noise_adapt_supported(const struct hmm_set *set);
/* Step 1 from a pass's result r over nframes frames and their log
 * energies (energy: one a frame): mark[t] for the take's noise frames;
 * returns how many.  The model steps 2-4 fit is a function of mark alone
 * (with the same frames, energies and options): a round whose noise frames
 * are the last round's decodes the same model again. */
size_t noise_adapt_frames(const struct hmm_set *set, const float *energy, size_t nframes,
                          const struct align_result *r, const struct noise_adapt_options *opt, bool *mark);
/* Steps 2-4 from the noise frames mark (noise_adapt_frames) of nframes
 * frames of set->dim values and their log energies:
 * fills *out and returns true, or returns false (out untouched) when the
 * take has fewer than opt->min_frames noise frames or set has no silence. */
bool noise_adapt_model(const struct hmm_set *set, const float *frames, const float *energy, size_t nframes,
                       const bool *mark, const struct noise_adapt_options *opt, struct noise_model *out);
void noise_model_free(struct noise_model *m);
/* Whether a round's result `after` may replace `before`: false when the
 * frames it newly labels as silence or pause (more than
 * NOISE_ADAPT_MAX_LOUD_FRAMES of them) are on average no more than
 * NOISE_ADAPT_LOUD_MARGIN (natural log of frame energy) quieter than the
 * frames it gives to phones: the take's noise model has then taken in the
 * line itself (a line cut at its first or last sample, a sentence whose
 * noise frames held speech), and the round is undone; so is a round that
 * squeezes the phones (NOISE_ADAPT_MAX_RATE, NOISE_ADAPT_MAX_SQUEEZE). */
bool noise_adapt_plausible(const struct hmm_set *set, const float *energy, size_t nframes,
                           const struct align_result *before, const struct align_result *after);

#endif
