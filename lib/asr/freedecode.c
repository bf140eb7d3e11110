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

/* One decoding's search (after Julius' FSBeam, the work area of its
 * first pass): the network, the two token sets of the frame before and
 * the frame being made, the nodes holding tokens, the entry points that
 * exits reach, the unit-level back-pointer records, and the caches of the
 * state and language-model scores.  A frame is made in three phases:
 * search_exits (the exits of frame t-1 within the beam into the entry
 * points of their successors), search_propagate (the tokens within each
 * node, and into the nodes just entered) and search_prune (the beam, and
 * the list of nodes that still hold tokens); search_backtrace writes the
 * best path at the end. */
struct search {
	const struct hmm_set *set;
	const struct phone_grammar *g;
	const struct free_options *opt;
	double beam, lmw;
	struct net net;
	struct hmm_scorer sc;
	long t;                          /* the frame being made */
	int *state_id;                   /* global state -> the model's state */
	int *state_set;                  /* global state -> its pseudo-state set, -1: its own */
	long *pstamp;                    /* per pseudo-state set: frame its cache is for */
	float *pcache;
	struct token *cur, *nxt;         /* frame t-1's tokens, frame t's */
	double best, best_prev;          /* the best token of frame t, of t-1 */
	int *active, nactive;            /* nodes holding tokens */
	int *todo, ntodo, nold;          /* nodes to visit at t; the first nold hold tokens */
	long *stamp;                     /* per node: frame it was put on todo */
	int *exmade;                     /* per node: its exit's record at t, -1: none yet */
	struct record *exr;              /* per node: its best exit at t-1 */
	double *ep_score;                /* per entry group: the best entry at t */
	int *ep_from, *ep_list, nepl;    /* and the node it came from; the groups reached */
	double *ubest;                   /* per unit and right context: the best exit (bigram) */
	int *unode, *ulist, nul;         /* and its node; the units that exited */
	bool *utouched;
	struct lm_cache lmc;
	struct record *recs;             /* back-pointer records */
	size_t nrec, rcap;
};

/* A pseudo-state set's log-likelihood at frame t, once a frame: the mean
 * of the best PSEUDO_BEST of its states' (Julius' "-iwcd1 best N"). */
static float pseudo_loglik(struct search *s, int p)
{
	const struct net *n = &s->net;
	if (s->pstamp[p] != s->t) {
		float top[PSEUDO_BEST];   /* descending */
		int k = 0;
		for (int i = n->pset_start[p]; i < n->pset_start[p + 1]; i++) {
			float l = hmm_scorer_state(&s->sc, n->pset_mem[i]);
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
		s->pstamp[p] = s->t;
		s->pcache[p] = sum / (float)k;
	}
	return s->pcache[p];
}

/* Global state v's log-likelihood at the current frame: its model state's
 * (cached per frame by the scorer), or its pseudo-state set's. */
static inline float state_loglik(struct search *s, int v)
{
	return s->state_set[v] < 0 ? hmm_scorer_state(&s->sc, s->state_id[v]) : pseudo_loglik(s, s->state_set[v]);
}

static void search_init(struct search *s, const struct hmm_set *set, const struct phone_grammar *g,
                        const struct free_options *opt)
{
	memset(s, 0, sizeof *s);
	s->set = set;
	s->g = g;
	s->opt = opt;
	s->beam = free_beam(opt, set);
	s->lmw = free_lm_weight(opt, set);
	net_build(&s->net, set, g, opt->pseudo_contexts);
	const struct net *n = &s->net;
	int nn = n->nnode, S = n->S;
	s->state_id = xmalloc(sizeof(int) * (size_t)(S > 0 ? S : 1));
	s->state_set = xmalloc(sizeof(int) * (size_t)(S > 0 ? S : 1));
	for (int k = 0; k < nn; k++) {
		const struct node *nd = &n->nodes[k];
		for (int v = 0; v < nd->nem; v++) {
			int ph = v >= nd->split, ls = v - (ph ? nd->split : 0);
			s->state_id[nd->base + v] = set->models[nd->hmm[ph]].state[ls];
			s->state_set[nd->base + v] = ph == nd->nph - 1 ? nd->pset[ls] : -1;
		}
	}
	s->pstamp = xmalloc(sizeof(long) * (size_t)(n->npset + 1));
	s->pcache = xmalloc(sizeof(float) * (size_t)(n->npset + 1));
	for (int i = 0; i < n->npset; i++)
		s->pstamp[i] = -1;
	size_t ngr = (size_t)n->ngroup + 1;
	s->ep_score = xmalloc(sizeof(double) * ngr);
	s->ep_from = xmalloc(sizeof(int) * ngr);
	s->ep_list = xmalloc(sizeof(int) * ngr);
	for (size_t e = 0; e < ngr; e++)
		s->ep_score[e] = -INFINITY;
	s->active = xmalloc(sizeof(int) * (size_t)(nn + 1));
	s->todo = xmalloc(sizeof(int) * (size_t)(nn + 1));
	s->stamp = xmalloc(sizeof(long) * (size_t)(nn + 1));
	s->exmade = xmalloc(sizeof(int) * (size_t)(nn + 1));
	s->exr = xmalloc(sizeof(struct record) * (size_t)(nn + 1));
	for (int k = 0; k < nn; k++)
		s->stamp[k] = -1;
	s->ubest = xmalloc(sizeof(double) * (size_t)g->n * PH_MAX);
	s->unode = xmalloc(sizeof(int) * (size_t)g->n * PH_MAX);
	s->ulist = xmalloc(sizeof(int) * (size_t)g->n);
	s->utouched = xcalloc((size_t)g->n, sizeof *s->utouched);
	for (size_t k = 0; k < (size_t)g->n * PH_MAX; k++)
		s->ubest[k] = -INFINITY;
	lm_cache_init(&s->lmc, g);
	s->cur = tokens_alloc(S);
	s->nxt = tokens_alloc(S);
	hmm_scorer_init(&s->sc, set);
}

static void search_free(struct search *s)
{
	free(s->recs);
	free(s->state_id);
	free(s->state_set);
	free(s->pstamp);
	free(s->pcache);
	free(s->ep_score);
	free(s->ep_from);
	free(s->ep_list);
	free(s->active);
	free(s->todo);
	free(s->stamp);
	free(s->exmade);
	free(s->exr);
	free(s->lmc.row);
	free(s->lmc.mem);
	free(s->ubest);
	free(s->unode);
	free(s->ulist);
	free(s->utouched);
	net_free(&s->net);
	free(s->cur);
	free(s->nxt);
	hmm_scorer_free(&s->sc);
}

/* Frame 0: silB's entry states. */
static void search_start(struct search *s, const float *x)
{
	const struct net *n = &s->net;
	int g0 = n->ep_group[(size_t)n->sil * (size_t)s->g->n + (size_t)s->g->silb];
	s->t = 0;
	s->best = -INFINITY;
	hmm_scorer_frame(&s->sc, 0, x);
	for (int k = g0 < 0 ? 0 : n->group_first[g0]; g0 >= 0 && k < n->group_first[g0] + n->group_count[g0]; k++) {
		const struct node *nd = &n->nodes[k];
		const struct hmmloc *h0 = &n->loc[nd->hmm[0]];
		for (int j = 0; j < h0->n; j++)
			if (h0->entry[j] > -INFINITY) {
				int v = nd->base + j;
				double l = state_loglik(s, v);
				s->cur[v] = (struct token){ h0->entry[j] + l, l, 0, -1, -1 };
				if (s->cur[v].score > s->best) s->best = s->cur[v].score;
			}
		s->active[s->nactive++] = k;
	}
}

/* An entry into group ep with score x from node p (the best one wins). */
static void enter_group(struct search *s, int ep, double x, int p)
{
	if (s->ep_score[ep] == -INFINITY)
		s->ep_list[s->nepl++] = ep;
	if (x > s->ep_score[ep]) {
		s->ep_score[ep] = x;
		s->ep_from[ep] = p;
	}
}

/* The exits at frame t-1 within the beam, into the entry points of their
 * successors (with the trigram: each node's own; with the bigram: each
 * unit's best exit per right context first); the nodes holding tokens and
 * those entered go on todo. */
static void search_exits(struct search *s)
{
	const struct net *n = &s->net;
	const struct phone_grammar *g = s->g;
	double floor_ = s->best_prev - s->beam, pen = s->opt->penalty;
	s->ntodo = s->nepl = s->nul = 0;
	s->nold = s->nactive;
	for (int a = 0; a < s->nactive; a++) {
		int p = s->active[a];
		const struct node *np = &n->nodes[p];
		const struct hmmloc *hl = &n->loc[np->hmm[np->nph - 1]];
		int off = np->nph == 2 ? np->split : 0;
		s->stamp[p] = s->t;
		s->todo[s->ntodo++] = p;
		s->exmade[p] = -1;
		double e = -INFINITY;
		int bs = -1;
		for (int j = 0; j < hl->n; j++) {
			double x = s->cur[np->base + off + j].score + hl->exit[j];
			if (x > e) { e = x; bs = np->base + off + j; }
		}
		if (bs < 0 || e < floor_)
			continue;
		const struct token *tb = &s->cur[bs];
		s->exr[p] = (struct record){ p, tb->rec, s->t - 1, tb->mid, tb->ac, tb->acmid };
		if (g->trigram) {
			/* the language model depends on the unit before too: this
			 * node's exit into each successor it leads to */
			int u = np->unit, w = tb->rec >= 0 ? n->nodes[s->recs[tb->rec].node].unit : -1;
			const float *lp = lm_row(&s->lmc, g, w, u);
			size_t lbase = (size_t)n->last[u] * (size_t)g->n;
			for (int k = n->succ_start[u]; k < n->succ_start[u + 1]; k++) {
				int v = n->succ[k];
				int ep = n->ep_group[lbase + (size_t)v];
				if (!(np->rmask >> n->first[v] & 1) || ep < 0)
					continue;
				double x = e + s->lmw * lp[v] + pen;
				if (x >= floor_)
					enter_group(s, ep, x, p);
			}
			continue;
		}
		/* the unit's best exit for each right context */
		double *ub = s->ubest + (size_t)np->unit * PH_MAX;
		int *un = s->unode + (size_t)np->unit * PH_MAX;
		if (!s->utouched[np->unit]) {
			s->utouched[np->unit] = true;
			s->ulist[s->nul++] = np->unit;
		}
		for (uint64_t m = np->rmask; m; m &= m - 1) {
			int r = __builtin_ctzll(m);
			if (e > ub[r]) { ub[r] = e; un[r] = p; }
		}
	}
	for (int k = 0; k < s->nul; k++) {
		int u = s->ulist[k];
		double *ub = s->ubest + (size_t)u * PH_MAX;
		const int *un = s->unode + (size_t)u * PH_MAX;
		size_t lbase = (size_t)n->last[u] * (size_t)g->n;
		for (int i = n->succ_start[u]; i < n->succ_start[u + 1]; i++) {
			int v = n->succ[i], r = n->first[v];
			int ep = n->ep_group[lbase + (size_t)v];
			if (ub[r] == -INFINITY || ep < 0)
				continue;
			double x = ub[r] + s->lmw * n->succ_lp[i] + pen;
			if (x >= floor_)
				enter_group(s, ep, x, un[r]);
		}
		for (int r = 0; r < PH_MAX; r++)
			ub[r] = -INFINITY;
		s->utouched[u] = false;
	}
	for (int k = 0; k < s->nepl; k++) {
		int ep = s->ep_list[k];
		for (int q = n->group_first[ep]; q < n->group_first[ep] + n->group_count[ep]; q++)
			if (s->stamp[q] != s->t) {
				s->stamp[q] = s->t;
				s->todo[s->ntodo++] = q;
			}
	}
}

/* The record of node `from`'s exit at t-1 (made once, when an entry it won
 * is used), or -1. */
static int exit_record(struct search *s, int from)
{
	if (from < 0)
		return -1;
	if (s->exmade[from] < 0)
		s->exmade[from] = add_record(&s->recs, &s->nrec, &s->rcap, s->exr[from]);
	return s->exmade[from];
}

/* Frame t's token in state v: score sb before the state's likelihood, or
 * none when it is out of the beam. */
static void put_token(struct search *s, int v, double sb, double ac, int rec, long mid, double acmid)
{
	if (sb == -INFINITY || sb < s->best_prev - s->beam) {
		s->nxt[v].score = -INFINITY;
		return;
	}
	double l = state_loglik(s, v);
	s->nxt[v] = (struct token){ sb + l, ac + l, acmid, mid, rec };
	if (s->nxt[v].score > s->best) s->best = s->nxt[v].score;
}

/* A node just entered: only its entry states. */
static void propagate_entered(struct search *s, const struct node *nq)
{
	const struct hmmloc *h0 = &s->net.loc[nq->hmm[0]];
	double entry = s->ep_score[nq->group];
	int from = s->ep_from[nq->group], erec = exit_record(s, from);
	for (int j = 0; j < nq->nem; j++)
		put_token(s, nq->base + j, j < nq->split ? entry + h0->entry[j] : -INFINITY, s->exr[from].acoustic, erec, -1, 0);
}

/* A node holding tokens: its transitions (from its first phone into its
 * second at the split), and the entry when one reached it. */
static void propagate_held(struct search *s, const struct node *nq)
{
	const struct hmmloc *h0 = &s->net.loc[nq->hmm[0]], *h1 = nq->nph == 2 ? &s->net.loc[nq->hmm[1]] : h0;
	int split = nq->split;
	const struct token *cs = s->cur + nq->base;
	double entry = s->ep_score[nq->group];
	int from = entry > -INFINITY ? s->ep_from[nq->group] : -1;
	int erec = exit_record(s, from);
	for (int j = 0; j < nq->nem; j++) {
		double sb = from >= 0 && j < split ? entry + h0->entry[j] : -INFINITY;
		double acb = from >= 0 ? s->exr[from].acoustic : 0, amb = 0;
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
			const struct token *u = &cs[bi];
			acb = u->ac;
			rb = u->rec;
			if (cross) { mb = s->t; amb = u->ac; }
			else { mb = u->mid; amb = u->acmid; }
		}
		put_token(s, nq->base + j, sb, acb, rb, mb, amb);
	}
}

/* The tokens of frame t in every node on todo. */
static void search_propagate(struct search *s)
{
	s->best = -INFINITY;
	for (int k = 0; k < s->ntodo; k++) {
		const struct node *nq = &s->net.nodes[s->todo[k]];
		if (k >= s->nold)
			propagate_entered(s, nq);
		else
			propagate_held(s, nq);
	}
	for (int k = 0; k < s->nepl; k++)
		s->ep_score[s->ep_list[k]] = -INFINITY;
}

/* The beam on frame t's tokens; a node without tokens leaves the active
 * list with both of its token sets cleared.  Then frame t becomes the
 * frame before. */
static void search_prune(struct search *s)
{
	s->nactive = 0;
	for (int k = 0; k < s->ntodo; k++) {
		int q = s->todo[k];
		const struct node *nq = &s->net.nodes[q];
		bool alive = false;
		for (int j = 0; j < nq->nem; j++) {
			int v = nq->base + j;
			if (s->nxt[v].score < s->best - s->beam)
				s->nxt[v].score = -INFINITY;
			else
				alive = true;
		}
		if (alive)
			s->active[s->nactive++] = q;
		else
			for (int j = 0; j < nq->nem; j++)
				s->cur[nq->base + j].score = -INFINITY;
	}
	struct token *tmp = s->cur;
	s->cur = s->nxt;
	s->nxt = tmp;
}

/* The end (frame T-1): the best token leaving silE, else the best token
 * of any unit; the path back through its records, written as phones. */
static void search_backtrace(struct search *s, size_t T, struct align_result *out)
{
	const struct net *n = &s->net;
	const struct phone_grammar *g = s->g;
	int bestnode = -1, bs = -1;
	double fin = -INFINITY;
	for (int pass = 0; pass < 2 && bestnode < 0; pass++)
		for (int a = 0; a < s->nactive; a++) {
			int p = s->active[a];
			const struct node *np = &n->nodes[p];
			if (pass == 0 && np->unit != g->sile) continue;
			const struct hmmloc *hl = &n->loc[np->hmm[np->nph - 1]];
			int off = np->nph == 2 ? np->split : 0;
			for (int j = 0; j < np->nem; j++) {
				int v = np->base + j;
				double e = s->cur[v].score + (pass == 0 ? (j >= off ? hl->exit[j - off] : -INFINITY) : 0);
				if (e > fin) { fin = e; bs = v; bestnode = p; }
			}
		}
	out->total = fin;
	out->beam_used = s->beam;
	out->fallback = bestnode < 0 || n->nodes[bestnode].unit != g->sile;
	if (bestnode >= 0) {
		const struct token *tb = &s->cur[bs];
		out->acoustic = tb->ac;
		int last = add_record(&s->recs, &s->nrec, &s->rcap,
		                      (struct record){ bestnode, tb->rec, (long)T - 1, tb->mid, tb->ac, tb->acmid });
		/* reverse the chain, then write the phones in time order */
		int nr = 0;
		for (int r = last; r >= 0; r = s->recs[r].prev) nr++;
		int *seq = xmalloc(sizeof(int) * (size_t)nr);
		for (int r = last, k = nr; r >= 0; r = s->recs[r].prev) seq[--k] = r;
		size_t cap = 0;
		long first = 0;
		double ac0 = 0;
		for (int k = 0; k < nr; k++) {
			const struct record *rc = &s->recs[seq[k]];
			const struct node *nd = &n->nodes[rc->node];
			const struct pg_unit *u = &g->units[nd->unit];
			if (k > 0) {
				int w = k > 1 ? n->nodes[s->recs[seq[k - 2]].node].unit : -1;
				out->lm += lm_row(&s->lmc, g, w, n->nodes[s->recs[seq[k - 1]].node].unit)[nd->unit];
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
	out->peak_bytes = s->rcap * sizeof *s->recs;
}

void free_decode(const struct hmm_set *set, const struct phone_grammar *g, const float *frames, size_t T,
                 const struct free_options *opt, struct align_result *out)
{
	memset(out, 0, sizeof *out);
	struct search s;
	search_init(&s, set, g, opt);
	search_start(&s, frames);
	for (size_t t = 1; t < T; t++) {
		s.t = (long)t;
		s.best_prev = s.best;
		hmm_scorer_frame(&s.sc, s.t, frames + t * (size_t)set->dim);
		search_exits(&s);
		search_propagate(&s);
		search_prune(&s);
	}
	search_backtrace(&s, T, out);
	search_free(&s);
}
