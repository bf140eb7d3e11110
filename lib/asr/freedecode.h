/* freedecode.h - phoneme recognition without a transcript (iface-align
 * --free, paper §6.1): a time-synchronous Viterbi search, by token passing,
 * over the acoustic model's phone HMMs (context-free, or triphones across
 * morae) connected by the syllable grammar of phonegrammar.h.
 *
 * Network (free_net_build, once per model and grammar, shared by every
 * decoding with that model: warps, threads, the adapted second pass): the
 * phone HMMs of the grammar's units (a mora: C_V, V, N, q, or silB, silE,
 * sp), each phone taking the model's HMM for its context, "l-p+r" when the
 * logical list has it, else "l-p", "p+r", p (a monophone model: always p).
 * Contexts cross morae: l of a unit's first phone is the last phone of the
 * unit before (none after silB and sp); r of its last phone is the first
 * phone of the unit after (none before sp and silE).  A unit's last phone
 * is made once per distinct HMM over the right contexts its successors
 * give ("lasts"), and a last only leads to the units whose first phone is
 * one of its contexts (exact contexts, the default).  A two-phone unit's
 * first phone ("head") is made once per distinct HMM over its left
 * contexts, and every head of the unit leads into every one of its lasts
 * (whose HMMs do not depend on the left context): the unit is a small
 * graph, not a copy per pair of contexts (48,902 copies of the segmentation
 * kit's PTM model's units became 10,080 HMMs, and the search 3-4 times
 * cheaper, the same phones on the test set).  A one-phone unit's lasts
 * depend on both contexts: a set per left context (sets that come out the
 * same shared).  With pseudo_contexts a unit has one last, whose states
 * score the mean of the best 3 of the states of the HMMs of all its right
 * contexts (Julius' pseudo-phones of its first pass, "-iwcd1 best 3").
 * A token that leaves unit p at frame t-1 enters unit q at frame t with
 *     lm_weight * log P(q | p) + penalty
 * added to its score (penalty < 0 is the insertion penalty, per mora),
 * where P(q | p) is the grammar's (-INFINITY: no arc), and vowel_penalty
 * more when q is a vowel alone (V).  Each frame that a token stays in a
 * state of a phone (not a silence or pause) past stay_cap frames costs
 * ALIGN_DURATION_PENALTY, the stay counted on the token's path (as forced
 * alignment's duration prior, align.h, counts it; its cap there comes
 * from the transcript, here it is fixed).  The path starts in
 * silB at frame 0 and must leave silE at the last frame (when pruning or a
 * too-short input leaves no such path, the best token of any unit is
 * taken).  Pruning: every frame, states more than `beam` below the best are
 * dropped, and of the phone HMMs that hold tokens only the max_active with
 * the best tokens keep them (histogram pruning, FREE_DEFAULT_MAX_ACTIVE);
 * an exit is only propagated when it is within the beam; only HMMs holding
 * tokens or entered are visited, and likelihoods are computed only for
 * states that hold a token.  Tied states (the PTM model) score the
 * FREE_TMIX likeliest gaussians of their codebook, found exactly.
 * Back-pointers are unit-level records (the last left, the head come
 * through, last frame, the first frame of its last phone, acoustic scores,
 * previous record), made only for exits that won an entry: a few per
 * frame.
 *
 * The result is an align_result (align.h), so that iface-align writes it
 * as it writes a forced alignment: total = path score including the
 * language-model and penalty terms, acoustic = its acoustic part, lm =
 * its sum of log P(q | p) (unweighted) over the units entered, each phone's
 * score = its mean acoustic log-likelihood per frame.
 */
#ifndef IFACE_FREEDECODE_H
#define IFACE_FREEDECODE_H

#include <stdbool.h>
#include <stddef.h>

#include "asr/align.h"
#include "asr/hmm.h"
#include "asr/phonegrammar.h"

/* Defaults chosen on the tuning set (scripts/bench-free --tune, man/iface-align.1). */
#define FREE_DEFAULT_BEAM 150.0           /* context-free models, and pseudo_contexts */
#define FREE_DEFAULT_BEAM_EXACT 80.0      /* models with triphones or biphones, exact contexts */
#define FREE_DEFAULT_LM_WEIGHT 4.0        /* context-free (monophone) models */
#define FREE_DEFAULT_LM_WEIGHT_CD 6.0     /* models with triphones or biphones */
#define FREE_DEFAULT_PENALTY 0.0
#define FREE_DEFAULT_MAX_ACTIVE 250       /* phone HMMs holding tokens a frame, at most */
/* A phone state's stay past FREE_DEFAULT_STAY_CAP frames costs
 * ALIGN_DURATION_PENALTY (align.h) a frame, and a mora that is a vowel
 * alone (V) FREE_DEFAULT_VOWEL_PENALTY more than --penalty: chosen on the
 * tuning set by the paper's measure (doc/benchmarks.md, issue 17), where
 * most insertions were vowels after vowels and most deletions a short
 * vowel swallowed by a long phone beside it. */
#define FREE_DEFAULT_STAY_CAP 6
#define FREE_DEFAULT_VOWEL_PENALTY (-24.0)
/* A tied state (the PTM model) scores the FREE_TMIX likeliest gaussians of
 * its codebook, found exactly: every component gave the same phones on the
 * test set, Julius' beam Gaussian pruning (forced alignment's, for its
 * conformance) lost 6 points on espeak-ng speech. */
#define FREE_TMIX 4

struct free_options {
	double beam;          /* natural log; <= 0: the model's default */
	double lm_weight;     /* scale of log P(q | p); < 0: the model's default */
	double penalty;       /* natural log added at every phone entry */
	bool pseudo_contexts; /* pseudo-phones for the right context instead of a node per HMM */
	int max_active;       /* at most this many phone HMMs hold tokens a frame; 0: the beam alone */
	int stay_cap;         /* a phone state's stay past this many frames costs; 0: free */
	double vowel_penalty; /* natural log added at every entry of a vowel-alone mora, on top of penalty */
};

void free_options_default(struct free_options *opt);
/* The language-model weight opt gives for the model: its own, or the
 * default for a context-free or a context-dependent model. */
double free_lm_weight(const struct free_options *opt, const struct hmm_set *set);
/* The beam opt gives for the model: its own, or the default. */
double free_beam(const struct free_options *opt, const struct hmm_set *set);
/* The score that compares decodings of one input by several models, each
 * with its own default weight: r's total (from a decoding of set with opt)
 * as if its language-model log probability (r->lm) had weight lmw. */
double free_compare_score(const struct align_result *r, const struct free_options *opt, const struct hmm_set *set,
                          double lmw);

/* Dies (exit 2, naming the model) when the model lacks silB, silE or a vowel. */
void free_check_model(const struct hmm_set *set);

/* The search network of a model and grammar (its structure only: a copy
 * of the model with other means, mllr.h's, decodes with it too; both must
 * outlive it).  Read-only while decoding, so decoders in several threads
 * share one; opt: only its pseudo_contexts is used. */
struct free_net;
struct free_net *free_net_build(const struct hmm_set *set, const struct phone_grammar *g, const struct free_options *opt);
void free_net_free(struct free_net *net);

/* Recognise nframes frames of set->dim values with net (built for set, or
 * for the model set is an adapted copy of). */
void free_decode(const struct hmm_set *set, const struct free_net *net, const float *frames, size_t nframes,
                 const struct free_options *opt, struct align_result *out);

#endif
