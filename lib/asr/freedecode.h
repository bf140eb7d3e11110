/* freedecode.h - phoneme recognition without a transcript (iface-align
 * --free, paper §6.1): a time-synchronous Viterbi search, by token passing,
 * over the acoustic model's phone HMMs (context-free, or triphones across
 * morae) connected by the syllable grammar of phonegrammar.h.
 *
 * Network: one node per unit of the grammar (a mora: C_V, V, N, q, or
 * silB, silE, sp) and left context, the unit's phone HMMs chained (exit of
 * the first into the entry of the second) with their own transitions.
 * Each phone takes the model's HMM for its context, "l-p+r" when the
 * logical list has it, else "l-p", "p+r", p (a monophone model: always p,
 * so every unit has one node).  Contexts cross morae: l of a unit's first
 * phone is the last phone of the unit before (none after silB and sp),
 * which the node fixes; r of its last phone is the first phone of the unit
 * after (none before sp and silE), which the node fixes too: it is copied
 * once per distinct HMM of its last phone, and a copy only leads to the
 * units whose first phone is one of its contexts (exact contexts, the
 * default).  With pseudo_contexts the node is made once and each of its
 * last phone's states scores the mean of the best 3 of the states of the
 * HMMs of all the right contexts the unit's successors give (Julius'
 * pseudo-phones of its first pass, "-iwcd1 best 3"): fewer nodes, but the
 * exact network under a narrower beam (FREE_DEFAULT_BEAM_EXACT) costs
 * about the same and recognises more.
 * Nodes that come out the same for several left contexts are shared.
 * A token that leaves unit p at frame t-1 enters unit q at frame t with
 *     lm_weight * log P(q | p) + penalty
 * added to its score (penalty < 0 is the insertion penalty, per mora),
 * where P(q | p) is the grammar's (-INFINITY: no arc).  The path starts in
 * silB at frame 0 and must leave silE at the last frame (when beam pruning
 * or a too-short input leaves no such path, the best token of any unit is
 * taken).  Pruning: every frame, states more than `beam` below the best are
 * dropped, and a unit's exit is only propagated when it is within the
 * beam; only nodes holding tokens or entered are visited, and likelihoods
 * are computed only for states that hold a token.
 * Back-pointers are unit-level records (node, last frame, the first frame
 * of its second phone, acoustic scores, previous record), made only for
 * exits that won an entry: a few per frame.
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

struct free_options {
	double beam;          /* natural log; <= 0: the model's default */
	double lm_weight;     /* scale of log P(q | p); < 0: the model's default */
	double penalty;       /* natural log added at every phone entry */
	bool pseudo_contexts; /* pseudo-phones for the right context instead of a node per HMM */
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

/* Recognise nframes frames of set->dim values. */
void free_decode(const struct hmm_set *set, const struct phone_grammar *g, const float *frames, size_t nframes,
                 const struct free_options *opt, struct align_result *out);

#endif
