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
 * Duration prior: a phone state's self-loop is free for the first `cap`
 * frames of a stay and costs ALIGN_DURATION_PENALTY (log) for each frame
 * after, where cap = rate x (frames of the recording / emitting states of
 * the transcript's phones), at least ALIGN_DURATION_MIN frames: the HMM's
 * geometric duration gets a steep tail past a few times the utterance's
 * mean, so that a stretch of noise that one state happens to match better
 * than the speech cannot hold the path there for half a second while the
 * phones after it are squeezed to their minimum (issue 4: at 0 dB a vowel
 * stayed 0.4 s over the next five morae).  Silences and pauses are free.
 * The length of a stay is that of the state's survivor (the best path into
 * it), so the cap is applied on the Viterbi path, not summed over paths.
 *
 * Scores: natural-log acoustic likelihoods.  total = best path score
 * (acoustic + transitions); each phone gets the mean acoustic
 * log-likelihood per frame of its frames.
 */
#ifndef IFACE_ALIGN_H
#define IFACE_ALIGN_H

#include <stdbool.h>
#include <stddef.h>

#include "asr/hmm.h"

/* The duration prior (see above): default rate, the cap's least value in
 * frames, and the log penalty of each frame past it. */
#define ALIGN_DEFAULT_DURATION 4.0
#define ALIGN_DURATION_MIN 6
#define ALIGN_DURATION_PENALTY 2.0
/* The search's initial beam (natural log; doubled on each retry): wide
 * enough that the Viterbi path is Julius 4.6's on the recordings measured
 * (a beam of 200 changed 8 of 30 decodings: doc/benchmarks.md). */
#define ALIGN_DEFAULT_BEAM 600.0

/* The names of the silence and pause models a set may have: the
 * silences of the ends first (silB, silE, and sil/SIL of models that have
 * no silB/silE: ALIGN_EDGE_SILENCES of them), then the short pause sp;
 * NULL-terminated.  The one list of them (the graph below, the noise
 * adaptation, MLLR's regression classes, the booth's pauses). */
#define ALIGN_EDGE_SILENCES 4
extern const char *const align_silence_names[];
/* Whether name is one of align_silence_names. */
bool align_silence_name(const char *name);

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
	int duration_cap;    /* the duration prior's cap in frames (0: none) */
};

struct align_options {
	double beam;         /* initial beam, natural log (<= 0: ALIGN_DEFAULT_BEAM) */
	int retries;         /* beam doublings before the fallback (default 3) */
	double duration;     /* the duration prior's rate: 0 the default
	                      * (ALIGN_DEFAULT_DURATION), < 0 none */
	const float *phone_cost;   /* per frame (nframes of them), subtracted from
	                            * every phone state's score at that frame while
	                            * searching (silences and pauses pay nothing):
	                            * the speech-span prior (speechspan.h); NULL:
	                            * none.  The result's scores are the path's
	                            * acoustic and transition scores without it. */
	const float *end_cost;     /* the same for the end silence (not silB,
	                            * not the pauses), or NULL */
};

/* True when name is one the graph gives the silence it adds at the
 * beginning (at_end false: silB, or sil, SIL, sp where the model has no
 * silB) or at the end (silE, ...) of the sequence. */
bool align_edge_silence(const char *name, bool at_end);

/* The fewest frames the sequence needs (mandatory phones only). */
long align_min_frames(const struct hmm_set *set, const char *const *phones, size_t n);

/* Check that every phone of the sequence has an HMM in set; dies (exit 2)
 * naming the first that has none. */
void align_check_phones(const struct hmm_set *set, const char *const *phones, size_t n);
/* With a context-dependent set (triphones): how many phones of the
 * sequence have a context that its logical list lacks (l-p+r, or p+r and
 * l-p at the ends; the context skips pauses), each aligned with the first
 * of p+r, l-p, p and any HMM with centre p that the set has instead.  The
 * first such context and its stand-in into missing and used (32 bytes
 * each).  0 for a monophone set. */
size_t align_missing_contexts(const struct hmm_set *set, const char *const *phones, size_t n, char *missing,
                              char *used);

/* Align nframes frames of set->dim values to phones ("|" = optional pause).
 * energy (per frame log energy, may be NULL) guides the fallback. */
void align_run(const struct hmm_set *set, const float *frames, size_t nframes,
               const char *const *phones, size_t n, const float *energy,
               const struct align_options *opt, struct align_result *out);
void align_result_free(struct align_result *r);

#endif
