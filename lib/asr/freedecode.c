/* freedecode.c - token-passing Viterbi phoneme recognition under the
 * syllable grammar (see freedecode.h). */
#include "asr/freedecode.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

#define HMM_MAX 8            /* emitting states of one HMM */
#define PH_MAX 64            /* distinct phones of the units, and the silence context */
#define PSET_HASH 65536      /* slots of the pseudo-state table (a power of two) */
#define PSEUDO_BEST 3        /* a pseudo-state scores the mean of its best 3 states */

/* One HMM's emitting states: entry, exit and transition log probabilities. */
struct hmmloc {
	int n;                   /* emitting states, 0: not made yet */
	float entry[HMM_MAX], exit[HMM_MAX];
	float trans[HMM_MAX][HMM_MAX];
};

/* A unit in one context: its one or two HMMs, chosen for its left context
 * and the set of right contexts (first phones of its successors) it may
 * exit into. */
struct node {
	int unit, group;         /* grammar unit, entry group */
	int hmm[2], nph;
	int base, nem, split;    /* first global state, emitting states, local index of the second phone's first */
	uint64_t rmask;          /* right contexts this node may exit into */
	int pset[HMM_MAX];       /* the last phone's states: pseudo-state sets, -1: its own */
	char model[2][32];       /* logical names used */
};

struct record {
	int node, prev;          /* node, previous record (-1: none) */
	long last, mid;          /* last frame of the unit; first frame of its second phone */
	double acoustic, acmid;  /* acoustic score up to its end; before its second phone */
};

struct token {
	double score, ac, acmid; /* path score, its acoustic part, that before the unit's second phone */
	long mid;                /* first frame of the unit's second phone */
	int rec;                 /* record of the unit before */
};

/* The search network. */
struct net {
	int nph, sil;                    /* context phones; index of the silence context */
	char ph[PH_MAX][8];
	int *first, *last;               /* per unit: context index of its first and last phone */
	struct hmmloc *loc;              /* per model of the set, made for those used */
	int *cd_memo;                    /* per (l, p, r): find_cd's answer + 1, 0: not looked up */
	bool pseudo;                     /* right contexts by pseudo-phones (else one node each) */
	int npset, *pset_start, *pset_mem, *pset_hash;   /* pseudo-state sets: their states */
	size_t pset_cap, pmem_n, pmem_cap;
	int nnode, S;
	size_t node_cap;
	struct node *nodes;
	int *ep_group;                   /* per entry point (left * g->n + unit): its group, -1: none */
	int ngroup, *group_first, *group_count;   /* the nodes a group enters */
	int *succ_start, *succ;          /* per unit: allowed successors */
	float *succ_lp;                  /* and their log P */
};

void free_options_default(struct free_options *opt)
{
	opt->beam = 0;
	opt->lm_weight = -1;
	opt->penalty = FREE_DEFAULT_PENALTY;
	opt->pseudo_contexts = false;
}

static bool context_dependent(const struct hmm_set *set)
{
	for (size_t i = 0; i < set->nlogical; i++)
		if (strchr(set->logical[i].name, '+') || strchr(set->logical[i].name, '-'))
			return true;
	return false;
}

double free_lm_weight(const struct free_options *opt, const struct hmm_set *set)
{
	if (opt->lm_weight >= 0)
		return opt->lm_weight;
	return context_dependent(set) ? FREE_DEFAULT_LM_WEIGHT_CD : FREE_DEFAULT_LM_WEIGHT;
}

double free_beam(const struct free_options *opt, const struct hmm_set *set)
{
	if (opt->beam > 0)
		return opt->beam;
	return context_dependent(set) && !opt->pseudo_contexts ? FREE_DEFAULT_BEAM_EXACT : FREE_DEFAULT_BEAM;
}

double free_compare_score(const struct align_result *r, const struct free_options *opt, const struct hmm_set *set,
                          double lmw)
{
	return r->total + (lmw - free_lm_weight(opt, set)) * r->lm;
}

void free_check_model(const struct hmm_set *set)
{
	static const char *const need[] = { "silB", "silE", "a", "i", "u", "e", "o" };
	for (size_t i = 0; i < sizeof need / sizeof *need; i++)
		if (hmm_find(set, need[i]) < 0)
			die_input(set->source, 0, "the model has no HMM '%s' (free mode needs context-free phones)", need[i]);
}

static bool is_sil(const char *p)
{
	return strcmp(p, "silB") == 0 || strcmp(p, "silE") == 0 || strcmp(p, "sp") == 0;
}

static int ctx_index(struct net *n, const char *p)
{
	if (is_sil(p))
		return n->sil;
	for (int i = 0; i < n->nph; i++)
		if (strcmp(n->ph[i], p) == 0)
			return i;
	if (n->nph == PH_MAX - 1)
		die("free mode: more than %d phones", PH_MAX - 1);
	snprintf(n->ph[n->nph], 8, "%s", p);
	return n->nph++;
}

/* The name of phone p between contexts l and r (context indices, the
 * silence's: none) in fallback kind k: 0 "l-p+r", 1 "l-p", 2 "p+r", 3 p. */
static void cd_name(const struct net *n, int l, int p, int r, int k, char *name)
{
	const char *L = k < 2 ? n->ph[l] : NULL, *R = k % 2 == 0 && k < 3 ? n->ph[r] : NULL;
	snprintf(name, 32, "%s%s%s%s%s", L ? L : "", L ? "-" : "", n->ph[p], R ? "+" : "", R ? R : "");
}

/* The HMM of phone p between contexts l and r (context indices, the
 * silence's: none): the triphone "l-p+r" when the model lists it, else
 * "l-p", "p+r", p; *kind says which.  Looked up once per triple. */
static int find_cd(struct net *n, const struct hmm_set *set, int l, int p, int r, int *kind)
{
	int *memo = &n->cd_memo[((size_t)l * PH_MAX + (size_t)p) * PH_MAX + (size_t)r];
	if (*memo == 0) {
		*memo = -1;
		for (int k = 0; k < 4 && *memo < 0; k++) {
			if ((k < 2 && l == n->sil) || (k % 2 == 0 && k < 3 && r == n->sil))
				continue;
			char name[32];
			cd_name(n, l, p, r, k, name);
			int m = hmm_find(set, name);
			if (m >= 0)
				*memo = m * 4 + k + 1;
		}
	}
	if (*memo < 0)
		return -1;
	*kind = (*memo - 1) % 4;
	return (*memo - 1) / 4;
}

/* The local structure of HMM m; false when it has too many states. */
static bool loc_make(struct net *n, const struct hmm_set *set, int m)
{
	struct hmmloc *l = &n->loc[m];
	const struct hmm_model *hm = &set->models[m];
	if (l->n > 0)
		return true;
	if (hm->n - 2 > HMM_MAX || hm->n < 3)
		return false;
	const float *a = set->trans[hm->trans].logp;
	int len = hm->n;
	l->n = len - 2;
	for (int i = 0; i < HMM_MAX; i++) {
		l->entry[i] = l->exit[i] = -INFINITY;
		for (int j = 0; j < HMM_MAX; j++)
			l->trans[i][j] = -INFINITY;
	}
	for (int s = 1; s < len - 1; s++) {
		l->entry[s - 1] = a[s];
		l->exit[s - 1] = a[s * len + len - 1];
		for (int s2 = 1; s2 < len - 1; s2++)
			l->trans[s - 1][s2 - 1] = a[s * len + s2];
	}
	return true;
}

/* The index of the pseudo-state set of the n states mem (made once). */
static int pset_get(struct net *n, const int *mem, int cnt)
{
	unsigned key = 2166136261u;
	for (int i = 0; i < cnt; i++)
		key = (key ^ (unsigned)mem[i]) * 16777619u;
	unsigned slot = key & (PSET_HASH - 1);
	for (; n->pset_hash[slot] >= 0; slot = (slot + 1) & (PSET_HASH - 1)) {
		int p = n->pset_hash[slot], c = n->pset_start[p + 1] - n->pset_start[p];
		if (c == cnt && memcmp(n->pset_mem + n->pset_start[p], mem, sizeof(int) * (size_t)cnt) == 0)
			return p;
	}
	if (n->npset >= PSET_HASH / 2)
		die("free mode: more than %d pseudo-states", PSET_HASH / 2);
	GROW(n->pset_start, n->pset_cap, (size_t)n->npset + 2);
	GROW(n->pset_mem, n->pmem_cap, n->pmem_n + (size_t)cnt);
	memcpy(n->pset_mem + n->pmem_n, mem, sizeof(int) * (size_t)cnt);
	n->pmem_n += (size_t)cnt;
	n->pset_start[n->npset + 1] = (int)n->pmem_n;
	n->pset_hash[slot] = n->npset;
	return n->npset++;
}

static void add_node(struct net *n, const struct hmm_set *set, int unit, const int *h, int nph, uint64_t rmask,
                     char model[2][32])
{
	for (int k = 0; k < nph; k++)
		if (!loc_make(n, set, h[k]))
			return;
	GROW(n->nodes, n->node_cap, n->nnode + 1);
	struct node *nd = &n->nodes[n->nnode++];
	nd->unit = unit;
	nd->nph = nph;
	nd->hmm[0] = h[0];
	nd->hmm[1] = nph == 2 ? h[1] : -1;
	nd->split = n->loc[h[0]].n;
	nd->nem = nd->split + (nph == 2 ? n->loc[h[1]].n : 0);
	nd->rmask = rmask;
	for (int i = 0; i < HMM_MAX; i++)
		nd->pset[i] = -1;
	nd->base = n->S;
	memcpy(nd->model, model, sizeof nd->model);
	n->S += nd->nem;
}

/* Nodes of unit u after left context l: one per distinct HMM of its last
 * phone over the right contexts its successors give. */
static void unit_nodes(struct net *n, const struct hmm_set *set, const struct phone_grammar *g, int u, int l)
{
	const struct pg_unit *un = &g->units[u];
	const char *L = l == n->sil ? NULL : n->ph[l];
	char model[2][32] = { "", "" };
	int h[2];
	uint64_t rs = 0;   /* the right contexts */
	for (int s = n->succ_start[u]; s < n->succ_start[u + 1]; s++)
		rs |= (uint64_t)1 << n->first[n->succ[s]];
	if (is_sil(un->ph[0])) {
		snprintf(model[0], 32, "%s", un->ph[0]);
		h[0] = hmm_find(set, un->ph[0]);
		if (h[0] >= 0)
			add_node(n, set, u, h, 1, rs, model);
		return;
	}
	int k = un->nph - 1, kind;   /* the last phone */
	if (un->nph == 2) {
		if ((h[0] = find_cd(n, set, l, n->first[u], n->last[u], &kind)) < 0)
			return;
		cd_name(n, l, n->first[u], n->last[u], kind, model[0]);
	}
	const char *X = un->nph == 2 ? un->ph[0] : L;
	int xi = un->nph == 2 ? n->first[u] : l;
	/* the last phone's HMM for each right context; one node per distinct one */
	int hm[PH_MAX], kd[PH_MAX];
	for (int r = 0; r < n->nph + 1; r++) {
		int ri = r == n->nph ? n->sil : r;
		hm[ri] = -1;
		if (!(rs >> ri & 1))
			continue;
		hm[ri] = find_cd(n, set, xi, n->last[u], ri, &kd[ri]);
	}
	if (n->pseudo) {
		/* one node whose last phone is the pseudo-phone of all: each
		 * state scores the best of the distinct HMMs' states there */
		int d[PH_MAX], nd = 0, r0 = -1;
		for (int r = 0; r < PH_MAX; r++) {
			if (!(rs >> r & 1) || hm[r] < 0)
				continue;
			if (r0 < 0)
				r0 = r;
			bool seen = false;
			for (int i = 0; i < nd && !seen; i++)
				seen = d[i] == hm[r];
			if (!seen && set->models[hm[r]].n == set->models[hm[r0]].n)
				d[nd++] = hm[r];
		}
		if (r0 < 0)
			return;
		h[k] = hm[r0];
		if (nd == 1)
			cd_name(n, xi, n->last[u], r0, kd[r0], model[k]);
		else
			snprintf(model[k], 32, "%s%s%s+*", X ? X : "", X ? "-" : "", un->ph[k]);
		add_node(n, set, u, h, un->nph, rs, model);
		if (nd > 1 && n->nnode > 0 && n->nodes[n->nnode - 1].unit == u) {
			struct node *no = &n->nodes[n->nnode - 1];
			int ns = set->models[h[k]].n - 2, mem[PH_MAX];
			for (int s = 0; s < ns; s++) {
				for (int i = 0; i < nd; i++)
					mem[i] = set->models[d[i]].state[s];
				no->pset[s] = pset_get(n, mem, nd);
			}
		}
		return;
	}
	uint64_t done = 0;
	for (int r = 0; r < PH_MAX; r++) {
		if (!(rs >> r & 1) || (done >> r & 1) || hm[r] < 0)
			continue;
		uint64_t mask = 0;
		for (int r2 = r; r2 < PH_MAX; r2++)
			if ((rs >> r2 & 1) && hm[r2] == hm[r])
				mask |= (uint64_t)1 << r2;
		done |= mask;
		h[k] = hm[r];
		cd_name(n, xi, n->last[u], r, kd[r], model[k]);
		add_node(n, set, u, h, un->nph, mask, model);
	}
}

static void net_build(struct net *n, const struct hmm_set *set, const struct phone_grammar *g, bool pseudo)
{
	memset(n, 0, sizeof *n);
	n->sil = PH_MAX - 1;
	n->loc = xcalloc(set->nmodels, sizeof *n->loc);
	n->cd_memo = xcalloc((size_t)PH_MAX * PH_MAX * PH_MAX, sizeof *n->cd_memo);
	n->pseudo = pseudo;
	n->pset_hash = xmalloc(sizeof(int) * PSET_HASH);
	for (int i = 0; i < PSET_HASH; i++)
		n->pset_hash[i] = -1;
	GROW(n->pset_start, n->pset_cap, 1);
	n->pset_start[0] = 0;
	n->first = xmalloc(sizeof(int) * (size_t)g->n);
	n->last = xmalloc(sizeof(int) * (size_t)g->n);
	for (int u = 0; u < g->n; u++) {
		n->first[u] = ctx_index(n, g->units[u].ph[0]);
		n->last[u] = ctx_index(n, g->units[u].ph[g->units[u].nph - 1]);
	}
	n->succ_start = xmalloc(sizeof(int) * (size_t)(g->n + 1));
	int ns = 0;
	for (int u = 0; u < g->n; u++)
		for (int v = 0; v < g->n; v++)
			ns += g->logp[(size_t)u * (size_t)g->n + (size_t)v] > -INFINITY;
	n->succ = xmalloc(sizeof(int) * (size_t)(ns + 1));
	n->succ_lp = xmalloc(sizeof(float) * (size_t)(ns + 1));
	ns = 0;
	for (int u = 0; u < g->n; u++) {
		n->succ_start[u] = ns;
		for (int v = 0; v < g->n; v++) {
			float lp = g->logp[(size_t)u * (size_t)g->n + (size_t)v];
			if (lp > -INFINITY) {
				n->succ[ns] = v;
				n->succ_lp[ns++] = lp;
			}
		}
	}
	n->succ_start[g->n] = ns;
	/* the left contexts each unit can have */
	uint64_t *lefts = xcalloc((size_t)g->n, sizeof *lefts);
	for (int u = 0; u < g->n; u++)
		for (int s = n->succ_start[u]; s < n->succ_start[u + 1]; s++)
			lefts[n->succ[s]] |= (uint64_t)1 << n->last[u];
	lefts[g->silb] |= (uint64_t)1 << n->sil;
	/* the nodes of each unit and left context; contexts whose nodes come
	 * out the same (a context-free model: all) share one group */
	size_t nep = (size_t)PH_MAX * (size_t)g->n;
	n->ep_group = xmalloc(sizeof(int) * nep);
	n->group_first = xmalloc(sizeof(int) * nep);
	n->group_count = xmalloc(sizeof(int) * nep);
	for (size_t e = 0; e < nep; e++)
		n->ep_group[e] = -1;
	for (int u = 0; u < g->n; u++) {
		int g0 = n->ngroup;
		for (int l = 0; l < PH_MAX; l++) {
			if (!(lefts[u] >> l & 1))
				continue;
			int first = n->nnode, S0 = n->S;
			unit_nodes(n, set, g, u, l);
			int cnt = n->nnode - first, gi = g0;
			for (; gi < n->ngroup; gi++) {
				bool same = n->group_count[gi] == cnt;
				for (int k = 0; k < cnt && same; k++) {
					const struct node *a = &n->nodes[n->group_first[gi] + k], *b = &n->nodes[first + k];
					same = a->hmm[0] == b->hmm[0] && a->hmm[1] == b->hmm[1] && a->rmask == b->rmask
					       && memcmp(a->pset, b->pset, sizeof a->pset) == 0;
				}
				if (same)
					break;
			}
			if (gi < n->ngroup) {
				n->nnode = first;
				n->S = S0;
			} else {
				n->group_first[gi] = first;
				n->group_count[gi] = cnt;
				for (int k = first; k < n->nnode; k++)
					n->nodes[k].group = gi;
				n->ngroup++;
			}
			n->ep_group[(size_t)l * (size_t)g->n + (size_t)u] = gi;
		}
	}
	free(lefts);
}

static void net_free(struct net *n)
{
	free(n->first);
	free(n->last);
	free(n->loc);
	free(n->cd_memo);
	free(n->nodes);
	free(n->pset_start);
	free(n->pset_mem);
	free(n->pset_hash);
	free(n->ep_group);
	free(n->group_first);
	free(n->group_count);
	free(n->succ_start);
	free(n->succ);
	free(n->succ_lp);
}

static struct token *tokens_alloc(int S)
{
	struct token *t = xmalloc(sizeof *t * (size_t)(S > 0 ? S : 1));
	for (int v = 0; v < S; v++)
		t[v].score = -INFINITY;
	return t;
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

/* The rows log P(v | w u) of the language model used in one decoding,
 * made when first needed. */
struct lm_cache {
	int *row;            /* w * n + u -> offset / n in mem, -1: not made */
	float *mem;
	size_t nrow, cap;
};

static void lm_cache_init(struct lm_cache *c, const struct phone_grammar *g)
{
	memset(c, 0, sizeof *c);
	if (!g->trigram)
		return;
	c->row = xmalloc(sizeof(int) * (size_t)g->n * (size_t)g->n);
	for (size_t k = 0; k < (size_t)g->n * (size_t)g->n; k++)
		c->row[k] = -1;
}

/* log P(. | w u): the bigram's row of u without a trigram or w (< 0). */
static const float *lm_row(struct lm_cache *c, const struct phone_grammar *g, int w, int u)
{
	if (!g->trigram || w < 0)
		return g->logp + (size_t)u * (size_t)g->n;
	int *r = &c->row[(size_t)w * (size_t)g->n + (size_t)u];
	if (*r < 0) {
		GROW(c->mem, c->cap, (c->nrow + 1) * (size_t)g->n);
		phone_grammar_row(g, w, u, c->mem + c->nrow * (size_t)g->n);
		*r = (int)c->nrow++;
	}
	return c->mem + (size_t)*r * (size_t)g->n;
}

/* A pseudo-state's log-likelihood, once a frame: the mean of the best
 * PSEUDO_BEST of its states' (Julius' "-iwcd1 best N"). */
static float pseudo_loglik(struct hmm_scorer *sc, const struct net *n, int p, long t, long *stamp, float *cache)
{
	if (stamp[p] != t) {
		float top[PSEUDO_BEST];   /* descending */
		int k = 0;
		for (int i = n->pset_start[p]; i < n->pset_start[p + 1]; i++) {
			float l = hmm_scorer_state(sc, n->pset_mem[i]);
			int j;
			if (k < PSEUDO_BEST)
				j = k++;
			else if (l > top[PSEUDO_BEST - 1])
				j = PSEUDO_BEST - 1;
			else
				continue;
			for (; j > 0 && l > top[j - 1]; j--)
				top[j] = top[j - 1];
			top[j] = l;
		}
		float sum = 0;
		for (int j = 0; j < k; j++)
			sum += top[j];
		stamp[p] = t;
		cache[p] = sum / (float)k;
	}
	return cache[p];
}

void free_decode(const struct hmm_set *set, const struct phone_grammar *g, const float *frames, size_t T,
                 const struct free_options *opt, struct align_result *out)
{
	memset(out, 0, sizeof *out);
	double beam = free_beam(opt, set), lmw = free_lm_weight(opt, set);
	struct net net;
	net_build(&net, set, g, opt->pseudo_contexts);
	const struct node *nodes = net.nodes;
	const struct hmmloc *loc = net.loc;
	int nn = net.nnode, S = net.S;
	int *state_id = xmalloc(sizeof(int) * (size_t)(S > 0 ? S : 1));
	int *state_set = xmalloc(sizeof(int) * (size_t)(S > 0 ? S : 1));
	for (int k = 0; k < nn; k++)
		for (int s = 0; s < nodes[k].nem; s++) {
			int ph = s >= nodes[k].split, ls = s - (ph ? nodes[k].split : 0);
			state_id[nodes[k].base + s] = set->models[nodes[k].hmm[ph]].state[ls];
			state_set[nodes[k].base + s] = ph == nodes[k].nph - 1 ? nodes[k].pset[ls] : -1;
		}
	long *pstamp = xmalloc(sizeof(long) * (size_t)(net.npset + 1));
	float *pcache = xmalloc(sizeof(float) * (size_t)(net.npset + 1));
	for (int i = 0; i < net.npset; i++)
		pstamp[i] = -1;
#define STATE_LOGLIK(v, t) (state_set[v] < 0 ? hmm_scorer_state(&sc, state_id[v]) : pseudo_loglik(&sc, &net, state_set[v], (long)(t), pstamp, pcache))
	size_t ngr = (size_t)net.ngroup + 1;
	double *ep_score = xmalloc(sizeof(double) * ngr);
	int *ep_from = xmalloc(sizeof(int) * ngr), *ep_list = xmalloc(sizeof(int) * ngr);
	for (size_t e = 0; e < ngr; e++)
		ep_score[e] = -INFINITY;
	int *active = xmalloc(sizeof(int) * (size_t)(nn + 1)), *todo = xmalloc(sizeof(int) * (size_t)(nn + 1));
	long *stamp = xmalloc(sizeof(long) * (size_t)(nn + 1));
	int *exmade = xmalloc(sizeof(int) * (size_t)(nn + 1));
	struct record *exr = xmalloc(sizeof(struct record) * (size_t)(nn + 1));
	for (int k = 0; k < nn; k++)
		stamp[k] = -1;
	int nactive = 0;
	double *ubest = xmalloc(sizeof(double) * (size_t)g->n * PH_MAX);
	int *unode = xmalloc(sizeof(int) * (size_t)g->n * PH_MAX), *ulist = xmalloc(sizeof(int) * (size_t)g->n);
	bool *utouched = xcalloc((size_t)g->n, sizeof *utouched);
	for (size_t k = 0; k < (size_t)g->n * PH_MAX; k++)
		ubest[k] = -INFINITY;

	struct lm_cache lmc;
	lm_cache_init(&lmc, g);
	struct token *cur = tokens_alloc(S), *nxt = tokens_alloc(S);
	struct record *recs = NULL;
	size_t nrec = 0, rcap = 0;
	struct hmm_scorer sc;
	hmm_scorer_init(&sc, set);

	/* frame 0: silB's entry states */
	int g0 = net.ep_group[(size_t)net.sil * (size_t)g->n + (size_t)g->silb];
	double best = -INFINITY;
	hmm_scorer_frame(&sc, 0, frames);
	for (int k = g0 < 0 ? 0 : net.group_first[g0]; g0 >= 0 && k < net.group_first[g0] + net.group_count[g0]; k++) {
		const struct hmmloc *h0 = &loc[nodes[k].hmm[0]];
		for (int s = 0; s < h0->n; s++)
			if (h0->entry[s] > -INFINITY) {
				int v = nodes[k].base + s;
				double l = STATE_LOGLIK(v, 0);
				cur[v].score = h0->entry[s] + l;
				cur[v].ac = l;
				cur[v].acmid = 0;
				cur[v].mid = -1;
				cur[v].rec = -1;
				if (cur[v].score > best) best = cur[v].score;
			}
		active[nactive++] = k;
	}
	for (size_t t = 1; t < T; t++) {
		hmm_scorer_frame(&sc, (long)t, frames + t * (size_t)set->dim);
		double best_prev = best;
		/* exits at frame t-1 within the beam, into the entry points of their successors */
		int ntodo = 0, nepl = 0, nul = 0, nold = nactive;   /* todo[0..nold-1]: nodes holding tokens */
		for (int a = 0; a < nactive; a++) {
			int p = active[a];
			const struct node *np = &nodes[p];
			const struct hmmloc *hl = &loc[np->hmm[np->nph - 1]];
			int off = np->nph == 2 ? np->split : 0;
			stamp[p] = (long)t;
			todo[ntodo++] = p;
			exmade[p] = -1;
			double e = -INFINITY;
			int bs = -1;
			for (int s = 0; s < hl->n; s++) {
				double x = cur[np->base + off + s].score + hl->exit[s];
				if (x > e) { e = x; bs = np->base + off + s; }
			}
			if (bs < 0 || e < best_prev - beam)
				continue;
			exr[p] = (struct record){ p, cur[bs].rec, (long)t - 1, cur[bs].mid, cur[bs].ac, cur[bs].acmid };
			if (g->trigram) {
				/* the language model depends on the unit before too: this
				 * node's exit into each successor it leads to */
				int u = np->unit, w = cur[bs].rec >= 0 ? nodes[recs[cur[bs].rec].node].unit : -1;
				const float *lp = lm_row(&lmc, g, w, u);
				size_t lbase = (size_t)net.last[u] * (size_t)g->n;
				for (int s = net.succ_start[u]; s < net.succ_start[u + 1]; s++) {
					int v = net.succ[s];
					int ep = net.ep_group[lbase + (size_t)v];
					if (!(np->rmask >> net.first[v] & 1) || ep < 0)
						continue;
					double x = e + lmw * lp[v] + opt->penalty;
					if (x < best_prev - beam)
						continue;
					if (ep_score[ep] == -INFINITY)
						ep_list[nepl++] = ep;
					if (x > ep_score[ep]) { ep_score[ep] = x; ep_from[ep] = p; }
				}
				continue;
			}
			/* the unit's best exit for each right context */
			double *ub = ubest + (size_t)np->unit * PH_MAX;
			int *un = unode + (size_t)np->unit * PH_MAX;
			if (!utouched[np->unit]) {
				utouched[np->unit] = true;
				ulist[nul++] = np->unit;
			}
			for (uint64_t m = np->rmask; m; m &= m - 1) {
				int r = __builtin_ctzll(m);
				if (e > ub[r]) { ub[r] = e; un[r] = p; }
			}
		}
		for (int k = 0; k < nul; k++) {
			int u = ulist[k];
			double *ub = ubest + (size_t)u * PH_MAX;
			const int *un = unode + (size_t)u * PH_MAX;
			size_t lbase = (size_t)net.last[u] * (size_t)g->n;
			for (int s = net.succ_start[u]; s < net.succ_start[u + 1]; s++) {
				int v = net.succ[s], r = net.first[v];
				int ep = net.ep_group[lbase + (size_t)v];
				if (ub[r] == -INFINITY || ep < 0)
					continue;
				double x = ub[r] + lmw * net.succ_lp[s] + opt->penalty;
				if (x < best_prev - beam)
					continue;
				if (ep_score[ep] == -INFINITY)
					ep_list[nepl++] = ep;
				if (x > ep_score[ep]) { ep_score[ep] = x; ep_from[ep] = un[r]; }
			}
			for (int r = 0; r < PH_MAX; r++)
				ub[r] = -INFINITY;
			utouched[u] = false;
		}
		for (int k = 0; k < nepl; k++) {
			int ep = ep_list[k];
			for (int q = net.group_first[ep]; q < net.group_first[ep] + net.group_count[ep]; q++)
				if (stamp[q] != (long)t) {
					stamp[q] = (long)t;
					todo[ntodo++] = q;
				}
		}
		best = -INFINITY;
		for (int k = 0; k < ntodo; k++) {
			int q = todo[k];
			const struct node *nq = &nodes[q];
			const struct hmmloc *h0 = &loc[nq->hmm[0]], *h1 = nq->nph == 2 ? &loc[nq->hmm[1]] : h0;
			int split = nq->split;
			const struct token *cs = cur + nq->base;
			double entry = ep_score[nq->group];
			int from = entry > -INFINITY ? ep_from[nq->group] : -1;
			int erec = -1;
			if (from >= 0) {
				if (exmade[from] < 0)
					exmade[from] = add_record(&recs, &nrec, &rcap, exr[from]);
				erec = exmade[from];
			}
			if (k >= nold) {
				/* a node just entered: only its entry states */
				for (int j = 0; j < nq->nem; j++) {
					int v = nq->base + j;
					double sb = j < split ? entry + h0->entry[j] : -INFINITY;
					if (sb == -INFINITY || sb < best_prev - beam) {
						nxt[v].score = -INFINITY;
						continue;
					}
					double l = STATE_LOGLIK(v, t);
					nxt[v].score = sb + l;
					nxt[v].ac = exr[from].acoustic + l;
					nxt[v].rec = erec;
					nxt[v].mid = -1;
					nxt[v].acmid = 0;
					if (nxt[v].score > best) best = nxt[v].score;
				}
				continue;
			}
			for (int j = 0; j < nq->nem; j++) {
				int v = nq->base + j;
				double sb = from >= 0 && j < split ? entry + h0->entry[j] : -INFINITY;
				double acb = from >= 0 ? exr[from].acoustic : 0, amb = 0;
				int rb = erec, bi = -1;
				long mb = -1;
				bool cross = false;
				if (j < split) {
					for (int i = 0; i < split; i++)
						if (cs[i].score + h0->trans[i][j] > sb) { sb = cs[i].score + h0->trans[i][j]; bi = i; }
				} else {
					int jj = j - split;
					for (int i = 0; i < split; i++)
						if (cs[i].score + h0->exit[i] + h1->entry[jj] > sb) { sb = cs[i].score + h0->exit[i] + h1->entry[jj]; bi = i; cross = true; }
					for (int i = split; i < nq->nem; i++)
						if (cs[i].score + h1->trans[i - split][jj] > sb) { sb = cs[i].score + h1->trans[i - split][jj]; bi = i; cross = false; }
				}
				if (bi >= 0) {
					int u = nq->base + bi;
					acb = cur[u].ac;
					rb = cur[u].rec;
					if (cross) { mb = (long)t; amb = cur[u].ac; }
					else { mb = cur[u].mid; amb = cur[u].acmid; }
				}
				if (sb == -INFINITY || sb < best_prev - beam) {
					nxt[v].score = -INFINITY;
					continue;
				}
				double l = STATE_LOGLIK(v, t);
				nxt[v].score = sb + l;
				nxt[v].ac = acb + l;
				nxt[v].rec = rb;
				nxt[v].mid = mb;
				nxt[v].acmid = amb;
				if (nxt[v].score > best) best = nxt[v].score;
			}
		}
		for (int k = 0; k < nepl; k++)
			ep_score[ep_list[k]] = -INFINITY;
		/* prune; a node without tokens leaves the active list with both
		 * of its token sets cleared */
		nactive = 0;
		for (int k = 0; k < ntodo; k++) {
			int q = todo[k];
			const struct node *nq = &nodes[q];
			bool alive = false;
			for (int s = 0; s < nq->nem; s++) {
				int v = nq->base + s;
				if (nxt[v].score < best - beam)
					nxt[v].score = -INFINITY;
				else
					alive = true;
			}
			if (alive)
				active[nactive++] = q;
			else
				for (int s = 0; s < nq->nem; s++)
					cur[nq->base + s].score = -INFINITY;
		}
		struct token *tmp = cur; cur = nxt; nxt = tmp;
	}
	/* the end: leave silE (else the best token of any unit) */
	int bestnode = -1, bs = -1;
	double fin = -INFINITY;
	for (int pass = 0; pass < 2 && bestnode < 0; pass++)
		for (int a = 0; a < nactive; a++) {
			int p = active[a];
			const struct node *np = &nodes[p];
			if (pass == 0 && np->unit != g->sile) continue;
			const struct hmmloc *hl = &loc[np->hmm[np->nph - 1]];
			int off = np->nph == 2 ? np->split : 0;
			for (int s = 0; s < np->nem; s++) {
				int v = np->base + s;
				double e = cur[v].score + (pass == 0 ? (s >= off ? hl->exit[s - off] : -INFINITY) : 0);
				if (e > fin) { fin = e; bs = v; bestnode = p; }
			}
		}
	out->total = fin;
	out->beam_used = beam;
	out->fallback = bestnode < 0 || nodes[bestnode].unit != g->sile;
	if (bestnode >= 0) {
		out->acoustic = cur[bs].ac;
		int last = add_record(&recs, &nrec, &rcap,
		                      (struct record){ bestnode, cur[bs].rec, (long)T - 1, cur[bs].mid, cur[bs].ac, cur[bs].acmid });
		/* reverse the chain, then write the phones in time order */
		int n = 0;
		for (int r = last; r >= 0; r = recs[r].prev) n++;
		int *seq = xmalloc(sizeof(int) * (size_t)n);
		for (int r = last, k = n; r >= 0; r = recs[r].prev) seq[--k] = r;
		size_t cap = 0;
		long first = 0;
		double ac0 = 0;
		for (int k = 0; k < n; k++) {
			const struct record *rc = &recs[seq[k]];
			const struct node *nd = &nodes[rc->node];
			const struct pg_unit *u = &g->units[nd->unit];
			if (k > 0) {
				int w = k > 1 ? nodes[recs[seq[k - 2]].node].unit : -1;
				out->lm += lm_row(&lmc, g, w, nodes[recs[seq[k - 1]].node].unit)[nd->unit];
			}
			if (u->nph == 2 && rc->mid > first && rc->mid <= rc->last) {
				add_seg(out, &cap, u->ph[0], nd->model[0], first, rc->mid - 1, rc->acmid - ac0);
				add_seg(out, &cap, u->ph[1], nd->model[1], rc->mid, rc->last, rc->acoustic - rc->acmid);
			} else {
				add_seg(out, &cap, u->ph[0], nd->model[0], first, rc->last, rc->acoustic - ac0);
			}
			first = rc->last + 1;
			ac0 = rc->acoustic;
		}
		free(seq);
	}
	out->peak_bytes = rcap * sizeof *recs;
	free(recs);
	free(state_id);
	free(state_set);
	free(pstamp);
	free(pcache);
	free(ep_score);
	free(ep_from);
	free(ep_list);
	free(active);
	free(todo);
	free(stamp);
	free(exmade);
	free(exr);
	free(lmc.row);
	free(lmc.mem);
	free(ubest);
	free(unode);
	free(ulist);
	free(utouched);
	net_free(&net);
	free(cur);
	free(nxt);
	hmm_scorer_free(&sc);
}
