/* phonegrammar.c (unit) - the syllable grammar of iface-align --free is the
 * FSA its man page documents, the bigram weights only arcs it allows, and
 * the trigram's rows are distributions over those arcs that read back from
 * the file they were written to. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "asr/phonegrammar.h"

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

	/* the uniform grammar: every unit, rows sum to one over exactly the allowed arcs */
	struct phone_grammar g;
	phone_grammar_build(&g, NULL, NULL);
	bool ok = g.silb >= 0 && g.sile >= 0 && g.sp >= 0 && !g.bigram && g.n == 28 * 10 + 10 + 2 + 3;
	for (int i = 0; i < g.n; i++) {
		double sum = 0;
		int allowed = 0;
		for (int j = 0; j < g.n; j++) {
			bool a = syl_allowed(g.units[i].ph[g.units[i].nph - 1], g.units[j].ph[0]);
			float lp = g.logp[i * g.n + j];
			ok &= a == (lp > -INFINITY);
			if (a) { sum += exp(lp); allowed++; }
		}
		if (allowed) ok &= fabs(sum - 1) < 1e-4;
	}
	CHECK("uniform grammar", ok);
	int ka = phone_grammar_index(&g, "k_a"), q = phone_grammar_index(&g, "q"), N = phone_grammar_index(&g, "N"),
	    a = phone_grammar_index(&g, "a");
	CHECK("units", ka >= 0 && g.units[ka].nph == 2 && strcmp(g.units[ka].ph[0], "k") == 0
	      && phone_grammar_index(&g, "ky_o:") >= 0 && phone_grammar_index(&g, "a:") >= 0 && phone_grammar_index(&g, "k") < 0);
	CHECK("unit arcs", g.logp[q * g.n + ka] > -INFINITY && g.logp[q * g.n + a] == -INFINITY
	      && g.logp[N * g.n + N] == -INFINITY && g.logp[g.silb * g.n + N] == -INFINITY && g.logp[ka * g.n + N] > -INFINITY
	      && g.logp[g.sp * g.n + g.sile] == -INFINITY && g.logp[g.silb * g.n + g.sile] > -INFINITY);
	phone_grammar_free(&g);

	/* a bigram from two words: k a N and a k a */
	struct phone_counts pc;
	phone_counts_init(&pc);
	struct pron w1 = { 0 }, w2 = { 0 }, bad = { 0 }, bad2 = { 0 };
	pron_add(&w1, "k"); pron_add(&w1, "a"); pron_add(&w1, "N");
	pron_add(&w2, "a"); pron_add(&w2, "k"); pron_add(&w2, "a");
	pron_add(&bad, "xx");
	pron_add(&bad2, "k"); pron_add(&bad2, "k");
	CHECK("counts add", phone_counts_add(&pc, &w1, 3) && phone_counts_add(&pc, &w2, 1));
	CHECK("not morae refused", !phone_counts_add(&pc, &bad, 1) && !phone_counts_add(&pc, &bad2, 1));
	phone_grammar_build(&g, &pc, "test");
	ka = phone_grammar_index(&g, "k_a"); N = phone_grammar_index(&g, "N"); a = phone_grammar_index(&g, "a");
	CHECK("only units seen", g.n == 6 && ka >= 0 && N >= 0 && a >= 0 && phone_grammar_index(&g, "k_i") < 0);
	CHECK("bigram prefers seen pairs", g.logp[ka * g.n + N] > g.logp[ka * g.n + a] && g.logp[a * g.n + ka] > g.logp[a * g.n + a]
	      && g.logp[g.silb * g.n + ka] > g.logp[g.silb * g.n + N]);
	CHECK("bigram keeps the grammar", g.logp[N * g.n + N] == -INFINITY && g.logp[g.silb * g.n + N] == -INFINITY);

	/* the trigram: after "a k_a" (only in a k a, which ends there) the word
	 * end is likelier than after "<w> k_a" (k a N goes on to N) */
	CHECK("trigrams", g.trigram && g.pair[a * g.n + ka] >= 0 && g.pair[g.silb * g.n + ka] >= 0 && g.pair[ka * g.n + a] < 0);
	float *row = malloc(sizeof(float) * (size_t)g.n), *row2 = malloc(sizeof(float) * (size_t)g.n);
	bool norm = true, same = true;
	for (int w = -1; w < g.n; w++)
		for (int u = 0; u < g.n; u++) {
			phone_grammar_row(&g, w, u, row);
			double sum = 0;
			for (int v = 0; v < g.n; v++) {
				same &= (row[v] == -INFINITY) == (g.logp[u * g.n + v] == -INFINITY);
				if (row[v] > -INFINITY) sum += exp(row[v]);
			}
			if (u != g.sile) norm &= fabs(sum - 1) < 1e-4;
		}
	CHECK("trigram rows sum to one over the grammar's arcs", norm && same);
	phone_grammar_row(&g, a, ka, row);
	phone_grammar_row(&g, g.silb, ka, row2);
	CHECK("trigram context", row[g.sile] > row2[g.sile] && row2[N] > row[N]);
	phone_grammar_row(&g, -1, ka, row);
	CHECK("no history: the bigram", memcmp(row, g.logp + ka * g.n, sizeof(float) * (size_t)g.n) == 0);
	phone_grammar_row(&g, g.sp, ka, row);
	CHECK("after a pause: as after silB", memcmp(row, row2, sizeof(float) * (size_t)g.n) == 0);

	/* written and read back: the same grammar */
	char path[] = "/tmp/iface-unit-bigram-XXXXXX";
	int fd = mkstemp(path);
	FILE *f = fdopen(fd, "w");
	phone_counts_write(&pc, f, "# test\n", 0);
	fclose(f);
	struct phone_counts pc2;
	phone_counts_read(&pc2, path);
	struct phone_grammar g2;
	phone_grammar_build(&g2, &pc2, "test");
	bool eq = g2.n == g.n && g2.trigram;
	for (int u = 0; u < g.n && eq; u++)
		for (int w = -1; w < g.n && eq; w++) {
			phone_grammar_row(&g, w, u, row);
			phone_grammar_row(&g2, w, u, row2);
			for (int v = 0; v < g.n; v++)
				eq &= row[v] == row2[v] || fabs(row[v] - row2[v]) < 1e-4;
		}
	CHECK("trigram file round trip", eq);
	phone_grammar_free(&g2);
	phone_counts_free(&pc2);
	f = fopen(path, "w");
	phone_counts_write(&pc, f, "", INFINITY);
	fclose(f);
	phone_counts_read(&pc2, path);
	phone_grammar_build(&g2, &pc2, "test");
	CHECK("no trigram lines: a bigram", !g2.trigram && g2.n == g.n && memcmp(g2.logp, g.logp, sizeof(float) * (size_t)g.n * (size_t)g.n) == 0);
	phone_grammar_free(&g2);
	phone_counts_free(&pc2);
	remove(path);
	free(row);
	free(row2);
	phone_grammar_free(&g);
	phone_counts_free(&pc);
	pron_free(&w1); pron_free(&w2); pron_free(&bad); pron_free(&bad2);
	return CHECK_DONE();
}
