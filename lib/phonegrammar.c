/* phonegrammar.c - the syllable grammar and phone bigram of iface-align
 * --free (see phonegrammar.h). */
#include "phonegrammar.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "die.h"
#include "textin.h"

#define SMOOTH 0.5

enum syl_class syl_class_of(const char *p)
{
	if (strcmp(p, "silB") == 0) return SYLC_SILB;
	if (strcmp(p, "silE") == 0) return SYLC_SILE;
	if (strcmp(p, "sp") == 0) return SYLC_PAUSE;
	if (strcmp(p, "N") == 0) return SYLC_N;
	if (strcmp(p, "q") == 0) return SYLC_Q;
	if (strchr("aiueo", p[0]) && (p[1] == 0 || (p[1] == ':' && p[2] == 0))) return SYLC_VOWEL;
	return SYLC_CONS;
}

/* The FSA of phonegrammar.h, one row per state, one column per class. */
static const signed char fsa[SYL_NSTATES][SYLC_NCLASSES] = {
	/*              CONS       VOWEL        N           Q           SILB       SILE     PAUSE */
	[SYL_START]   = { -1,        -1,          -1,         -1,         SYL_BOUND, -1,      -1 },
	[SYL_BOUND]   = { SYL_ONSET, SYL_NUCLEUS, -1,         -1,         -1,        SYL_END, -1 },
	[SYL_ONSET]   = { -1,        SYL_NUCLEUS, -1,         -1,         -1,        -1,      -1 },
	[SYL_NUCLEUS] = { SYL_ONSET, SYL_NUCLEUS, SYL_CODA_N, SYL_CODA_Q, -1,        SYL_END, SYL_PAUSE },
	[SYL_CODA_N]  = { SYL_ONSET, SYL_NUCLEUS, -1,         -1,         -1,        SYL_END, SYL_PAUSE },
	[SYL_CODA_Q]  = { SYL_ONSET, -1,          -1,         -1,         -1,        -1,      -1 },
	[SYL_PAUSE]   = { SYL_ONSET, SYL_NUCLEUS, -1,         -1,         -1,        -1,      -1 },
	[SYL_END]     = { -1,        -1,          -1,         -1,         -1,        -1,      -1 },
};

int syl_next(enum syl_state from, enum syl_class c)
{
	return fsa[from][c];
}

enum syl_state syl_state_after(const char *phone)
{
	static const enum syl_state after[SYLC_NCLASSES] = {
		[SYLC_CONS] = SYL_ONSET, [SYLC_VOWEL] = SYL_NUCLEUS, [SYLC_N] = SYL_CODA_N, [SYLC_Q] = SYL_CODA_Q,
		[SYLC_SILB] = SYL_BOUND, [SYLC_SILE] = SYL_END, [SYLC_PAUSE] = SYL_PAUSE,
	};
	return after[syl_class_of(phone)];
}

bool syl_allowed(const char *prev, const char *next)
{
	return syl_next(syl_state_after(prev), syl_class_of(next)) >= 0;
}

/* The grammar's phones: the Julius set, silB, silE, sp. */
static int list_phones(char names[][16])
{
	char *list = xstrdup(phone_set_list(PHONESET_JULIUS)), *save = NULL;
	int n = 0;
	for (char *t = strtok_r(list, " ", &save); t && n < PG_MAX_PHONES - 3; t = strtok_r(NULL, " ", &save))
		snprintf(names[n++], 16, "%s", t);
	free(list);
	snprintf(names[n++], 16, "silB");
	snprintf(names[n++], 16, "silE");
	snprintf(names[n++], 16, "sp");
	return n;
}

static int find_name(char names[][16], int n, const char *name)
{
	for (int i = 0; i < n; i++)
		if (strcmp(names[i], name) == 0)
			return i;
	return -1;
}

void phone_counts_init(struct phone_counts *pc)
{
	memset(pc, 0, sizeof *pc);
	pc->n = list_phones(pc->names);
}

bool phone_counts_add(struct phone_counts *pc, const struct pron *word, double weight)
{
	int idx[256], k = 0;
	for (size_t i = 0; i < word->count; i++) {
		if (strcmp(word->units[i].phone, "|") == 0)
			continue;
		int p = find_name(pc->names, pc->n, word->units[i].phone);
		if (p < 0 || k == 256)
			return false;
		idx[k++] = p;
	}
	if (k == 0)
		return false;
	int prev = pc->n;   /* <w> */
	for (int i = 0; i < k; prev = idx[i++])
		pc->c[prev][idx[i]] += weight;
	pc->c[prev][pc->n] += weight;   /* </w> */
	pc->words += weight;
	return true;
}

static const char *row_name(const struct phone_counts *pc, int i) { return i == pc->n ? "<w>" : pc->names[i]; }
static const char *col_name(const struct phone_counts *pc, int j) { return j == pc->n ? "</w>" : pc->names[j]; }

void phone_counts_write(const struct phone_counts *pc, FILE *out, const char *comment)
{
	fprintf(out, "# iface-phone-bigram 1\n%s", comment);
	for (int i = 0; i <= pc->n; i++)
		for (int j = 0; j <= pc->n; j++)
			if (pc->c[i][j] > 0)
				fprintf(out, "%s %s %.6g\n", row_name(pc, i), col_name(pc, j), pc->c[i][j]);
}

void phone_counts_read(struct phone_counts *pc, const char *path)
{
	phone_counts_init(pc);
	struct textin in;
	textin_open(&in, path);
	char *line;
	bool header = false;
	while ((line = textin_next(&in))) {
		if (!header) {
			if (strcmp(line, "# iface-phone-bigram 1") != 0)
				die_input(in.name, in.line, "not a phone bigram (no '# iface-phone-bigram 1' header)");
			header = true;
			continue;
		}
		if (line[0] == '#' || is_blank(line))
			continue;
		char *f[4];
		if (split_fields(line, f, 4) != 3)
			die_input(in.name, in.line, "expected 'PREV NEXT WEIGHT'");
		int i = strcmp(f[0], "<w>") == 0 ? pc->n : find_name(pc->names, pc->n, f[0]);
		int j = strcmp(f[1], "</w>") == 0 ? pc->n : find_name(pc->names, pc->n, f[1]);
		double w;
		if (i < 0 || j < 0)
			die_input(in.name, in.line, "unknown phone '%s'", i < 0 ? f[0] : f[1]);
		if (!parse_double(f[2], &w) || !(w >= 0) || !isfinite(w))
			die_input(in.name, in.line, "bad weight '%s'", f[2]);
		pc->c[i][j] += w;
	}
	if (!header)
		die_input(in.name, 0, "empty file: not a phone bigram");
	textin_close(&in);
}

int phone_grammar_index(const struct phone_grammar *g, const char *name)
{
	return find_name((char (*)[16])g->names, g->n, name);
}

/* P(next | prev) from counts (row prev, or the <w> row), smoothed; q a phone
 * index, or n for </w>. */
static double cond(const struct phone_counts *pc, int prev, int q)
{
	double tot = 0;
	for (int j = 0; j <= pc->n; j++)
		tot += pc->c[prev][j] + SMOOTH;
	return (pc->c[prev][q] + SMOOTH) / tot;
}

void phone_grammar_build(struct phone_grammar *g, const struct phone_counts *pc, const char *source)
{
	memset(g, 0, sizeof *g);
	g->n = list_phones(g->names);
	g->silb = phone_grammar_index(g, "silB");
	g->sile = phone_grammar_index(g, "silE");
	g->sp = phone_grammar_index(g, "sp");
	g->bigram = pc != NULL;
	snprintf(g->source, sizeof g->source, "%s", source ? source : "none");
	for (int i = 0; i < g->n; i++) {
		double row[PG_MAX_PHONES], sum = 0;
		enum syl_class ci = syl_class_of(g->names[i]);
		bool at_start = ci == SYLC_SILB || ci == SYLC_PAUSE;
		for (int j = 0; j < g->n; j++) {
			row[j] = 0;
			if (!syl_allowed(g->names[i], g->names[j]))
				continue;
			enum syl_class cj = syl_class_of(g->names[j]);
			if (!pc)
				row[j] = 1;
			else if (cj == SYLC_SILE || cj == SYLC_PAUSE)
				row[j] = at_start ? 1.0 / g->n : cond(pc, i, pc->n);
			else if (at_start)
				row[j] = cond(pc, pc->n, j);
			else
				row[j] = cond(pc, i, j) + cond(pc, i, pc->n) * cond(pc, pc->n, j);
			sum += row[j];
		}
		for (int j = 0; j < g->n; j++)
			g->logp[i][j] = row[j] > 0 ? (float)log(row[j] / sum) : -INFINITY;
	}
}
