/* freedecode.c - token-passing Viterbi phoneme recognition under the
 * syllable grammar (see freedecode.h). */
#include "asr/freedecode.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "asr/align.h"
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
	int npred[HMM_MAX];      /* the states with an arc into state j, */
	int pred[HMM_MAX][HMM_MAX];   /* in ascending order */
	int nexits, exits[HMM_MAX];   /* the states with an arc to the exit */
};

/* A phone HMM of the network, its emitting states numbered from base.  A
 * head is the first phone of a two-phone unit (C_V) in one left context;
 * the unit's last phones ("lasts", one per distinct HMM over the right
 * contexts) follow every head of the unit, and lead to the units whose
 * first phone is one of their right contexts.  A one-phone unit (V, N, q,
 * the silences) is its lasts alone, one set per left context. */
enum seg_kind { SEG_HEAD, SEG_LAST };
struct seg {
	int unit, hmm, kind;
	int base, nem;           /* first global state, emitting states */
	int group;               /* the entry group that enters it (-1: a two-phone unit's last) */
	uint64_t rmask;          /* a last: the right contexts it exits into */
	int succ_at, nsucc;      /* a last: its successors (succ_ep, succ_unit) */
	int pset[HMM_MAX];       /* a last's states: pseudo-state sets, -1: its own */
	char model[32];          /* logical name */
};

/* The network of one model and grammar (freedecode.h). */
struct free_net {
	int nph, sil;                    /* context phones; index of the silence context */
	char ph[PH_MAX][8];
	int nunit;
	int *first, *last;               /* per unit: context index of its first and last phone */
	struct hmmloc *loc;              /* per model of the set, made for those used */
	int *cd_memo;                    /* per (l, p, r): find_cd's answer + 1, 0: not looked up */
	bool pseudo;                     /* right contexts by pseudo-phones */
	int npset, *pset_start, *pset_mem, *pset_hash;   /* pseudo-state sets: their states */
	size_t pset_cap, pmem_n, pmem_cap;
	int nseg, S;
	size_t seg_cap;
	struct seg *segs;
	int *state_id, *state_set;       /* global state -> the model's state, its pseudo-state set (-1) */
	int *unit_last_at, *unit_last;   /* per two-phone unit: its lasts */
	int *ep_group;                   /* per entry point (left * nunit + unit): its group, -1: none */
	int ngroup, *group_at, *group_seg;   /* group gi enters group_seg[group_at[gi] .. group_at[gi+1]) */
	size_t group_cap, gseg_n, gseg_cap;
	int *succ_start, *succ;          /* per unit: its grammar successors */
	float *succ_lp;                  /* and their bigram log P */
	int *succ_ep, *succ_unit;        /* per last: the entry groups it leads to, their units */
	float *succ_elp;                 /* and the bigram log P of each */
	size_t nsucc_e, succ_e_cap;
	const struct hmm_set *set;       /* what it was built for */
	const struct phone_grammar *g;
};

struct record {
	int seg, head, prev;     /* the last it left, the head it came through (-1), previous record */
	long last, mid;          /* last frame of the unit; first frame of its last phone (-1: one phone) */
	float ac, acmid;         /* the unit's acoustic score; that of its head */
};

struct token {
	double score;            /* path score */
	float ac, acmid;         /* acoustic score since the unit's entry; at its last phone's entry */
	int rec, mid, head;      /* record of the unit before; frame its last phone began; head seg */
	int stay;                /* frames in this state so far (the duration cap's count) */
};

void free_options_default(struct free_options *opt)
{
	opt->beam = 0;
	opt->lm_weight = -1;
	opt->penalty = FREE_DEFAULT_PENALTY;
	opt->pseudo_contexts = false;
	opt->max_active = FREE_DEFAULT_MAX_ACTIVE;
	opt->stay_cap = FREE_DEFAULT_STAY_CAP;
	opt->vowel_penalty = FREE_DEFAULT_VOWEL_PENALTY;
}

static bool context_dependent(const struct hmm_set *set)
{
	for (size_t i = 0; i < set->nmodels; i++)   /* a physical name with a context, or a listed one */
		if (strpbrk(set->models[i].name, "+-"))
			return true;
	for (size_t i = 0; i < set->nlogical; i++)
		if (strpbrk(hmm_logical_name(set, i), "+-"))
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

static int ctx_index(struct free_net *n, const char *p)
{
	if (align_silence_name(p))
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
static void cd_name(const struct free_net *n, int l, int p, int r, int k, char *name)
{
	const char *L = k < 2 ? n->ph[l] : NULL, *R = k % 2 == 0 && k < 3 ? n->ph[r] : NULL;
	snprintf(name, 32, "%s%s%s%s%s", L ? L : "", L ? "-" : "", n->ph[p], R ? "+" : "", R ? R : "");
}

/* The HMM of phone p between contexts l and r (context indices, the
 * silence's: none): the triphone "l-p+r" when the model lists it, else
 * "l-p", "p+r", p; *kind says which.  Looked up once per triple. */
static int find_cd(struct free_net *n, const struct hmm_set *set, int l, int p, int r, int *kind)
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
static bool loc_make(struct free_net *n, const struct hmm_set *set, int m)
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
	for (int j = 0; j < l->n; j++) {
		l->npred[j] = 0;
		for (int i = 0; i < l->n; i++)
			if (l->trans[i][j] > -INFINITY)
				l->pred[j][l->npred[j]++] = i;
		if (l->exit[j] > -INFINITY)
			l->exits[l->nexits++] = j;
	}
	return true;
}

/* The index of the pseudo-state set of the n states mem (made once). */
static int pset_get(struct free_net *n, const int *mem, int cnt)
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

/* A segment of HMM h for unit u; -1 when h has too many states. */
static int add_seg(struct free_net *n, const struct hmm_set *set, int u, int h, int kind, uint64_t rmask,
                   const char *model)
{
	if (!loc_make(n, set, h))
		return -1;
	GROW(n->segs, n->seg_cap, (size_t)n->nseg + 1);
	struct seg *sg = &n->segs[n->nseg];
	memset(sg, 0, sizeof *sg);
	sg->unit = u;
	sg->hmm = h;
	sg->kind = kind;
	sg->base = n->S;
	sg->nem = n->loc[h].n;
	sg->group = -1;
	sg->rmask = rmask;
	for (int i = 0; i < HMM_MAX; i++)
		sg->pset[i] = -1;
	snprintf(sg->model, sizeof sg->model, "%s", model);
	n->S += sg->nem;
	return n->nseg++;
}

/* The right contexts of unit u: the first phones of its successors. */
static uint64_t right_contexts(const struct free_net *n, int u)
{
	uint64_t rs = 0;
	for (int s = n->succ_start[u]; s < n->succ_start[u + 1]; s++)
		rs |= (uint64_t)1 << n->first[n->succ[s]];
	return rs;
}

/* The lasts of unit u whose last phone follows context xi: one per
 * distinct HMM over its right contexts (exact contexts), or one whose
 * states are the pseudo-states of all of them.  Appends their indices to
 * out (returns how many). */
static int make_lasts(struct free_net *n, const struct hmm_set *set, int u, int xi, int *out)
{
	const struct pg_unit *un = &n->g->units[u];
	int k = un->nph - 1, cnt = 0;
	uint64_t rs = right_contexts(n, u);
	if (align_silence_name(un->ph[0])) {
		int h = hmm_find(set, un->ph[0]), sg;
		if (h >= 0 && (sg = add_seg(n, set, u, h, SEG_LAST, rs, un->ph[0])) >= 0)
			out[cnt++] = sg;
		return cnt;
	}
	int hm[PH_MAX], kd[PH_MAX];
	for (int r = 0; r < PH_MAX; r++) {
		hm[r] = -1;
		if (rs >> r & 1)
			hm[r] = find_cd(n, set, xi, n->last[u], r, &kd[r]);
	}
	char model[32];
	if (n->pseudo) {
		/* one last whose states score the best of the distinct HMMs' states */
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
			return 0;
		const char *X = xi == n->sil ? NULL : n->ph[xi];
		if (nd == 1)
			cd_name(n, xi, n->last[u], r0, kd[r0], model);
		else
			snprintf(model, sizeof model, "%s%s%s+*", X ? X : "", X ? "-" : "", un->ph[k]);
		int sg = add_seg(n, set, u, hm[r0], SEG_LAST, rs, model);
		if (sg < 0)
			return 0;
		if (nd > 1) {
			int ns = set->models[hm[r0]].n - 2, mem[PH_MAX];
			for (int s = 0; s < ns; s++) {
				for (int i = 0; i < nd; i++)
					mem[i] = set->models[d[i]].state[s];
				n->segs[sg].pset[s] = pset_get(n, mem, nd);
			}
		}
		out[cnt++] = sg;
		return cnt;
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
		cd_name(n, xi, n->last[u], r, kd[r], model);
		int sg = add_seg(n, set, u, hm[r], SEG_LAST, mask, model);
		if (sg >= 0)
			out[cnt++] = sg;
	}
	return cnt;
}

/* A group entering the segments segs[0..cnt): the existing group that
 * enters the same ones, or a new one. */
static int group_of(struct free_net *n, const int *segs, int cnt, int from_group)
{
	for (int gi = from_group; gi < n->ngroup; gi++) {
		if (n->group_at[gi + 1] - n->group_at[gi] != cnt)
			continue;
		const int *gs = n->group_seg + n->group_at[gi];
		bool same = true;
		for (int k = 0; k < cnt && same; k++) {
			const struct seg *a = &n->segs[gs[k]], *b = &n->segs[segs[k]];
			same = a->hmm == b->hmm && a->rmask == b->rmask && memcmp(a->pset, b->pset, sizeof a->pset) == 0;
		}
		if (same)
			return gi;
	}
	GROW(n->group_at, n->group_cap, (size_t)n->ngroup + 2);
	GROW(n->group_seg, n->gseg_cap, n->gseg_n + (size_t)cnt);
	memcpy(n->group_seg + n->gseg_n, segs, sizeof(int) * (size_t)cnt);
	n->gseg_n += (size_t)cnt;
	n->group_at[n->ngroup + 1] = (int)n->gseg_n;
	for (int k = 0; k < cnt; k++)
		n->segs[segs[k]].group = n->ngroup;
	return n->ngroup++;
}

/* The entry group of unit u after left context l (-1: none): a two-phone
 * unit's head for its left context (heads of the same HMM shared), a
 * one-phone unit's lasts for it (the same lasts for several left contexts
 * shared). */
static int unit_entry(struct free_net *n, const struct hmm_set *set, int u, int l, int group0, int seg0)
{
	const struct pg_unit *un = &n->g->units[u];
	int segs[PH_MAX + 1], cnt, kind, nseg0 = n->nseg, S0 = n->S;
	if (un->nph == 2) {
		int h = find_cd(n, set, l, n->first[u], n->last[u], &kind);
		if (h < 0)
			return -1;
		for (int k = seg0; k < n->nseg; k++)   /* a head of this unit with the same HMM */
			if (n->segs[k].unit == u && n->segs[k].kind == SEG_HEAD && n->segs[k].hmm == h)
				return n->segs[k].group;
		char model[32];
		cd_name(n, l, n->first[u], n->last[u], kind, model);
		int sg = add_seg(n, set, u, h, SEG_HEAD, 0, model);
		if (sg < 0)
			return -1;
		return group_of(n, &sg, 1, group0);
	}
	cnt = make_lasts(n, set, u, align_silence_name(un->ph[0]) ? n->sil : l, segs);
	if (cnt == 0)
		return -1;
	int gi = group_of(n, segs, cnt, group0);
	if (n->segs[segs[0]].group != gi) {
		/* the same lasts as an earlier left context's: drop the copies */
		n->nseg = nseg0;
		n->S = S0;
	}
	return gi;
}

/* The successors of every last: the entry groups of the units that may
 * follow it (their first phone one of its right contexts), with their
 * bigram log P. */
static void make_successors(struct free_net *n)
{
	for (int k = 0; k < n->nseg; k++) {
		struct seg *sg = &n->segs[k];
		sg->succ_at = (int)n->nsucc_e;
		if (sg->kind != SEG_LAST)
			continue;
		int u = sg->unit;
		size_t lbase = (size_t)n->last[u] * (size_t)n->nunit;
		for (int i = n->succ_start[u]; i < n->succ_start[u + 1]; i++) {
			int v = n->succ[i], ep = n->ep_group[lbase + (size_t)v];
			if (ep < 0 || !(sg->rmask >> n->first[v] & 1))
				continue;
			if (n->nsucc_e == n->succ_e_cap) {
				n->succ_e_cap = n->succ_e_cap ? 2 * n->succ_e_cap : 4096;
				n->succ_ep = xrealloc(n->succ_ep, sizeof(int) * n->succ_e_cap);
				n->succ_unit = xrealloc(n->succ_unit, sizeof(int) * n->succ_e_cap);
				n->succ_elp = xrealloc(n->succ_elp, sizeof(float) * n->succ_e_cap);
			}
			n->succ_ep[n->nsucc_e] = ep;
			n->succ_unit[n->nsucc_e] = v;
			n->succ_elp[n->nsucc_e++] = n->succ_lp[i];
		}
		sg->nsucc = (int)n->nsucc_e - sg->succ_at;
	}
}

struct free_net *free_net_build(const struct hmm_set *set, const struct phone_grammar *g, const struct free_options *opt)
{
	struct free_net *n = xcalloc(1, sizeof *n);
	n->set = set;
	n->g = g;
	n->nunit = g->n;
	n->sil = PH_MAX - 1;
	n->loc = xcalloc(set->nmodels, sizeof *n->loc);
	n->cd_memo = xcalloc((size_t)PH_MAX * PH_MAX * PH_MAX, sizeof *n->cd_memo);
	n->pseudo = opt->pseudo_contexts;
	n->pset_hash = xmalloc(sizeof(int) * PSET_HASH);
	for (int i = 0; i < PSET_HASH; i++)
		n->pset_hash[i] = -1;
	GROW(n->pset_start, n->pset_cap, 1);
	n->pset_start[0] = 0;
	GROW(n->group_at, n->group_cap, 1);
	n->group_at[0] = 0;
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
	size_t nep = (size_t)PH_MAX * (size_t)g->n;
	n->ep_group = xmalloc(sizeof(int) * nep);
	for (size_t e = 0; e < nep; e++)
		n->ep_group[e] = -1;
	/* each unit: its entry group per left context, then (two-phone units)
	 * its lasts, shared by all of its heads */
	n->unit_last_at = xmalloc(sizeof(int) * (size_t)(g->n + 1));
	n->unit_last = NULL;
	size_t nul = 0, ul_cap = 0;
	for (int u = 0; u < g->n; u++) {
		int group0 = n->ngroup, seg0 = n->nseg;
		for (int l = 0; l < PH_MAX; l++)
			if (lefts[u] >> l & 1)
				n->ep_group[(size_t)l * (size_t)g->n + (size_t)u] = unit_entry(n, set, u, l, group0, seg0);
		n->unit_last_at[u] = (int)nul;
		if (g->units[u].nph == 2 && n->nseg > seg0) {
			int segs[PH_MAX + 1];
			int cnt = make_lasts(n, set, u, n->first[u], segs);
			GROW(n->unit_last, ul_cap, nul + (size_t)cnt + 1);
			memcpy(n->unit_last + nul, segs, sizeof(int) * (size_t)cnt);
			nul += (size_t)cnt;
		}
	}
	n->unit_last_at[g->n] = (int)nul;
	free(lefts);
	make_successors(n);
	n->state_id = xmalloc(sizeof(int) * (size_t)(n->S > 0 ? n->S : 1));
	n->state_set = xmalloc(sizeof(int) * (size_t)(n->S > 0 ? n->S : 1));
	for (int k = 0; k < n->nseg; k++) {
		const struct seg *sg = &n->segs[k];
		for (int j = 0; j < sg->nem; j++) {
			n->state_id[sg->base + j] = set->models[sg->hmm].state[j];
			n->state_set[sg->base + j] = sg->pset[j];
		}
	}
	return n;
}

void free_net_free(struct free_net *n)
{
	if (!n)
		return;
	free(n->first);
	free(n->last);
	free(n->loc);
	free(n->cd_memo);
	free(n->pset_start);
	free(n->pset_mem);
	free(n->pset_hash);
	free(n->segs);
	free(n->state_id);
	free(n->state_set);
	free(n->unit_last_at);
	free(n->unit_last);
	free(n->ep_group);
	free(n->group_at);
	free(n->group_seg);
	free(n->succ_start);
	free(n->succ);
	free(n->succ_lp);
	free(n->succ_ep);
	free(n->succ_unit);
	free(n->succ_elp);
	free(n);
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

static void add_phone(struct align_result *out, size_t *cap, const char *name, const char *model, long first, long last,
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

/* A unit that is a vowel alone (V: a, i:, ...), which --vowel-penalty costs. */
static bool vowel_unit(const struct pg_unit *u)
{
	return u->nph == 1 && syl_class_of(u->ph[0]) == SYLC_VOWEL;
}

/* One decoding's search (after Julius' FSBeam, the work area of its
 * first pass): the two token sets of the frame before and the frame being
 * made, the segments holding tokens, the entries that exits reach, the
 * unit-level back-pointer records, and the caches of the state and
 * language-model scores.  A frame is made in three phases: search_exits
 * (the exits of frame t-1 within the beam: lasts into the entry groups of
 * their successors, heads into their unit's lasts), search_propagate (the
 * tokens within each segment, and into those just entered) and
 * search_prune (the beam, and the list of segments that still hold
 * tokens); search_backtrace writes the best path at the end. */
struct search {
	const struct hmm_set *set;
	const struct phone_grammar *g;
	const struct free_net *net;
	const struct free_options *opt;
	double beam, lmw;
	int cap;                         /* the stay cap of a phone state, frames (0: none) */
	float *unit_pen;                 /* per unit: the penalties added at its entry */
	struct hmm_scorer sc;
	long t;                          /* the frame being made */
	long *pstamp;                    /* per pseudo-state set: frame its cache is for */
	float *pcache;
	struct token *cur, *nxt;         /* frame t-1's tokens, frame t's */
	double best, best_prev;          /* the best token of frame t, of t-1 */
	int *active, nactive;            /* segments holding tokens */
	int *todo, ntodo, nold;          /* segments to visit at t; the first nold hold tokens */
	double *segbest;                 /* per todo entry: its best token (the histogram pruning) */
	long *stamp;                     /* per segment: frame it was put on todo */
	int *exmade;                     /* per last: its exit's record at t, -1: none yet */
	struct record *exr;              /* per last: its best exit at t-1 */
	double *ep_score;                /* per entry group: the best entry at t */
	int *ep_from, *ep_list, nepl;    /* and the last it came from; the groups reached */
	struct token *uh;                /* per two-phone unit: its heads' best exit at t-1 */
	int *uh_list, nuh;               /* the units whose heads exited */
	struct lm_cache lmc;
	struct record *recs;             /* back-pointer records */
	size_t nrec, rcap;
};

/* A pseudo-state set's log-likelihood at frame t, once a frame: the mean
 * of the best PSEUDO_BEST of its states' (Julius' "-iwcd1 best N"). */
static float pseudo_loglik(struct search *s, int p)
{
	const struct free_net *n = s->net;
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
	const struct free_net *n = s->net;
	return n->state_set[v] < 0 ? hmm_scorer_state(&s->sc, n->state_id[v]) : pseudo_loglik(s, n->state_set[v]);
}

static void search_init(struct search *s, const struct hmm_set *set, const struct free_net *net,
                        const struct free_options *opt)
{
	memset(s, 0, sizeof *s);
	s->set = set;
	s->g = net->g;
	s->net = net;
	s->opt = opt;
	s->beam = free_beam(opt, set);
	s->lmw = free_lm_weight(opt, set);
	s->cap = opt->stay_cap;
	s->unit_pen = xmalloc(sizeof(float) * (size_t)(net->nunit + 1));
	for (int u = 0; u < net->nunit; u++)
		s->unit_pen[u] = (float)(opt->penalty + (vowel_unit(&s->g->units[u]) ? opt->vowel_penalty : 0));
	int nseg = net->nseg, S = net->S, nu = net->nunit;
	s->pstamp = xmalloc(sizeof(long) * (size_t)(net->npset + 1));
	s->pcache = xmalloc(sizeof(float) * (size_t)(net->npset + 1));
	for (int i = 0; i < net->npset; i++)
		s->pstamp[i] = -1;
	size_t ngr = (size_t)net->ngroup + 1;
	s->ep_score = xmalloc(sizeof(double) * ngr);
	s->ep_from = xmalloc(sizeof(int) * ngr);
	s->ep_list = xmalloc(sizeof(int) * ngr);
	for (size_t e = 0; e < ngr; e++)
		s->ep_score[e] = -INFINITY;
	s->active = xmalloc(sizeof(int) * (size_t)(nseg + 1));
	s->todo = xmalloc(sizeof(int) * (size_t)(nseg + 1));
	s->segbest = xmalloc(sizeof(double) * (size_t)(nseg + 1));
	s->stamp = xmalloc(sizeof(long) * (size_t)(nseg + 1));
	s->exmade = xmalloc(sizeof(int) * (size_t)(nseg + 1));
	s->exr = xmalloc(sizeof(struct record) * (size_t)(nseg + 1));
	for (int k = 0; k < nseg; k++)
		s->stamp[k] = -1;
	s->uh = tokens_alloc(nu);
	s->uh_list = xmalloc(sizeof(int) * (size_t)(nu + 1));
	lm_cache_init(&s->lmc, s->g);
	s->cur = tokens_alloc(S);
	s->nxt = tokens_alloc(S);
	hmm_scorer_init(&s->sc, set);
	hmm_scorer_tied(&s->sc, FREE_TMIX, true);
}

static void search_free(struct search *s)
{
	free(s->recs);
	free(s->pstamp);
	free(s->pcache);
	free(s->ep_score);
	free(s->ep_from);
	free(s->ep_list);
	free(s->active);
	free(s->todo);
	free(s->segbest);
	free(s->stamp);
	free(s->exmade);
	free(s->exr);
	free(s->uh);
	free(s->uh_list);
	free(s->unit_pen);
	free(s->lmc.row);
	free(s->lmc.mem);
	free(s->cur);
	free(s->nxt);
	hmm_scorer_free(&s->sc);
}

/* Frame 0: silB's entry states. */
static void search_start(struct search *s, const float *x)
{
	const struct free_net *n = s->net;
	int g0 = n->ep_group[(size_t)n->sil * (size_t)n->nunit + (size_t)s->g->silb];
	s->t = 0;
	s->best = -INFINITY;
	hmm_scorer_frame(&s->sc, 0, x);
	for (int k = g0 < 0 ? 0 : n->group_at[g0]; g0 >= 0 && k < n->group_at[g0 + 1]; k++) {
		int q = n->group_seg[k];
		const struct seg *sg = &n->segs[q];
		const struct hmmloc *h = &n->loc[sg->hmm];
		for (int j = 0; j < h->n; j++)
			if (h->entry[j] > -INFINITY) {
				int v = sg->base + j;
				float l = state_loglik(s, v);
				s->cur[v] = (struct token){ h->entry[j] + l, l, 0, -1, -1, sg->kind == SEG_HEAD ? q : -1, 1 };
				if (s->cur[v].score > s->best) s->best = s->cur[v].score;
			}
		s->active[s->nactive++] = q;
	}
}

/* An entry into group ep with score x from last p (the best one wins). */
static void enter_group(struct search *s, int ep, double x, int p)
{
	if (s->ep_score[ep] == -INFINITY)
		s->ep_list[s->nepl++] = ep;
	if (x > s->ep_score[ep]) {
		s->ep_score[ep] = x;
		s->ep_from[ep] = p;
	}
}

static void put_todo(struct search *s, int q)
{
	if (s->stamp[q] != s->t) {
		s->stamp[q] = s->t;
		s->todo[s->ntodo++] = q;
	}
}

/* The best exit of segment sg at t-1 (its state in *bs; -INFINITY: none). */
static double best_exit(const struct search *s, const struct seg *sg, int *bs)
{
	const struct hmmloc *h = &s->net->loc[sg->hmm];
	double e = -INFINITY;
	*bs = -1;
	for (int k = 0; k < h->nexits; k++) {
		int j = h->exits[k];
		double x = s->cur[sg->base + j].score + h->exit[j];
		if (x > e) { e = x; *bs = sg->base + j; }
	}
	return e;
}

/* The exits at frame t-1 within the beam: each last's into the entry
 * groups of its successors (the language model's log P with the unit
 * before as its history), each head's into its unit's lasts (the best head
 * of a unit for all of them); the segments holding tokens and those
 * entered go on todo. */
static void search_exits(struct search *s)
{
	const struct free_net *n = s->net;
	const struct phone_grammar *g = s->g;
	double floor_ = s->best_prev - s->beam;
	s->ntodo = s->nepl = s->nuh = 0;
	s->nold = s->nactive;
	for (int a = 0; a < s->nactive; a++) {
		int p = s->active[a];
		const struct seg *sg = &n->segs[p];
		s->stamp[p] = s->t;
		s->todo[s->ntodo++] = p;
		int bs;
		double e = best_exit(s, sg, &bs);
		if (bs < 0 || e < floor_)
			continue;
		const struct token *tb = &s->cur[bs];
		if (sg->kind == SEG_HEAD) {
			struct token *uh = &s->uh[sg->unit];
			if (uh->score == -INFINITY)
				s->uh_list[s->nuh++] = sg->unit;
			if (e > uh->score) {
				*uh = *tb;
				uh->score = e;
				uh->head = p;
			}
			continue;
		}
		s->exmade[p] = -1;
		s->exr[p] = (struct record){ p, tb->head, tb->rec, s->t - 1, tb->mid, tb->ac, tb->acmid };
		int u = sg->unit, w = tb->rec >= 0 ? n->segs[s->recs[tb->rec].seg].unit : -1;
		const float *lp = g->trigram ? lm_row(&s->lmc, g, w, u) : NULL;
		for (int i = sg->succ_at; i < sg->succ_at + sg->nsucc; i++) {
			double x = e + s->lmw * (lp ? lp[n->succ_unit[i]] : n->succ_elp[i]) + s->unit_pen[n->succ_unit[i]];
			if (x >= floor_)
				enter_group(s, n->succ_ep[i], x, p);
		}
	}
	for (int k = 0; k < s->nepl; k++) {
		int ep = s->ep_list[k];
		for (int i = n->group_at[ep]; i < n->group_at[ep + 1]; i++)
			put_todo(s, n->group_seg[i]);
	}
	for (int k = 0; k < s->nuh; k++) {
		int u = s->uh_list[k];
		for (int i = n->unit_last_at[u]; i < n->unit_last_at[u + 1]; i++)
			put_todo(s, n->unit_last[i]);
	}
}

/* The record of last `from`'s exit at t-1 (made once, when an entry it won
 * is used), or -1. */
static int exit_record(struct search *s, int from)
{
	if (from < 0)
		return -1;
	if (s->exmade[from] < 0)
		s->exmade[from] = add_record(&s->recs, &s->nrec, &s->rcap, s->exr[from]);
	return s->exmade[from];
}

/* Segment q's tokens at frame t: from its own at t-1, from its entry group
 * (a unit entered), from its unit's heads (a two-phone unit's last). */
static void propagate(struct search *s, int q)
{
	const struct free_net *n = s->net;
	const struct seg *sg = &n->segs[q];
	const struct hmmloc *h = &n->loc[sg->hmm];
	const struct token *cs = s->cur + sg->base;
	/* the entry: a token to start from, with its score before the entry
	 * transition */
	struct token in = { -INFINITY, 0, 0, -1, -1, -1, 0 };
	if (sg->group >= 0 && s->ep_score[sg->group] > -INFINITY) {
		int from = s->ep_from[sg->group];
		in = (struct token){ s->ep_score[sg->group], 0, 0, exit_record(s, from), -1, sg->kind == SEG_HEAD ? q : -1, 0 };
	} else if (sg->group < 0 && s->uh[sg->unit].score > -INFINITY) {
		in = s->uh[sg->unit];
		in.acmid = in.ac;
		in.mid = (int)s->t;
	}
	double floor_ = s->best_prev - s->beam;
	int cap = s->cap > 0 && !align_silence_name(s->g->units[sg->unit].ph[0]) ? s->cap : 0;
	for (int j = 0; j < sg->nem; j++) {
		double sb = in.score + h->entry[j];
		int bi = -1;
		for (int k = 0; k < h->npred[j]; k++) {
			int i = h->pred[j][k];
			double x = cs[i].score + h->trans[i][j];
			if (i == j && cap > 0 && cs[i].stay >= cap)
				x -= ALIGN_DURATION_PENALTY;   /* past the stay cap */
			if (x > sb) {
				sb = x;
				bi = i;
			}
		}
		int v = sg->base + j;
		if (!(sb >= floor_)) {
			s->nxt[v].score = -INFINITY;
			continue;
		}
		float l = state_loglik(s, v);
		const struct token *from = bi >= 0 ? &cs[bi] : &in;
		s->nxt[v] = (struct token){ sb + l, from->ac + l, from->acmid, from->rec, from->mid, from->head,
		                            bi == j ? from->stay + 1 : 1 };
		if (s->nxt[v].score > s->best) s->best = s->nxt[v].score;
	}
}

/* The tokens of frame t in every segment on todo. */
static void search_propagate(struct search *s)
{
	s->best = -INFINITY;
	for (int k = 0; k < s->ntodo; k++)
		propagate(s, s->todo[k]);
	for (int k = 0; k < s->nepl; k++)
		s->ep_score[s->ep_list[k]] = -INFINITY;
	for (int k = 0; k < s->nuh; k++)
		s->uh[s->uh_list[k]].score = -INFINITY;
}

/* The k-th largest (k from 1) of v[0..n), v reordered (quickselect). */
static double kth_largest(double *v, int n, int k)
{
	int lo = 0, hi = n - 1, want = k - 1;
	while (lo < hi) {
		double pivot = v[(lo + hi) / 2];
		int i = lo, j = hi;
		while (i <= j) {
			while (v[i] > pivot) i++;
			while (v[j] < pivot) j--;
			if (i <= j) {
				double t = v[i]; v[i] = v[j]; v[j] = t;
				i++;
				j--;
			}
		}
		if (want <= j) hi = j;
		else if (want >= i) lo = i;
		else break;
	}
	return v[want];
}

/* The beam on frame t's tokens, and at most max_active segments (those
 * whose best token is among the max_active best); a segment without
 * tokens leaves the active list with both of its token sets cleared.
 * Then frame t becomes the frame before. */
static void search_prune(struct search *s)
{
	const struct free_net *n = s->net;
	s->nactive = 0;
	double floor_ = s->best - s->beam;
	int cap = s->opt->max_active;
	if (cap > 0 && s->ntodo > cap) {
		for (int k = 0; k < s->ntodo; k++) {
			const struct seg *sg = &n->segs[s->todo[k]];
			double b = -INFINITY;
			for (int j = 0; j < sg->nem; j++)
				if (s->nxt[sg->base + j].score > b) b = s->nxt[sg->base + j].score;
			s->segbest[k] = b;
		}
		double kth = kth_largest(s->segbest, s->ntodo, cap);
		if (kth > floor_) floor_ = kth;
	}
	for (int k = 0; k < s->ntodo; k++) {
		int q = s->todo[k];
		const struct seg *sg = &n->segs[q];
		bool alive = false;
		for (int j = 0; j < sg->nem; j++) {
			int v = sg->base + j;
			if (s->nxt[v].score < floor_)
				s->nxt[v].score = -INFINITY;
			else
				alive = true;
		}
		if (alive)
			s->active[s->nactive++] = q;
		else
			for (int j = 0; j < sg->nem; j++)
				s->cur[sg->base + j].score = -INFINITY;
	}
	struct token *tmp = s->cur;
	s->cur = s->nxt;
	s->nxt = tmp;
}

/* The phones of one unit's record, in time order, from frame first. */
static void unit_phones(const struct search *s, const struct record *rc, long first, struct align_result *out, size_t *cap)
{
	const struct free_net *n = s->net;
	const struct seg *sg = &n->segs[rc->seg];
	const struct pg_unit *u = &s->g->units[sg->unit];
	if (u->nph == 2 && sg->kind == SEG_LAST && rc->head >= 0 && rc->mid > first && rc->mid <= rc->last) {
		add_phone(out, cap, u->ph[0], n->segs[rc->head].model, first, rc->mid - 1, rc->acmid);
		add_phone(out, cap, u->ph[1], sg->model, rc->mid, rc->last, rc->ac - rc->acmid);
	} else {
		add_phone(out, cap, u->ph[sg->kind == SEG_HEAD ? 0 : u->nph - 1], sg->model, first, rc->last, rc->ac);
	}
}

/* The end (frame T-1): the best token leaving silE, else the best token
 * of any segment; the path back through its records, written as phones. */
static void search_backtrace(struct search *s, size_t T, struct align_result *out)
{
	const struct free_net *n = s->net;
	const struct phone_grammar *g = s->g;
	int bestseg = -1, bs = -1;
	double fin = -INFINITY;
	for (int pass = 0; pass < 2 && bestseg < 0; pass++)
		for (int a = 0; a < s->nactive; a++) {
			int p = s->active[a];
			const struct seg *sg = &n->segs[p];
			if (pass == 0 && (sg->unit != g->sile || sg->kind != SEG_LAST)) continue;
			const struct hmmloc *h = &n->loc[sg->hmm];
			for (int j = 0; j < sg->nem; j++) {
				int v = sg->base + j;
				double e = s->cur[v].score + (pass == 0 ? h->exit[j] : 0);
				if (e > fin) { fin = e; bs = v; bestseg = p; }
			}
		}
	out->total = fin;
	out->beam_used = s->beam;
	out->fallback = bestseg < 0 || n->segs[bestseg].unit != g->sile;
	if (bestseg >= 0) {
		const struct token *tb = &s->cur[bs];
		int last = add_record(&s->recs, &s->nrec, &s->rcap,
		                      (struct record){ bestseg, tb->head, tb->rec, (long)T - 1, tb->mid, tb->ac, tb->acmid });
		/* reverse the chain, then write the phones in time order */
		int nr = 0;
		for (int r = last; r >= 0; r = s->recs[r].prev) nr++;
		int *seq = xmalloc(sizeof(int) * (size_t)nr);
		for (int r = last, k = nr; r >= 0; r = s->recs[r].prev) seq[--k] = r;
		size_t cap = 0;
		long first = 0;
		for (int k = 0; k < nr; k++) {
			const struct record *rc = &s->recs[seq[k]];
			int unit = n->segs[rc->seg].unit;
			if (k > 0) {
				int w = k > 1 ? n->segs[s->recs[seq[k - 2]].seg].unit : -1;
				out->lm += lm_row(&s->lmc, g, w, n->segs[s->recs[seq[k - 1]].seg].unit)[unit];
			}
			unit_phones(s, rc, first, out, &cap);
			out->acoustic += rc->ac;
			first = rc->last + 1;
		}
		free(seq);
	}
	out->peak_bytes = s->rcap * sizeof *s->recs;
}

void free_decode(const struct hmm_set *set, const struct free_net *net, const float *frames, size_t T,
                 const struct free_options *opt, struct align_result *out)
{
	memset(out, 0, sizeof *out);
	struct search s;
	search_init(&s, set, net, opt);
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
