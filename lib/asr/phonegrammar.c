/* phonegrammar.c - the syllable grammar, its morae and the mora bigram of iface-align
 * --free (see phonegrammar.h). */
#include "asr/phonegrammar.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/mapfile.h"
#include "util/textin.h"

#define SMOOTH 0.5
/* the trigram's largest weight against the bigram (phonegrammar.h) */
#define TRI_LAMBDA_MAX 0.3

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

/* Every unit: C_V for each onset and vowel, V, N, q, then silB, silE, sp. */
static int all_units(struct pg_unit **out)
{
	char *list = xstrdup(phone_set_list(PHONESET_JULIUS)), *save = NULL;
	char ph[64][8];
	int np = 0;
	for (char *t = strtok_r(list, " ", &save); t && np < 64; t = strtok_r(NULL, " ", &save))
		snprintf(ph[np++], 8, "%s", t);
	free(list);
	struct pg_unit *u = xcalloc((size_t)(np * np + 3), sizeof *u);
	int n = 0;
	for (int i = 0; i < np; i++) {
		enum syl_class c = syl_class_of(ph[i]);
		if (c != SYLC_CONS) {
			u[n].nph = 1;
			snprintf(u[n].ph[0], 8, "%.7s", ph[i]);
			snprintf(u[n].name, 16, "%.7s", ph[i]);
			n++;
			continue;
		}
		for (int j = 0; j < np; j++)
			if (syl_class_of(ph[j]) == SYLC_VOWEL) {
				u[n].nph = 2;
				snprintf(u[n].ph[0], 8, "%.7s", ph[i]);
				snprintf(u[n].ph[1], 8, "%.7s", ph[j]);
				snprintf(u[n].name, 16, "%.7s_%.7s", ph[i], ph[j]);
				n++;
			}
	}
	static const char *const sil[] = { "silB", "silE", "sp" };
	for (int k = 0; k < 3; k++, n++) {
		u[n].nph = 1;
		snprintf(u[n].ph[0], 8, "%s", sil[k]);
		snprintf(u[n].name, 16, "%s", sil[k]);
	}
	*out = u;
	return n;
}

static int find_unit(const struct pg_unit *u, int n, const char *name)
{
	for (int i = 0; i < n; i++)
		if (strcmp(u[i].name, name) == 0)
			return i;
	return -1;
}

bool pg_unit_allowed(const struct pg_unit *a, const struct pg_unit *b)
{
	return syl_allowed(a->ph[a->nph - 1], b->ph[0]);
}

void phone_counts_init(struct phone_counts *pc)
{
	memset(pc, 0, sizeof *pc);
	pc->n = all_units(&pc->units);
	pc->c = xcalloc((size_t)(pc->n + 1) * (size_t)(pc->n + 1), sizeof *pc->c);
}

void phone_counts_free(struct phone_counts *pc)
{
	free(pc->units);
	free(pc->c);
	free(pc->tkey);
	free(pc->tval);
	memset(pc, 0, sizeof *pc);
}

#define C(pc, i, j) ((pc)->c[(size_t)(i) * (size_t)((pc)->n + 1) + (size_t)(j)])

static unsigned tri_key(const struct phone_counts *pc, int a, int b, int c)
{
	unsigned m = (unsigned)pc->n + 1;
	return ((unsigned)a * m + (unsigned)b) * m + (unsigned)c + 1;
}

/* The slot of key in the trigram hash (empty when it is not there). */
static size_t tri_slot(const struct phone_counts *pc, unsigned key)
{
	size_t mask = pc->tcap - 1, h = (key * 2654435761u) & mask;
	while (pc->tkey[h] && pc->tkey[h] != key)
		h = (h + 1) & mask;
	return h;
}

static void tri_add(struct phone_counts *pc, int a, int b, int c, double w)
{
	if (2 * (pc->tn + 1) > pc->tcap) {
		struct phone_counts old = *pc;
		pc->tcap = old.tcap ? 2 * old.tcap : 1 << 16;
		pc->tkey = xcalloc(pc->tcap, sizeof *pc->tkey);
		pc->tval = xcalloc(pc->tcap, sizeof *pc->tval);
		for (size_t i = 0; i < old.tcap; i++)
			if (old.tkey[i]) {
				size_t h = tri_slot(pc, old.tkey[i]);
				pc->tkey[h] = old.tkey[i];
				pc->tval[h] = old.tval[i];
			}
		free(old.tkey);
		free(old.tval);
	}
	unsigned key = tri_key(pc, a, b, c);
	size_t h = tri_slot(pc, key);
	if (!pc->tkey[h]) {
		pc->tkey[h] = key;
		pc->tn++;
	}
	pc->tval[h] += w;
}

/* The trigram a b c of key. */
static void tri_split(const struct phone_counts *pc, unsigned key, int *a, int *b, int *c)
{
	unsigned m = (unsigned)pc->n + 1;
	key--;
	*c = (int)(key % m);
	*b = (int)(key / m % m);
	*a = (int)(key / m / m);
}

void phone_counts_scale(struct phone_counts *pc, double f)
{
	for (size_t i = 0; i < (size_t)(pc->n + 1) * (size_t)(pc->n + 1); i++)
		pc->c[i] *= f;
	for (size_t i = 0; i < pc->tcap; i++)
		pc->tval[i] *= f;
	pc->words *= f;
}

bool phone_counts_add(struct phone_counts *pc, const struct pron *word, double weight)
{
	const char *ph[256];
	int k = 0, idx[256], m = 0;
	for (size_t i = 0; i < word->count; i++)
		if (strcmp(word->units[i].phone, "|") != 0) {
			if (k == 256) return false;
			ph[k++] = word->units[i].phone;
		}
	for (int i = 0; i < k;) {
		char name[16];
		enum syl_class c = syl_class_of(ph[i]);
		if (c == SYLC_CONS) {
			if (i + 1 >= k || syl_class_of(ph[i + 1]) != SYLC_VOWEL) return false;
			snprintf(name, sizeof name, "%.7s_%.7s", ph[i], ph[i + 1]);
			i += 2;
		} else if (c == SYLC_VOWEL || c == SYLC_N || c == SYLC_Q) {
			snprintf(name, sizeof name, "%s", ph[i]);
			i++;
		} else {
			return false;
		}
		int u = find_unit(pc->units, pc->n, name);
		if (u < 0) return false;
		idx[m++] = u;
	}
	if (m == 0)
		return false;
	int prev = pc->n, prev2 = -1;   /* <w> */
	for (int i = 0; i < m; prev2 = prev, prev = idx[i++]) {
		C(pc, prev, idx[i]) += weight;
		if (prev2 >= 0)
			tri_add(pc, prev2, prev, idx[i], weight);
	}
	C(pc, prev, pc->n) += weight;   /* </w> */
	tri_add(pc, prev2, prev, pc->n, weight);
	pc->words += weight;
	return true;
}

static const char *row_name(const struct phone_counts *pc, int i) { return i == pc->n ? "<w>" : pc->units[i].name; }
static const char *col_name(const struct phone_counts *pc, int j) { return j == pc->n ? "</w>" : pc->units[j].name; }

static int cmp_unsigned(const void *a, const void *b)
{
	unsigned x = *(const unsigned *)a, y = *(const unsigned *)b;
	return (x > y) - (x < y);
}

void phone_counts_write(const struct phone_counts *pc, FILE *out, const char *comment, double min_tri)
{
	fprintf(out, MORA_BIGRAM_MAGIC "\n%s", comment);
	for (int i = 0; i <= pc->n; i++)
		for (int j = 0; j <= pc->n; j++)
			if (C(pc, i, j) > 0)
				fprintf(out, "%s %s %.6g\n", row_name(pc, i), col_name(pc, j), C(pc, i, j));
	unsigned *keys = xmalloc(sizeof *keys * (pc->tn + 1));
	size_t nk = 0;
	for (size_t i = 0; i < pc->tcap; i++)
		if (pc->tkey[i] && pc->tval[i] >= min_tri)
			keys[nk++] = pc->tkey[i];
	qsort(keys, nk, sizeof *keys, cmp_unsigned);
	for (size_t k = 0; k < nk; k++) {
		int a, b, c;
		tri_split(pc, keys[k], &a, &b, &c);
		fprintf(out, "%s %s %s %.4g\n", row_name(pc, a), pc->units[b].name, col_name(pc, c), pc->tval[tri_slot(pc, keys[k])]);
	}
	free(keys);
}

/* Unit names -> index, for reading a file of many lines. */
#define NAME_HASH 1024
struct name_index { int slot[NAME_HASH]; };

static unsigned name_hash(const char *s)
{
	unsigned h = 2166136261u;
	for (; *s; s++)
		h = (h ^ (unsigned char)*s) * 16777619u;
	return h & (NAME_HASH - 1);
}

static void name_index_build(struct name_index *ix, const struct pg_unit *u, int n)
{
	for (int i = 0; i < NAME_HASH; i++)
		ix->slot[i] = -1;
	for (int i = 0; i < n; i++) {
		unsigned h = name_hash(u[i].name);
		while (ix->slot[h] >= 0)
			h = (h + 1) & (NAME_HASH - 1);
		ix->slot[h] = i;
	}
}

static int name_find(const struct name_index *ix, const struct pg_unit *u, const char *name)
{
	for (unsigned h = name_hash(name); ix->slot[h] >= 0; h = (h + 1) & (NAME_HASH - 1))
		if (strcmp(u[ix->slot[h]].name, name) == 0)
			return ix->slot[h];
	return -1;
}

void phone_counts_read(struct phone_counts *pc, const char *path)
{
	phone_counts_init(pc);
	struct name_index *ix = xmalloc(sizeof *ix);
	name_index_build(ix, pc->units, pc->n);
	struct textin in;
	textin_open(&in, path);
	char *line;
	bool header = false;
	while ((line = textin_next(&in))) {
		if (!header) {
			if (strcmp(line, MORA_BIGRAM_MAGIC) != 0)
				die_input(in.name, in.line, "not a mora bigram (no '" MORA_BIGRAM_MAGIC "' header)");
			header = true;
			continue;
		}
		if (line[0] == '#' || is_blank(line))
			continue;
		char *f[5];
		int nf = split_fields(line, f, 5);
		if (nf != 3 && nf != 4)
			die_input(in.name, in.line, "expected 'PREV NEXT WEIGHT' or 'PREV2 PREV NEXT WEIGHT'");
		int i = strcmp(f[0], "<w>") == 0 ? pc->n : name_find(ix, pc->units, f[0]);
		int b = nf == 4 ? name_find(ix, pc->units, f[1]) : 0;
		int j = strcmp(f[nf - 2], "</w>") == 0 ? pc->n : name_find(ix, pc->units, f[nf - 2]);
		double w;
		if (i < 0 || j < 0 || b < 0)
			die_input(in.name, in.line, "unknown unit '%s'", i < 0 ? f[0] : b < 0 ? f[1] : f[nf - 2]);
		if (!parse_double(f[nf - 1], &w) || !(w >= 0) || !isfinite(w))
			die_input(in.name, in.line, "bad weight '%s'", f[nf - 1]);
		if (nf == 4)
			tri_add(pc, i, b, j, w);
		else
			C(pc, i, j) += w;
	}
	if (!header)
		die_input(in.name, 0, "empty file: not a mora bigram");
	textin_close(&in);
	free(ix);
}

int phone_grammar_index(const struct phone_grammar *g, const char *name)
{
	return find_unit(g->units, g->n, name);
}

/* P(next | prev) from counts (row prev, or the <w> row), smoothed; q a unit
 * index of pc, or pc->n for </w>. */
static double cond(const struct phone_counts *pc, const double *rowsum, int prev, int q)
{
	return (C(pc, prev, q) + SMOOTH) / rowsum[prev];
}

/* The trigram tables of g from pc's trigram counts; from[i]: grammar unit
 * i's index in pc. */
static void build_trigram(struct phone_grammar *g, const struct phone_counts *pc, const double *rowsum, const int *from)
{
	int n = g->n, m = pc->n + 1;
	int *to = xmalloc(sizeof(int) * (size_t)m);   /* pc index -> grammar unit, -1: not used */
	for (int i = 0; i < m; i++)
		to[i] = -1;
	for (int i = 0; i < n; i++)
		if (from[i] >= 0)
			to[from[i]] = i;
	/* P(v | <w>), for a pause or silE P(</w> | w u) itself: 1 */
	g->start_p = xmalloc(sizeof(float) * (size_t)n);
	for (int v = 0; v < n; v++) {
		enum syl_class c = syl_class_of(g->units[v].ph[0]);
		g->start_p[v] = c == SYLC_SILE || c == SYLC_PAUSE ? 1 : from[v] >= 0 ? (float)cond(pc, rowsum, pc->n, from[v]) : 0;
	}
	g->p2 = xmalloc(sizeof(float) * (size_t)n * (size_t)n);
	for (size_t k = 0; k < (size_t)n * (size_t)n; k++)
		g->p2[k] = expf(g->logp[k]);
	/* the pairs: a = <w> is stored as w = silB; followers in key order */
	g->pair = xmalloc(sizeof(int) * (size_t)n * (size_t)n);
	for (size_t k = 0; k < (size_t)n * (size_t)n; k++)
		g->pair[k] = -1;
	unsigned *keys = xmalloc(sizeof *keys * (pc->tn + 1));
	size_t nk = 0;
	for (size_t i = 0; i < pc->tcap; i++)
		if (pc->tkey[i])
			keys[nk++] = pc->tkey[i];
	qsort(keys, nk, sizeof *keys, cmp_unsigned);
	g->tri_next = xmalloc(sizeof(int) * (nk + 1));
	g->tri_p = xmalloc(sizeof(float) * (nk + 1));
	size_t npair = 0, pcap = 0, nt = 0;
	double total = 0;
	int distinct = 0;
	for (size_t k = 0; k < nk; k++) {
		int a, b, c;
		tri_split(pc, keys[k], &a, &b, &c);
		int w = a == pc->n ? g->silb : to[a], u = to[b];
		if (w >= 0 && u >= 0 && (c == pc->n || to[c] >= 0)) {
			size_t pk = (size_t)w * (size_t)n + (size_t)u;
			if (g->pair[pk] < 0) {
				GROW(g->pairs, pcap, npair + 1);
				g->pair[pk] = (int)npair;
				g->pairs[npair++] = (struct pg_pair){ 0, 0, (int)nt, 0 };
				total = 0;
				distinct = 0;
			}
			struct pg_pair *pp = &g->pairs[g->pair[pk]];
			double cnt = pc->tval[tri_slot(pc, keys[k])];
			if (c == pc->n) {
				pp->end = (float)cnt;
			} else {
				g->tri_next[nt] = to[c];
				g->tri_p[nt++] = (float)cnt;
				pp->count++;
			}
			total += cnt;
			distinct++;
		}
		/* the pair's last trigram (keys are sorted by pair): normalise */
		int a2 = -1, b2 = -1, c2;
		if (k + 1 < nk)
			tri_split(pc, keys[k + 1], &a2, &b2, &c2);
		if ((a2 != a || b2 != b) && w >= 0 && u >= 0 && g->pair[(size_t)w * (size_t)n + (size_t)u] >= 0 && total > 0) {
			struct pg_pair *pp = &g->pairs[g->pair[(size_t)w * (size_t)n + (size_t)u]];
			for (int t = pp->start; t < pp->start + pp->count; t++)
				g->tri_p[t] = (float)(g->tri_p[t] / total);
			pp->end = (float)(pp->end / total);
			pp->lambda = (float)(TRI_LAMBDA_MAX * total / (total + distinct));
			total = 0;
		}
	}
	free(keys);
	free(to);
	g->trigram = npair > 0;
	g->npairs = (int)npair;
	g->ntri = nt;
}

void phone_grammar_row(const struct phone_grammar *g, int w, int u, float *row)
{
	int n = g->n;
	const float *lp2 = g->logp + (size_t)u * (size_t)n;
	if (w == g->sp)
		w = g->silb;
	int pi = g->trigram && w >= 0 ? g->pair[(size_t)w * (size_t)n + (size_t)u] : -1;
	if (pi < 0) {
		memcpy(row, lp2, sizeof(float) * (size_t)n);
		return;
	}
	const struct pg_pair *pp = &g->pairs[pi];
	const float *p2 = g->p2 + (size_t)u * (size_t)n;
	float lam = pp->lambda, end = lam * pp->end, sum = 0;
	for (int v = 0; v < n; v++)
		row[v] = p2[v] > 0 ? end * g->start_p[v] + (1 - lam) * p2[v] : 0;
	for (int k = pp->start; k < pp->start + pp->count; k++)
		if (p2[g->tri_next[k]] > 0)
			row[g->tri_next[k]] += lam * g->tri_p[k];
	for (int v = 0; v < n; v++)
		sum += row[v];
	float lsum = logf(sum);
	for (int v = 0; v < n; v++)
		row[v] = p2[v] > 0 ? logf(row[v]) - lsum : -INFINITY;
}

void phone_grammar_build(struct phone_grammar *g, const struct phone_counts *pc, const char *source)
{
	memset(g, 0, sizeof *g);
	struct pg_unit *all;
	int nall = all_units(&all);
	/* the units used, and where each is in pc */
	int *from = xmalloc(sizeof(int) * (size_t)nall);
	g->units = xcalloc((size_t)nall, sizeof *g->units);
	for (int i = 0; i < nall; i++) {
		enum syl_class c0 = syl_class_of(all[i].ph[0]);
		int pi = pc ? find_unit(pc->units, pc->n, all[i].name) : -1;
		bool used = !pc || c0 == SYLC_SILB || c0 == SYLC_SILE || c0 == SYLC_PAUSE;
		for (int k = 0; k <= (pc ? pc->n : -1) && !used; k++)
			used = C(pc, k, pi) > 0;
		if (!used) continue;
		from[g->n] = pi;
		g->units[g->n++] = all[i];
	}
	free(all);
	g->silb = phone_grammar_index(g, "silB");
	g->sile = phone_grammar_index(g, "silE");
	g->sp = phone_grammar_index(g, "sp");
	g->bigram = pc != NULL;
	snprintf(g->source, sizeof g->source, "%s", source ? source : "none");
	double *rowsum = NULL;
	if (pc) {
		rowsum = xcalloc((size_t)pc->n + 1, sizeof *rowsum);
		for (int i = 0; i <= pc->n; i++)
			for (int j = 0; j <= pc->n; j++)
				rowsum[i] += C(pc, i, j) + SMOOTH;
	}
	g->logp = xmalloc(sizeof(float) * (size_t)g->n * (size_t)g->n);
	double *row = xmalloc(sizeof(double) * (size_t)g->n);
	for (int i = 0; i < g->n; i++) {
		double sum = 0;
		enum syl_class ci = syl_class_of(g->units[i].ph[0]);
		bool at_start = ci == SYLC_SILB || ci == SYLC_PAUSE;
		int pi = from[i];
		for (int j = 0; j < g->n; j++) {
			row[j] = 0;
			if (!pg_unit_allowed(&g->units[i], &g->units[j]))
				continue;
			enum syl_class cj = syl_class_of(g->units[j].ph[0]);
			int pj = from[j];
			if (!pc)
				row[j] = 1;
			else if (cj == SYLC_SILE || cj == SYLC_PAUSE)
				row[j] = at_start ? 1.0 / g->n : cond(pc, rowsum, pi, pc->n);
			else if (at_start)
				row[j] = cond(pc, rowsum, pc->n, pj);
			else
				row[j] = cond(pc, rowsum, pi, pj) + cond(pc, rowsum, pi, pc->n) * cond(pc, rowsum, pc->n, pj);
			sum += row[j];
		}
		for (int j = 0; j < g->n; j++)
			g->logp[(size_t)i * (size_t)g->n + (size_t)j] = row[j] > 0 ? (float)log(row[j] / sum) : -INFINITY;
	}
	if (pc && pc->tn > 0)
		build_trigram(g, pc, rowsum, from);
	free(row);
	free(rowsum);
	free(from);
}

#ifndef PHONEGRAMMAR_BUILDER_ID
#error "PHONEGRAMMAR_BUILDER_ID comes from the Makefile (a hash of this file and phonegrammar.h)"
#endif
unsigned long long phone_grammar_builder_id(void) { return PHONEGRAMMAR_BUILDER_ID; }

void phone_grammar_free(struct phone_grammar *g)
{
	if (g->image) {   /* its arrays lie in the image */
		mapfile_close(g->image);
		free(g->image);
		memset(g, 0, sizeof *g);
		return;
	}
	free(g->units);
	free(g->logp);
	free(g->pair);
	free(g->pairs);
	free(g->tri_next);
	free(g->tri_p);
	free(g->start_p);
	free(g->p2);
	memset(g, 0, sizeof *g);
}
