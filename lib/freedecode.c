/* freedecode.c - token-passing Viterbi phoneme recognition under the
 * syllable grammar (see freedecode.h). */
#include "freedecode.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "die.h"

#define NODE_MAX 16          /* emitting states of a unit (two HMMs) */

struct node {
	int unit;                /* grammar index */
	int base, nem;           /* first global state, emitting states */
	int split;               /* local index of the first state of the second phone (nem: none) */
	int hmm[2];
	char model[2][32];       /* logical names used */
	float entry[NODE_MAX], exit[NODE_MAX];
	float trans[NODE_MAX][NODE_MAX];   /* local i -> j */
};

struct record {
	int unit, prev;          /* grammar index, previous record (-1: none) */
	long last, mid;          /* last frame of the unit; first frame of its second phone */
	double acoustic, acmid;  /* acoustic score up to its end; before its second phone */
};

struct token_set {
	double *score, *ac, *acmid;
	int *rec;
	long *mid;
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

/* The HMM for phone p of a unit: within-unit context ("k+a", "k-a") when
 * the model lists it, else the phone itself; -1 when neither. */
static int unit_hmm(const struct hmm_set *set, const struct pg_unit *u, int k, char *name)
{
	if (u->nph == 2) {
		snprintf(name, 32, k == 0 ? "%s+%s" : "%s-%s", u->ph[0], u->ph[1]);
		int m = hmm_find(set, name);
		if (m >= 0)
			return m;
	}
	snprintf(name, 32, "%s", u->ph[k]);
	return hmm_find(set, name);
}

/* A unit's node: its HMMs chained; false when the model lacks one. */
static bool node_build(struct node *nd, const struct hmm_set *set, const struct pg_unit *u)
{
	memset(nd, 0, sizeof *nd);
	int off[3] = { 0 };
	const float *a[2];
	int n[2];
	for (int k = 0; k < u->nph; k++) {
		nd->hmm[k] = unit_hmm(set, u, k, nd->model[k]);
		if (nd->hmm[k] < 0)
			return false;
		const struct hmm_model *hm = &set->models[nd->hmm[k]];
		a[k] = set->trans[hm->trans].logp;
		n[k] = hm->n;
		off[k + 1] = off[k] + hm->n - 2;
	}
	nd->nem = off[u->nph];
	nd->split = u->nph == 2 ? off[1] : nd->nem;
	if (nd->nem > NODE_MAX)
		return false;
	for (int i = 0; i < NODE_MAX; i++) {
		nd->entry[i] = nd->exit[i] = -INFINITY;
		for (int j = 0; j < NODE_MAX; j++)
			nd->trans[i][j] = -INFINITY;
	}
	for (int k = 0; k < u->nph; k++)
		for (int s = 1; s < n[k] - 1; s++) {
			int i = off[k] + s - 1;
			for (int s2 = 1; s2 < n[k] - 1; s2++)
				nd->trans[i][off[k] + s2 - 1] = a[k][s * n[k] + s2];
			float out = a[k][s * n[k] + n[k] - 1];
			if (k + 1 < u->nph) {
				for (int s2 = 1; s2 < n[k + 1] - 1; s2++)
					if (out > -INFINITY && a[k + 1][s2] > -INFINITY)
						nd->trans[i][off[k + 1] + s2 - 1] = out + a[k + 1][s2];
			} else {
				nd->exit[i] = out;
			}
		}
	for (int s = 1; s < n[0] - 1; s++)
		nd->entry[s - 1] = a[0][s];
	return true;
}

static void tokens_alloc(struct token_set *t, int S)
{
	t->score = xmalloc(sizeof(double) * (size_t)S);
	t->ac = xmalloc(sizeof(double) * (size_t)S);
	t->acmid = xmalloc(sizeof(double) * (size_t)S);
	t->rec = xmalloc(sizeof(int) * (size_t)S);
	t->mid = xmalloc(sizeof(long) * (size_t)S);
	for (int v = 0; v < S; v++)
		t->score[v] = -INFINITY;
}

static void tokens_free(struct token_set *t)
{
	free(t->score);
	free(t->ac);
	free(t->acmid);
	free(t->rec);
	free(t->mid);
}

static int add_record(struct record **recs, size_t *n, size_t *cap, struct record r)
{
	GROW(*recs, *cap, *n + 1);
	(*recs)[*n] = r;
	return (int)(*n)++;
}

static void add_seg(struct align_result *out, size_t *cap, const char *name, const char *model, long first, long last,
                    double ac)
{
	GROW(out->segs, *cap, out->count + 1);
	struct align_seg *sg = &out->segs[out->count++];
	memset(sg, 0, sizeof *sg);
	snprintf(sg->name, sizeof sg->name, "%s", name);
	snprintf(sg->model, sizeof sg->model, "%s", model);
	sg->first = first;
	sg->frames = last - first + 1;
	sg->score = ac / (double)(sg->frames > 0 ? sg->frames : 1);
}

void free_decode(const struct hmm_set *set, const struct phone_grammar *g, const float *frames, size_t T,
                 const struct free_options *opt, struct align_result *out)
{
	memset(out, 0, sizeof *out);
	double beam = opt->beam > 0 ? opt->beam : FREE_DEFAULT_BEAM;
	struct node *nodes = xcalloc((size_t)g->n, sizeof *nodes);
	int nn = 0, S = 0, *node_of = xmalloc(sizeof(int) * (size_t)g->n);
	for (int i = 0; i < g->n; i++) {
		node_of[i] = -1;
		if (!node_build(&nodes[nn], set, &g->units[i]))
			continue;
		nodes[nn].unit = i;
		nodes[nn].base = S;
		S += nodes[nn].nem;
		node_of[i] = nn++;
	}
	/* arcs between nodes: for each q, its predecessors */
	float *arc = xmalloc(sizeof(float) * (size_t)nn * (size_t)nn);
	for (int p = 0; p < nn; p++)
		for (int q = 0; q < nn; q++) {
			float lp = g->logp[(size_t)nodes[p].unit * (size_t)g->n + (size_t)nodes[q].unit];
			arc[(size_t)q * (size_t)nn + (size_t)p] = lp > -INFINITY ? (float)(opt->lm_weight * lp + opt->penalty) : -INFINITY;
		}
	int *state_hmm = xmalloc(sizeof(int) * (size_t)S);
	for (int k = 0; k < nn; k++)
		for (int s = 0; s < nodes[k].nem; s++) {
			int ph = s >= nodes[k].split;
			int first = ph ? nodes[k].split : 0;
			state_hmm[nodes[k].base + s] = set->models[nodes[k].hmm[ph]].state[s - first];
		}

	struct token_set cur, nxt;
	tokens_alloc(&cur, S);
	tokens_alloc(&nxt, S);
	struct record *recs = NULL;
	size_t nrec = 0, rcap = 0;
	struct hmm_scorer sc;
	hmm_scorer_init(&sc, set);
	double *ex = xmalloc(sizeof(double) * (size_t)nn);
	int *exlist = xmalloc(sizeof(int) * (size_t)nn), *exmade = xmalloc(sizeof(int) * (size_t)nn);
	struct record *exr = xmalloc(sizeof(struct record) * (size_t)nn);

	/* frame 0: silB's entry states */
	const struct node *b = &nodes[node_of[g->silb]];
	hmm_scorer_frame(&sc, 0, frames);
	for (int s = 0; s < b->nem; s++)
		if (b->entry[s] > -INFINITY) {
			int v = b->base + s;
			double l = hmm_scorer_state(&sc, state_hmm[v]);
			cur.score[v] = b->entry[s] + l;
			cur.ac[v] = l;
			cur.acmid[v] = 0;
			cur.mid[v] = -1;
			cur.rec[v] = -1;
		}
	for (size_t t = 1; t < T; t++) {
		hmm_scorer_frame(&sc, (long)t, frames + t * (size_t)set->dim);
		double best_prev = -INFINITY;
		for (int v = 0; v < S; v++)
			if (cur.score[v] > best_prev) best_prev = cur.score[v];
		/* exits at frame t-1 within the beam */
		int nex = 0;
		for (int p = 0; p < nn; p++) {
			const struct node *np = &nodes[p];
			ex[p] = -INFINITY;
			exmade[p] = -1;
			int bs = -1;
			for (int s = 0; s < np->nem; s++) {
				double e = cur.score[np->base + s] + np->exit[s];
				if (e > ex[p]) { ex[p] = e; bs = np->base + s; }
			}
			if (bs < 0 || ex[p] < best_prev - beam) {
				ex[p] = -INFINITY;
				continue;
			}
			exlist[nex++] = p;
			exr[p] = (struct record){ np->unit, cur.rec[bs], (long)t - 1, cur.mid[bs], cur.ac[bs], cur.acmid[bs] };
		}
		double best = -INFINITY;
		for (int q = 0; q < nn; q++) {
			const struct node *nq = &nodes[q];
			const float *aq = arc + (size_t)q * (size_t)nn;
			double entry = -INFINITY;
			int from = -1;
			for (int k = 0; k < nex; k++) {
				int p = exlist[k];
				double e = ex[p] + aq[p];
				if (e > entry) { entry = e; from = p; }
			}
			bool any = from >= 0;
			for (int i = 0; i < nq->nem && !any; i++)
				any = cur.score[nq->base + i] > -INFINITY;
			if (!any) {
				for (int j = 0; j < nq->nem; j++)
					nxt.score[nq->base + j] = -INFINITY;
				continue;
			}
			int erec = -1;
			if (from >= 0) {
				if (exmade[from] < 0)
					exmade[from] = add_record(&recs, &nrec, &rcap, exr[from]);
				erec = exmade[from];
			}
			for (int j = 0; j < nq->nem; j++) {
				int v = nq->base + j;
				double sb = from >= 0 ? entry + nq->entry[j] : -INFINITY, acb = from >= 0 ? exr[from].acoustic : 0, amb = 0;
				int rb = erec;
				long mb = -1;
				for (int i = 0; i < nq->nem; i++) {
					double s2 = cur.score[nq->base + i] + nq->trans[i][j];
					if (s2 > sb) {
						int u = nq->base + i;
						sb = s2;
						acb = cur.ac[u];
						rb = cur.rec[u];
						if (i < nq->split && j >= nq->split) { mb = (long)t; amb = cur.ac[u]; }
						else { mb = cur.mid[u]; amb = cur.acmid[u]; }
					}
				}
				if (sb == -INFINITY || sb < best_prev - beam) {
					nxt.score[v] = -INFINITY;
					continue;
				}
				double l = hmm_scorer_state(&sc, state_hmm[v]);
				nxt.score[v] = sb + l;
				nxt.ac[v] = acb + l;
				nxt.rec[v] = rb;
				nxt.mid[v] = mb;
				nxt.acmid[v] = amb;
				if (nxt.score[v] > best) best = nxt.score[v];
			}
		}
		for (int v = 0; v < S; v++)
			if (nxt.score[v] < best - beam) nxt.score[v] = -INFINITY;
		struct token_set tmp = cur; cur = nxt; nxt = tmp;
	}
	/* the end: leave silE (else the best token of any unit) */
	int endnode = node_of[g->sile], bestnode = -1, bs = -1;
	double fin = -INFINITY;
	for (int pass = 0; pass < 2 && bestnode < 0; pass++)
		for (int p = 0; p < nn; p++) {
			if (pass == 0 && p != endnode) continue;
			const struct node *np = &nodes[p];
			for (int s = 0; s < np->nem; s++) {
				int v = np->base + s;
				double e = cur.score[v] + (pass == 0 ? np->exit[s] : 0);
				if (e > fin) { fin = e; bs = v; bestnode = p; }
			}
		}
	out->total = fin;
	out->beam_used = beam;
	out->fallback = bestnode != endnode;
	if (bestnode >= 0) {
		out->acoustic = cur.ac[bs];
		int last = add_record(&recs, &nrec, &rcap,
		                      (struct record){ nodes[bestnode].unit, cur.rec[bs], (long)T - 1, cur.mid[bs], cur.ac[bs], cur.acmid[bs] });
		/* reverse the chain, then write the phones in time order */
		int n = 0;
		for (int r = last; r >= 0; r = recs[r].prev) n++;
		int *chain = xmalloc(sizeof(int) * (size_t)n);
		for (int r = last, k = n; r >= 0; r = recs[r].prev) chain[--k] = r;
		size_t cap = 0;
		long first = 0;
		double ac0 = 0;
		for (int k = 0; k < n; k++) {
			const struct record *rc = &recs[chain[k]];
			const struct pg_unit *u = &g->units[rc->unit];
			const struct node *nd = &nodes[node_of[rc->unit]];
			if (u->nph == 2 && rc->mid > first && rc->mid <= rc->last) {
				add_seg(out, &cap, u->ph[0], nd->model[0], first, rc->mid - 1, rc->acmid - ac0);
				add_seg(out, &cap, u->ph[1], nd->model[1], rc->mid, rc->last, rc->acoustic - rc->acmid);
			} else {
				add_seg(out, &cap, u->ph[0], nd->model[0], first, rc->last, rc->acoustic - ac0);
			}
			first = rc->last + 1;
			ac0 = rc->acoustic;
		}
		free(chain);
	}
	out->peak_bytes = rcap * sizeof *recs;
	free(recs);
	free(arc);
	free(state_hmm);
	free(ex);
	free(exlist);
	free(exmade);
	free(exr);
	free(nodes);
	free(node_of);
	tokens_free(&cur);
	tokens_free(&nxt);
	hmm_scorer_free(&sc);
}
