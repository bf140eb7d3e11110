/* freedecode.c - token-passing Viterbi phoneme recognition under the
 * syllable grammar (see freedecode.h). */
#include "freedecode.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "die.h"

struct node {
	int phone;           /* grammar index */
	int model;           /* HMM */
	int base, nem;       /* first global state, emitting states */
	const float *a;      /* the HMM's transitions, n x n */
	int n;
};

struct record {
	int phone, prev;     /* grammar index, previous record (-1: none) */
	long last;           /* last frame of the phone */
	double acoustic;     /* acoustic score up to and including it */
};

struct token_set {
	double *score, *ac;
	int *rec;
};

void free_options_default(struct free_options *opt)
{
	opt->beam = FREE_DEFAULT_BEAM;
	opt->lm_weight = FREE_DEFAULT_LM_WEIGHT;
	opt->penalty = FREE_DEFAULT_PENALTY;
}

void free_check_model(const struct hmm_set *set)
{
	static const char *const need[] = { "silB", "silE", "a", "i", "u", "e", "o" };
	for (size_t i = 0; i < sizeof need / sizeof *need; i++)
		if (hmm_find(set, need[i]) < 0)
			die_input(set->source, 0, "the model has no HMM '%s' (free mode needs context-free phones)", need[i]);
}

static void tokens_alloc(struct token_set *t, int S)
{
	t->score = xmalloc(sizeof(double) * (size_t)S);
	t->ac = xmalloc(sizeof(double) * (size_t)S);
	t->rec = xmalloc(sizeof(int) * (size_t)S);
	for (int v = 0; v < S; v++)
		t->score[v] = -INFINITY;
}

static void tokens_free(struct token_set *t)
{
	free(t->score);
	free(t->ac);
	free(t->rec);
}

static int add_record(struct record **recs, size_t *n, size_t *cap, int phone, int prev, long last, double ac)
{
	GROW(*recs, *cap, *n + 1);
	(*recs)[*n] = (struct record){ phone, prev, last, ac };
	return (int)(*n)++;
}

void free_decode(const struct hmm_set *set, const struct phone_grammar *g, const float *frames, size_t T,
                 const struct free_options *opt, struct align_result *out)
{
	memset(out, 0, sizeof *out);
	double beam = opt->beam > 0 ? opt->beam : FREE_DEFAULT_BEAM;
	struct node nodes[PG_MAX_PHONES];
	int nn = 0, S = 0, node_of[PG_MAX_PHONES];
	for (int i = 0; i < g->n; i++) {
		node_of[i] = -1;
		int m = hmm_find(set, g->names[i]);
		if (m < 0)
			continue;
		const struct hmm_model *hm = &set->models[m];
		nodes[nn] = (struct node){ i, m, S, hm->n - 2, set->trans[hm->trans].logp, hm->n };
		node_of[i] = nn++;
		S += hm->n - 2;
	}
	/* arc weights between nodes */
	float *arc = xmalloc(sizeof(float) * (size_t)(nn * nn));
	for (int p = 0; p < nn; p++)
		for (int q = 0; q < nn; q++) {
			float lp = g->logp[nodes[p].phone][nodes[q].phone];
			arc[p * nn + q] = lp > -INFINITY ? (float)(opt->lm_weight * lp + opt->penalty) : -INFINITY;
		}
	int *state_hmm = xmalloc(sizeof(int) * (size_t)S);
	for (int k = 0; k < nn; k++)
		for (int s = 0; s < nodes[k].nem; s++)
			state_hmm[nodes[k].base + s] = set->models[nodes[k].model].state[s];

	struct token_set cur, nxt;
	tokens_alloc(&cur, S);
	tokens_alloc(&nxt, S);
	struct record *recs = NULL;
	size_t nrec = 0, rcap = 0;
	struct hmm_scorer sc;
	hmm_scorer_init(&sc, set);
	double *ex = xmalloc(sizeof(double) * (size_t)nn), *exac = xmalloc(sizeof(double) * (size_t)nn);
	int *exrec = xmalloc(sizeof(int) * (size_t)nn), *exmade = xmalloc(sizeof(int) * (size_t)nn);

	/* frame 0: silB's entry states */
	const struct node *b = &nodes[node_of[g->silb]];
	hmm_scorer_frame(&sc, 0, frames);
	for (int s = 0; s < b->nem; s++) {
		float a0 = b->a[s + 1];
		if (a0 > -INFINITY) {
			double l = hmm_scorer_state(&sc, state_hmm[b->base + s]);
			cur.score[b->base + s] = a0 + l;
			cur.ac[b->base + s] = l;
			cur.rec[b->base + s] = -1;
		}
	}
	for (size_t t = 1; t < T; t++) {
		hmm_scorer_frame(&sc, (long)t, frames + t * (size_t)set->dim);
		double best_prev = -INFINITY;
		for (int v = 0; v < S; v++)
			if (cur.score[v] > best_prev) best_prev = cur.score[v];
		/* exits at frame t-1 */
		for (int p = 0; p < nn; p++) {
			const struct node *np = &nodes[p];
			ex[p] = -INFINITY;
			exmade[p] = -1;
			for (int s = 0; s < np->nem; s++) {
				int v = np->base + s;
				double e = cur.score[v] + np->a[(s + 1) * np->n + np->n - 1];
				if (e > ex[p]) {
					ex[p] = e;
					exac[p] = cur.ac[v];
					exrec[p] = cur.rec[v];
				}
			}
			if (ex[p] < best_prev - beam)
				ex[p] = -INFINITY;
		}
		double best = -INFINITY;
		for (int q = 0; q < nn; q++) {
			const struct node *nq = &nodes[q];
			double entry = -INFINITY;
			int from = -1;
			for (int p = 0; p < nn; p++) {
				if (ex[p] == -INFINITY) continue;
				double e = ex[p] + arc[p * nn + q];
				if (e > entry) { entry = e; from = p; }
			}
			int erec = -1;
			if (from >= 0) {
				if (exmade[from] < 0)
					exmade[from] = add_record(&recs, &nrec, &rcap, nodes[from].phone, exrec[from], (long)t - 1, exac[from]);
				erec = exmade[from];
			}
			for (int j = 0; j < nq->nem; j++) {
				int v = nq->base + j;
				double sc_best = from >= 0 ? entry + nq->a[j + 1] : -INFINITY, acb = from >= 0 ? exac[from] : 0;
				int rb = erec;
				for (int i = 0; i < nq->nem; i++) {
					double s2 = cur.score[nq->base + i] + nq->a[(i + 1) * nq->n + j + 1];
					if (s2 > sc_best) {
						sc_best = s2;
						acb = cur.ac[nq->base + i];
						rb = cur.rec[nq->base + i];
					}
				}
				if (sc_best == -INFINITY || sc_best < best_prev - beam) {
					nxt.score[v] = -INFINITY;
					continue;
				}
				double l = hmm_scorer_state(&sc, state_hmm[v]);
				nxt.score[v] = sc_best + l;
				nxt.ac[v] = acb + l;
				nxt.rec[v] = rb;
				if (nxt.score[v] > best) best = nxt.score[v];
			}
		}
		for (int v = 0; v < S; v++)
			if (nxt.score[v] < best - beam) nxt.score[v] = -INFINITY;
		struct token_set tmp = cur; cur = nxt; nxt = tmp;
	}
	/* the end: leave silE (else the best exit of any phone) */
	int endnode = node_of[g->sile], bestnode = -1;
	double fin = -INFINITY, finac = 0;
	int finrec = -1;
	for (int pass = 0; pass < 2 && bestnode < 0; pass++)
		for (int p = 0; p < nn; p++) {
			if (pass == 0 && p != endnode) continue;
			const struct node *np = &nodes[p];
			for (int s = 0; s < np->nem; s++) {
				int v = np->base + s;
				double e = cur.score[v] + (pass == 0 ? np->a[(s + 1) * np->n + np->n - 1] : 0);
				if (e > fin) { fin = e; finac = cur.ac[v]; finrec = cur.rec[v]; bestnode = p; }
			}
		}
	out->total = fin;
	out->acoustic = finac;
	out->beam_used = beam;
	out->fallback = bestnode != endnode;
	if (bestnode >= 0) {
		int last = add_record(&recs, &nrec, &rcap, nodes[bestnode].phone, finrec, (long)T - 1, finac);
		size_t count = 0;
		for (int r = last; r >= 0; r = recs[r].prev) count++;
		out->segs = xcalloc(count, sizeof *out->segs);
		out->count = count;
		size_t k = count;
		for (int r = last; r >= 0; r = recs[r].prev) {
			struct align_seg *sg = &out->segs[--k];
			const struct record *pr = recs[r].prev >= 0 ? &recs[recs[r].prev] : NULL;
			snprintf(sg->name, sizeof sg->name, "%s", g->names[recs[r].phone]);
			snprintf(sg->model, sizeof sg->model, "%s", g->names[recs[r].phone]);
			sg->first = pr ? pr->last + 1 : 0;
			sg->frames = recs[r].last - sg->first + 1;
			sg->score = (recs[r].acoustic - (pr ? pr->acoustic : 0)) / (double)(sg->frames > 0 ? sg->frames : 1);
		}
	}
	out->peak_bytes = rcap * sizeof *recs;
	free(recs);
	free(arc);
	free(state_hmm);
	free(ex);
	free(exac);
	free(exrec);
	free(exmade);
	tokens_free(&cur);
	tokens_free(&nxt);
	hmm_scorer_free(&sc);
}
