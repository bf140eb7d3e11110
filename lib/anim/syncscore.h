/* syncscore.h - the lip-sync accuracy metric of doc/design.md
 * "Measuring" (paper §3.1), shared by the aligner's and the denoiser's
 * benchmarks (tool: iface-syncscore; their noisy test material is
 * audio/mixnoise.h's).
 *
 * Metric: for each vowel of the reference, onset error = estimated onset
 * minus reference onset; correct when the error lies in [-125 ms, +45 ms]
 * (the mouth may lead the sound by 125 ms or lag it by 45 ms, ITU-R
 * BT.1359).  Also the mean absolute error and the share within +-20 ms.
 * Vowels are matched by a longest-common-subsequence alignment of the two
 * vowel sequences (so one inserted or missing vowel does not shift all the
 * others); reference vowels without a match count as errors of +-infinity
 * (incorrect, left out of the MAE).
 *
 * Also the paper's free-mode measure (§6.1, Tables 5-6: "phone alignment
 * accuracy by the detection limit", vowels only): (N - I - D - S) / N,
 * where a reference vowel is right only when it is mapped to an estimated
 * vowel of the same quality whose onset error is in the window above; any
 * other mapped pair is a substitution, an unmapped reference vowel a
 * deletion, an unmapped estimated one an insertion, and the mapping is the
 * one that maximises the accuracy (a minimum-cost edit alignment, every
 * error costing 1).  Unlike correct-%, it charges inserted vowels, so it
 * can be negative.
 */
#ifndef IFACE_SYNCSCORE_H
#define IFACE_SYNCSCORE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "streams/phonemes.h"

#define SYNC_LEAD_MS 125.0
#define SYNC_LAG_MS 45.0
#define SYNC_TIGHT_MS 20.0

struct sync_stats {
	size_t vowels;       /* reference vowels */
	size_t matched;      /* with a matching estimated vowel */
	size_t correct;      /* error in [-125, +45] ms */
	size_t tight;        /* |error| <= 20 ms */
	double sum_abs_ms;   /* over matched vowels */
	size_t subs, dels, ins;   /* the paper's errors (above) */
};

/* a i u e o and the long a: i: u: e: o: (Julius), plus "-" is not one. */
bool sync_is_vowel(const char *phone);
/* Add the vowel onsets of est against ref to acc; with detail, one line per
 * reference vowel ("ref_onset est_onset error_ms phone"); with errors, one
 * line per edit of the paper's alignment, in time order:
 * "OP ref_onset est_onset error_ms ref_vowel est_vowel ref_before
 * est_before", OP C (right), S (substituted: another vowel, or the same
 * outside the window), D (deleted), I (inserted), "-" for what an edit
 * lacks, the before fields the phone before each vowel in its stream
 * ("-" at its start). */
void sync_score(const struct phone_seq *ref, const struct phone_seq *est, struct sync_stats *acc, FILE *detail,
                FILE *errors);
double sync_correct_pct(const struct sync_stats *s);
double sync_tight_pct(const struct sync_stats *s);
double sync_mae_ms(const struct sync_stats *s);
/* The paper's (N - I - D - S) / N in %. */
double sync_accuracy_pct(const struct sync_stats *s);

#endif
