/* align.h - Viterbi forced alignment of feature frames to a phone sequence.
 *
 * The graph (per model): [begin silence] p1 p2 ... pn [end silence], where
 * the silences (silB/silE, or sil/SIL) are optional, and every "|" in the
 * sequence is an optional short pause (sp) with an arc around it, whether
 * or not the model's pause HMM has a skip transition of its own.  With a
 * context-dependent model (logical names "l-p+r"), each phone takes its
 * triphone through the model's logical list, falling back to "p+r", "l-p"
 * and "p" when a context is not listed; silences and pauses are context
 * free and do not count as context (a phone after the begin silence is
 * "p+r").
 *
 * The search is a time-synchronous Viterbi over the emitting states, laid
 * out left to right, with a beam: states more than `beam` below the best
 * of the frame are dropped, and back-pointers are kept only for the band
 * of active states of each frame (2 bytes a state), so memory follows the
 * beam, not the length of the recording times the transcript.  When no path
 * reaches the end the beam is doubled and the search run again; after the
 * last width the frames are split evenly over the phones within the
 * speech (energy-guided) and a warning says so.  Never "search failed".
 *
 * Scores: natural-log acoustic likelihoods.  total = best path score
 * (acoustic + transitions); each phone gets the mean acoustic
 * log-likelihood per frame of its frames.
 */
#ifndef IFACE_ALIGN_H
#define IFACE_ALIGN_H

#include <stdbool.h>
#include <stddef.h>

#include "hmm.h"

struct align_seg {
	char name[16];       /* phone as given (silB, sp, silE for the added ones) */
	char model[32];      /* HMM used (logical name) */
	long first, frames;  /* frames [first, first+frames) */
	double score;        /* mean acoustic log-likelihood per frame */
};

struct align_result {
	struct align_seg *segs;
	size_t count;
	double total;        /* total path log-likelihood */
	double acoustic;     /* acoustic part of total */
	double lm;           /* free mode (freedecode.h): log P of the units entered, unweighted */
	bool fallback;       /* energy-guided even split, not a Viterbi path */
	double beam_used;
	size_t peak_bytes;   /* back-pointer memory of the search */
};

struct align_options {
	double beam;         /* initial beam, natural log (default 600) */
	int retries;         /* beam doublings before the fallback (default 3) */
};

/* The fewest frames the sequence needs (mandatory phones only). */
long align_min_frames(const struct hmm_set *set, const char *const *phones, size_t n);

/* Check that every phone of the sequence has an HMM in set; dies (exit 2)
 * naming the first that has none. */
void align_check_phones(const struct hmm_set *set, const char *const *phones, size_t n);

/* Align nframes frames of set->dim values to phones ("|" = optional pause).
 * energy (per frame log energy, may be NULL) guides the fallback. */
void align_run(const struct hmm_set *set, const float *frames, size_t nframes,
               const char *const *phones, size_t n, const float *energy,
               const struct align_options *opt, struct align_result *out);
void align_result_free(struct align_result *r);

#endif
