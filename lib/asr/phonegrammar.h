/* phonegrammar.h - the language model of iface-align --free: a finite-state
 * grammar of Japanese syllable structure over the Julius phone set (paper
 * §6.1), whose units are morae, optionally weighted by a mora bigram
 * estimated from the pronunciations of the IPADIC dictionary
 * (acoustic-models/mora-bigram.txt, made by iface-train-bigram).  The
 * decoder (freedecode.h) only sees the units and the unit-to-unit log
 * probabilities this module builds.
 *
 * The grammar (man/iface-align.1, FREE MODE), states and phone classes:
 *   START    --silB--> BOUND
 *   BOUND    --C--> ONSET  --V--> NUCLEUS  --silE--> END
 *   ONSET    --V--> NUCLEUS
 *   NUCLEUS  --C--> ONSET  --V--> NUCLEUS  --N--> CODA_N  --q--> CODA_Q
 *            --sp--> PAUSE  --silE--> END
 *   CODA_N   --C--> ONSET  --V--> NUCLEUS  --sp--> PAUSE  --silE--> END
 *   CODA_Q   --C--> ONSET
 *   PAUSE    --C--> ONSET  --V--> NUCLEUS
 * C: an onset consonant or glide (k s t n h m y r w g z d b p f j ts ch sh
 * and the palatal ky gy ny hy my ry by py dy), V: a vowel, short or long
 * (a i u e o a: i: u: e: o:), N: the moraic nasal, q: the geminate.  END is
 * the only final state.  Every phone leads to one state, so the grammar is
 * a phone-to-phone relation: next may follow prev when the state after prev
 * has an arc labelled with next's class.
 *
 * Units: the morae the grammar's paths are made of, "C_V" (onset and
 * vowel, e.g. ky_o:), "V", "N", "q", and silB, silE, sp; a unit may follow
 * another when the grammar lets its first phone follow the other's last.
 *
 * The bigram file (text, "# iface-mora-bigram 1", then "PREV NEXT WEIGHT"
 * lines of units; PREV may be "<w>" = word start, NEXT "</w>" = word end)
 * holds weighted counts inside words; lines "A B C WEIGHT" (A may be <w>,
 * C </w>) add trigram counts inside words (phone_grammar_row).  Across words, P(next | prev) =
 * P_in(next | prev) + P(</w> | prev) P(next | <w>); a pause or the end
 * silence after prev gets P(</w> | prev); after silB or sp the next unit
 * has P(next | <w>).  Counts are smoothed by adding 0.5 to every pair the
 * grammar allows, and each row is renormalised over those pairs.  With a
 * bigram, only the units that occur in it (and the silences) are used;
 * without one every unit is, and every allowed successor is equally likely.
 */
#ifndef IFACE_PHONEGRAMMAR_H
#define IFACE_PHONEGRAMMAR_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "text/pron.h"

struct mapfile;

enum syl_state { SYL_START, SYL_BOUND, SYL_ONSET, SYL_NUCLEUS, SYL_CODA_N, SYL_CODA_Q, SYL_PAUSE, SYL_END, SYL_NSTATES };
enum syl_class { SYLC_CONS, SYLC_VOWEL, SYLC_N, SYLC_Q, SYLC_SILB, SYLC_SILE, SYLC_PAUSE, SYLC_NCLASSES };

/* The class of a phone name (silB, silE, sp, N, q, a vowel, else a consonant). */
enum syl_class syl_class_of(const char *phone);
/* The state an arc labelled c leads to from `from`, or -1 when there is none. */
int syl_next(enum syl_state from, enum syl_class c);
/* The state after a phone (every phone has exactly one). */
enum syl_state syl_state_after(const char *phone);
/* True when next may follow prev under the grammar. */
bool syl_allowed(const char *prev, const char *next);

struct pg_unit {
	char name[16];       /* "k_a", "a:", "N", "silB" */
	int nph;             /* 1 or 2 */
	char ph[2][8];
};

/* Weighted unit counts being gathered (training) or read. */
struct phone_counts {
	int n;                       /* every possible unit */
	struct pg_unit *units;
	double *c;                   /* (n+1) x (n+1): row n = <w>, column n = </w> */
	double words;                /* total weight of the words added */
	/* trigram counts (a b c), a in 0..n (n = <w>), b in 0..n-1, c in 0..n
	 * (n = </w>): a hash of key (a * (n+1) + b) * (n+1) + c + 1, 0 = empty */
	unsigned *tkey;
	double *tval;
	size_t tn, tcap;
};

void phone_counts_init(struct phone_counts *pc);
void phone_counts_free(struct phone_counts *pc);
/* Add one word's phones with a weight (pauses skipped), split into morae;
 * false when a phone is not in the set or the phones are not a sequence
 * of morae (nothing added then). */
bool phone_counts_add(struct phone_counts *pc, const struct pron *word, double weight);
/* Multiply every count by f. */
void phone_counts_scale(struct phone_counts *pc, double f);
/* Write the counts as a bigram file, with the comment lines given, and
 * the trigrams of weight min_tri or more (none: min_tri = INFINITY). */
void phone_counts_write(const struct phone_counts *pc, FILE *out, const char *comment, double min_tri);
/* The first line of a bigram file. */
#define MORA_BIGRAM_MAGIC "# iface-mora-bigram 1"
/* Read a bigram file; dies with file:line on a malformed one. */
void phone_counts_read(struct phone_counts *pc, const char *path);

/* The trigram of a pair of units (w u) that occurs inside words. */
struct pg_pair {
	float lambda;                /* weight of the trigram estimate (Witten-Bell) */
	float end;                   /* its P(</w> | w u) */
	int start, count;            /* its followers in tri_next / tri_p */
};

struct phone_grammar {
	int n;                       /* units used */
	struct pg_unit *units;
	float *logp;                 /* n x n: log P(next | prev), -INFINITY: not allowed */
	int silb, sile, sp;          /* their indices */
	bool bigram;                 /* weighted by a bigram file */
	char source[64];             /* its base name, or "none" */
	/* trigram (a file with trigram lines): P(v | w u) */
	bool trigram;
	int *pair;                   /* n x n: (w u) -> index in pairs, -1: none */
	struct pg_pair *pairs;
	int *tri_next;               /* followers v of the pairs */
	float *tri_p;                /* their P_in(v | w u) */
	float *start_p;              /* n: P(v | <w>) (1 for a pause and silE) */
	float *p2;                   /* n x n: P(next | prev), 0: not allowed */
	int npairs;                  /* entries of pairs */
	size_t ntri;                 /* entries of tri_next and tri_p */
	/* a grammar mapped from a compiled image (grammarimage.h): its arrays
	 * lie in the image, read-only; NULL when they are its own */
	struct mapfile *image;
};

/* Build the grammar, weighted by counts (NULL: uniform over allowed arcs). */
void phone_grammar_build(struct phone_grammar *g, const struct phone_counts *counts, const char *source);
void phone_grammar_free(struct phone_grammar *g);
/* The id of this builder (a hash of phonegrammar.c and .h, given by the
 * Makefile): a compiled grammar records the id of the builder that made
 * it, and one made by another is refused (grammarimage.h). */
unsigned long long phone_grammar_builder_id(void);
int phone_grammar_index(const struct phone_grammar *g, const char *unit_name);
/* log P(v | w u) for every v into row (n values, -INFINITY: not allowed):
 * the bigram's row of u when w < 0 or the pair has no trigram.  For a pair
 * inside words,
 *   P(v | w u) = lambda T(v) + (1 - lambda) P(v | u), renormalised over
 *   the allowed v, T(v) = P_in(v | w u) + P_in(</w> | w u) P(v | <w>)
 *   (a pause or silE: P_in(</w> | w u)),
 * lambda = 0.3 c(w u) / (c(w u) + distinct followers) (Witten-Bell,
 * capped at 0.3: the cap that gave the lowest perplexity on the tuning
 * set's transcripts, 56.8 against 72.0 uncapped).  w = silB or sp reads
 * as <w>. */
void phone_grammar_row(const struct phone_grammar *g, int w, int u, float *row);
/* True when unit b may follow unit a. */
bool pg_unit_allowed(const struct pg_unit *a, const struct pg_unit *b);

#endif
