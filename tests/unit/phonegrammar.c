/* phonegrammar.c (unit) - the syllable grammar of iface-align --free is the
 * FSA its man page documents, and the bigram weights only arcs it allows. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "phonegrammar.h"

int main(void)
{
	/* the documented arcs */
	CHECK("start takes only silB", syl_next(SYL_START, SYLC_SILB) == SYL_BOUND && syl_next(SYL_START, SYLC_CONS) < 0
	      && syl_next(SYL_START, SYLC_VOWEL) < 0);
	CHECK("onset needs a vowel", syl_next(SYL_ONSET, SYLC_VOWEL) == SYL_NUCLEUS && syl_next(SYL_ONSET, SYLC_CONS) < 0
	      && syl_next(SYL_ONSET, SYLC_N) < 0 && syl_next(SYL_ONSET, SYLC_Q) < 0 && syl_next(SYL_ONSET, SYLC_SILE) < 0
	      && syl_next(SYL_ONSET, SYLC_PAUSE) < 0);
	CHECK("nucleus", syl_next(SYL_NUCLEUS, SYLC_CONS) == SYL_ONSET && syl_next(SYL_NUCLEUS, SYLC_VOWEL) == SYL_NUCLEUS
	      && syl_next(SYL_NUCLEUS, SYLC_N) == SYL_CODA_N && syl_next(SYL_NUCLEUS, SYLC_Q) == SYL_CODA_Q
	      && syl_next(SYL_NUCLEUS, SYLC_PAUSE) == SYL_PAUSE && syl_next(SYL_NUCLEUS, SYLC_SILE) == SYL_END);
	CHECK("moraic nasal", syl_next(SYL_CODA_N, SYLC_N) < 0 && syl_next(SYL_CODA_N, SYLC_Q) < 0
	      && syl_next(SYL_CODA_N, SYLC_CONS) == SYL_ONSET && syl_next(SYL_CODA_N, SYLC_VOWEL) == SYL_NUCLEUS
	      && syl_next(SYL_CODA_N, SYLC_SILE) == SYL_END);
	CHECK("geminate before a consonant only", syl_next(SYL_CODA_Q, SYLC_CONS) == SYL_ONSET
	      && syl_next(SYL_CODA_Q, SYLC_VOWEL) < 0 && syl_next(SYL_CODA_Q, SYLC_SILE) < 0 && syl_next(SYL_CODA_Q, SYLC_PAUSE) < 0);
	CHECK("pause", syl_next(SYL_PAUSE, SYLC_CONS) == SYL_ONSET && syl_next(SYL_PAUSE, SYLC_VOWEL) == SYL_NUCLEUS
	      && syl_next(SYL_PAUSE, SYLC_PAUSE) < 0 && syl_next(SYL_PAUSE, SYLC_N) < 0);
	CHECK("silence only", syl_next(SYL_BOUND, SYLC_SILE) == SYL_END);
	int finals = 0;
	for (int s = 0; s < SYL_NSTATES; s++)
		for (int c = 0; c < SYLC_NCLASSES; c++)
			finals += syl_next(SYL_END, c) >= 0;
	CHECK("END has no arcs", finals == 0);
	/* classes and phone pairs */
	CHECK("classes", syl_class_of("a:") == SYLC_VOWEL && syl_class_of("o") == SYLC_VOWEL && syl_class_of("ky") == SYLC_CONS
	      && syl_class_of("y") == SYLC_CONS && syl_class_of("w") == SYLC_CONS && syl_class_of("N") == SYLC_N
	      && syl_class_of("q") == SYLC_Q && syl_class_of("sp") == SYLC_PAUSE);
	CHECK("pairs", syl_allowed("k", "a") && !syl_allowed("k", "k") && syl_allowed("q", "k") && !syl_allowed("q", "a")
	      && !syl_allowed("N", "N") && syl_allowed("a", "N") && !syl_allowed("silB", "N") && syl_allowed("silB", "ky")
	      && syl_allowed("o:", "sp") && !syl_allowed("sp", "silE") && !syl_allowed("sh", "sp"));

	/* the uniform grammar: rows sum to one over exactly the allowed arcs */
	struct phone_grammar g;
	phone_grammar_build(&g, NULL, NULL);
	bool ok = g.silb >= 0 && g.sile >= 0 && g.sp >= 0 && !g.bigram;
	for (int i = 0; i < g.n; i++) {
		double sum = 0;
		int allowed = 0;
		for (int j = 0; j < g.n; j++) {
			bool a = syl_allowed(g.names[i], g.names[j]);
			ok &= a == (g.logp[i][j] > -INFINITY);
			if (a) { sum += exp(g.logp[i][j]); allowed++; }
		}
		if (allowed) ok &= fabs(sum - 1) < 1e-5;
	}
	CHECK("uniform grammar", ok);

	/* a bigram from two words: k a and a N */
	struct phone_counts pc;
	phone_counts_init(&pc);
	struct pron w1 = { 0 }, w2 = { 0 };
	pron_add(&w1, "k"); pron_add(&w1, "a");
	pron_add(&w2, "a"); pron_add(&w2, "N");
	CHECK("counts add", phone_counts_add(&pc, &w1, 3) && phone_counts_add(&pc, &w2, 1));
	struct pron bad = { 0 };
	pron_add(&bad, "xx");
	CHECK("unknown phone refused", !phone_counts_add(&pc, &bad, 1));
	phone_grammar_build(&g, &pc, "test");
	int k = phone_grammar_index(&g, "k"), a = phone_grammar_index(&g, "a"), n = phone_grammar_index(&g, "N"),
	    i_ = phone_grammar_index(&g, "i");
	CHECK("bigram prefers seen pairs", g.logp[k][a] > g.logp[k][i_] && g.logp[a][n] > g.logp[a][i_]
	      && g.logp[g.silb][k] > g.logp[g.silb][i_]);
	CHECK("bigram keeps the grammar", g.logp[k][k] == -INFINITY && g.logp[n][n] == -INFINITY);
	pron_free(&w1); pron_free(&w2); pron_free(&bad);
	return CHECK_DONE();
}
