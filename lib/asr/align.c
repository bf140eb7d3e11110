/* align.c - Viterbi forced alignment with a beam and band-limited
 * back-pointers (see align.h). */
#include "asr/align.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

enum slot_kind { SLOT_PHONE, SLOT_BEGIN, SLOT_PAUSE, SLOT_END };

struct slot {
	enum slot_kind kind;
	char name[16];
	char model_name[32];
	int model;
	int base, nem;       /* first global state, emitting states */
};

struct pred { int u; float lp; };

struct graph {
	struct slot *slots;
	size_t nslots;
	int nstates;
	int *state_slot;     /* global state -> slot */
	int *state_hmm;      /* global state -> index into set->states */
	int *pred_start;     /* nstates+1: preds of v are pred[pred_start[v] .. pred_start[v+1]) */
	struct pred *pred;
	float *init;         /* per state: log prob of starting there at frame 0 */
	float *final;        /* per state: log prob of ending the utterance there */
	int *reach;          /* per state: highest state reachable in one frame from any u <= v */
};

static bool is_pause(const char *p) { return strcmp(p, "|") == 0 || strcmp(p, ",") == 0; }

/* The first of the names that the model has, or NULL. */
static const char *first_known(const struct hmm_set *set, const char *const *names)
{
	for (; *names; names++)
		if (hmm_find(set, *names) >= 0)
			return *names;
	return NULL;
}

const char *const align_silence_names[] = { "silB", "silE", "sil", "SIL", "sp", NULL };

bool align_silence_name(const char *name)
{
	for (const char *const *n = align_silence_names; *n; n++)
		if (!strcmp(*n, name))
			return true;
	return false;
}

/* the graph's choice among them, first that the model has */
static const char *const begin_names[] = { "silB", "sil", "SIL", "sp", NULL };
static const char *const end_names[] = { "silE", "sil", "SIL", "sp", NULL };
static const char *const pause_names[] = { "sp", "sil", "SIL", "silE", NULL };

bool align_edge_silence(const char *name, bool at_end)
{
	for (const char *const *n = at_end ? end_names : begin_names; *n; n++)
		if (!strcmp(*n, name))
			return true;
	return false;
}

/* Triphone through the logical list: l-p+r, p+r, l-p, p. */
static int context_model(const struct hmm_set *set, const char *l, const char *p, const char *r, char *name)
{
	char buf[4][64];
	int n = 0;
	if (l && r) snprintf(buf[n++], 64, "%.15s-%.15s+%.15s", l, p, r);
	if (r) snprintf(buf[n++], 64, "%.15s+%.15s", p, r);
	if (l) snprintf(buf[n++], 64, "%.15s-%.15s", l, p);
	snprintf(buf[n++], 64, "%s", p);
	for (int i = 0; i < n; i++) {
		int m = hmm_find(set, buf[i]);
		if (m >= 0) {
			snprintf(name, 32, "%.31s", buf[i]);
			return m;
		}
	}
	return -1;
}

/* A set with only triphones of p (no monophone p): any logical name with
 * centre p stands for it.  Returns the model and sets name, or -1. */
static int any_with_centre(const struct hmm_set *set, const char *p, char *name)
{
	size_t len = strlen(p);
	for (size_t k = 0; k < set->nlogical; k++) {
		const char *ln = hmm_logical_name(set, k), *c = strchr(ln, '-');
		c = c ? c + 1 : ln;
		if (strncmp(c, p, len) == 0 && (c[len] == 0 || c[len] == '+')) {
			snprintf(name, 32, "%.31s", ln);
			return hmm_logical_model(set, k);
		}
	}
	return -1;
}

void align_check_phones(const struct hmm_set *set, const char *const *phones, size_t n)
{
	char name[32];
	for (size_t i = 0; i < n; i++)
		if (!is_pause(phones[i]) && context_model(set, NULL, phones[i], NULL, name) < 0
		    && any_with_centre(set, phones[i], name) < 0)
			die_input(set->source, 0, "the model has no HMM for the phone '%s'", phones[i]);
	if (!first_known(set, pause_names))
		die_input(set->source, 0, "the model has no silence or pause HMM (silB, silE, sp or sil)");
}

size_t align_missing_contexts(const struct hmm_set *set, const char *const *phones, size_t n, char *missing,
                              char *used)
{
	bool triphones = false;
	for (size_t i = 0; i < set->nmodels && !triphones && !set->hooks; i++)
		triphones = strpbrk(set->models[i].name, "+-") != NULL;
	size_t count = 0;
	for (size_t i = 0; i < n && triphones; i++) {
		if (is_pause(phones[i]))
			continue;
		const char *l = NULL, *r = NULL;
		for (size_t k = i; k-- > 0 && !l;)
			l = is_pause(phones[k]) ? NULL : phones[k];
		for (size_t k = i + 1; k < n && !r; k++)
			r = is_pause(phones[k]) ? NULL : phones[k];
		char full[64], name[32];
		if (l && r)
			snprintf(full, sizeof full, "%.15s-%.15s+%.15s", l, phones[i], r);
		else if (l || r)
			snprintf(full, sizeof full, "%.15s%s%.15s", l ? l : phones[i], l ? "-" : "+", l ? phones[i] : r);
		else
			continue;
		if (hmm_find(set, full) >= 0)
			continue;
		if (count++ == 0) {
			if (context_model(set, l, phones[i], r, name) < 0 && any_with_centre(set, phones[i], name) < 0)
				name[0] = 0;
			snprintf(missing, 32, "%.31s", full);
			snprintf(used, 32, "%s", name);
		}
	}
	return count;
}

static void add_slot(struct slot **slots, size_t *n, size_t *cap, enum slot_kind kind, const char *name)
{
	GROW(*slots, *cap, *n + 1);
	struct slot *s = &(*slots)[(*n)++];
	memset(s, 0, sizeof *s);
	s->kind = kind;
	snprintf(s->name, sizeof s->name, "%s", name);
}

static bool optional(const struct slot *s) { return s->kind != SLOT_PHONE; }

static void graph_build(struct graph *g, const struct hmm_set *set, const char *const *phones, size_t n)
{
	memset(g, 0, sizeof *g);
	size_t cap = 0;
	const char *bn = first_known(set, begin_names), *en = first_known(set, end_names), *pn = first_known(set, pause_names);
	add_slot(&g->slots, &g->nslots, &cap, SLOT_BEGIN, bn);
	for (size_t i = 0; i < n; i++) {
		if (is_pause(phones[i])) {
			/* none at the ends (the silences are there), none twice */
			if (g->slots[g->nslots - 1].kind == SLOT_PHONE)
				add_slot(&g->slots, &g->nslots, &cap, SLOT_PAUSE, pn);
		} else {
			add_slot(&g->slots, &g->nslots, &cap, SLOT_PHONE, phones[i]);
		}
	}
	if (g->slots[g->nslots - 1].kind == SLOT_PAUSE)
		g->nslots--;
	add_slot(&g->slots, &g->nslots, &cap, SLOT_END, en);

	/* models, with contexts from the neighbouring phones */
	int total = 0;
	for (size_t i = 0; i < g->nslots; i++) {
		struct slot *s = &g->slots[i];
		if (s->kind == SLOT_PHONE) {
			const char *l = NULL, *r = NULL;
			for (size_t k = i; k-- > 0;)
				if (g->slots[k].kind != SLOT_PAUSE) {
					if (g->slots[k].kind == SLOT_PHONE) l = g->slots[k].name;
					break;
				}
			for (size_t k = i + 1; k < g->nslots; k++)
				if (g->slots[k].kind != SLOT_PAUSE) {
					if (g->slots[k].kind == SLOT_PHONE) r = g->slots[k].name;
					break;
				}
			s->model = context_model(set, l, s->name, r, s->model_name);
			if (s->model < 0)
				s->model = any_with_centre(set, s->name, s->model_name);
		} else {
			s->model = hmm_find(set, s->name);
			snprintf(s->model_name, sizeof s->model_name, "%s", s->name);
		}
		if (s->model < 0)
			die_input(set->source, 0, "the model has no HMM for the phone '%s'", s->name);
		s->base = total;
		s->nem = set->models[s->model].n - 2;
		total += s->nem;
	}
	g->nstates = total;
	g->state_slot = xmalloc(sizeof(int) * (size_t)total);
	g->state_hmm = xmalloc(sizeof(int) * (size_t)total);
	g->init = xmalloc(sizeof(float) * (size_t)total);
	g->final = xmalloc(sizeof(float) * (size_t)total);
	g->reach = xmalloc(sizeof(int) * (size_t)total);
	g->pred_start = xmalloc(sizeof(int) * (size_t)(total + 1));
	size_t pcap = 0, np = 0;
	/* a slot can start the utterance when only optional ones precede it,
	 * end it when only optional ones follow */
	size_t first_phone = g->nslots, last_phone = 0;
	for (size_t k = 0; k < g->nslots; k++)
		if (!optional(&g->slots[k])) {
			if (first_phone == g->nslots) first_phone = k;
			last_phone = k;
		}
	for (size_t j = 0; j < g->nslots; j++) {
		const struct slot *sj = &g->slots[j];
		const struct hmm_model *mj = &set->models[sj->model];
		const float *aj = set->trans[mj->trans].logp;
		int nj = mj->n;
		bool start_ok = j <= first_phone, final_ok = j >= last_phone;
		for (int s = 1; s <= sj->nem; s++) {
			int v = sj->base + s - 1;
			g->state_slot[v] = (int)j;
			g->state_hmm[v] = mj->state[s - 1];
			g->pred_start[v] = (int)np;
			g->init[v] = start_ok ? aj[0 * nj + s] : -INFINITY;
			g->final[v] = final_ok ? aj[s * nj + nj - 1] : -INFINITY;
			for (int s2 = 1; s2 <= sj->nem; s2++)
				if (aj[s2 * nj + s] > -INFINITY) {
					GROW(g->pred, pcap, np + 1);
					g->pred[np++] = (struct pred){ sj->base + s2 - 1, aj[s2 * nj + s] };
				}
			if (aj[0 * nj + s] > -INFINITY) {
				/* from the exits of the slots that can precede j */
				for (size_t i = j; i-- > 0;) {
					const struct slot *si = &g->slots[i];
					const struct hmm_model *mi = &set->models[si->model];
					const float *ai = set->trans[mi->trans].logp;
					for (int s2 = 1; s2 <= si->nem; s2++) {
						float lp = ai[s2 * mi->n + mi->n - 1];
						if (lp > -INFINITY) {
							GROW(g->pred, pcap, np + 1);
							g->pred[np++] = (struct pred){ si->base + s2 - 1, lp + aj[0 * nj + s] };
						}
					}
					if (!optional(si))
						break;
				}
			}
			if ((int)np - g->pred_start[v] > 255)
				die("alignment graph: too many predecessors");
		}
	}
	g->pred_start[total] = (int)np;
	/* reach[v] = max successor of any u <= v */
	for (int v = 0; v < total; v++)
		g->reach[v] = v;
	for (int v = 0; v < total; v++)
		for (int p = g->pred_start[v]; p < g->pred_start[v + 1]; p++) {
			int u = g->pred[p].u;
			if (g->reach[u] < v) g->reach[u] = v;
		}
	for (int v = 1; v < total; v++)
		if (g->reach[v] < g->reach[v - 1]) g->reach[v] = g->reach[v - 1];
}

static void graph_free(struct graph *g)
{
	free(g->slots);
	free(g->state_slot);
	free(g->state_hmm);
	free(g->pred_start);
	free(g->pred);
	free(g->init);
	free(g->final);
	free(g->reach);
	memset(g, 0, sizeof *g);
}

long align_min_frames(const struct hmm_set *set, const char *const *phones, size_t n)
{
	long total = 0;
	char name[32];
	for (size_t i = 0; i < n; i++) {
		if (is_pause(phones[i]))
			continue;
		int m = context_model(set, NULL, phones[i], NULL, name);
		/* shortest entry->exit path in emitting states (skips shorten it) */
		long best = 3;
		if (m >= 0) {
			const struct hmm_model *mm = &set->models[m];
			const float *a = set->trans[mm->trans].logp;
			int N = mm->n;
			long dist[64];
			for (int s = 0; s < N; s++) dist[s] = 1L << 30;
			dist[0] = 0;
			for (int s = 0; s < N; s++)
				for (int s2 = s + 1; s2 < N; s2++)
					if (a[s * N + s2] > -INFINITY && dist[s] + (s2 < N - 1) < dist[s2])
						dist[s2] = dist[s] + (s2 < N - 1);
			best = dist[N - 1] < 1 ? 1 : dist[N - 1];
		}
		total += best;
	}
	return total;
}

/* The duration prior's cap (align.h): rate times the mean frames per
 * emitting state of the transcript's phones, at least ALIGN_DURATION_MIN. */
static int duration_cap(const struct graph *g, size_t T, double rate)
{
	long nem = 0;
	for (size_t i = 0; i < g->nslots; i++)
		if (g->slots[i].kind == SLOT_PHONE)
			nem += g->slots[i].nem;
	double cap = ceil(rate * (double)T / (double)(nem ? nem : 1));
	if (cap > 1e6) cap = 1e6;
	return cap < ALIGN_DURATION_MIN ? ALIGN_DURATION_MIN : (int)cap;
}

/* Back-pointers in chunks that never move (growing one buffer by doubling
 * copied it, and each moved page faulted again). */
struct bp_pool {
	uint8_t **chunk;
	size_t nchunk, chunk_cap, left, bytes;
	uint8_t *at;
};

/* width bytes of back-pointers for one frame */
static uint8_t *bp_take(struct bp_pool *pool, int width)
{
	if ((size_t)width > pool->left) {
		size_t size = (size_t)width > ((size_t)1 << 20) ? (size_t)width : (size_t)1 << 20;
		GROW(pool->chunk, pool->chunk_cap, pool->nchunk + 1);
		pool->chunk[pool->nchunk++] = pool->at = xmalloc(size);
		pool->left = size;
		pool->bytes += size;
	}
	uint8_t *bp = pool->at;
	pool->at += width;
	pool->left -= (size_t)width;
	return bp;
}

static void bp_free(struct bp_pool *pool)
{
	for (size_t i = 0; i < pool->nchunk; i++)
		free(pool->chunk[i]);
	free(pool->chunk);
}

/* One Viterbi pass's state: the scores of the live states [lo, hi] at the
 * current frame, and each frame's band of back-pointers. */
struct viterbi {
	const struct graph *g;
	int S;
	double beam;
	int cap;                     /* duration prior's cap (0: none) */
	/* per state: the speech-span prior's costs per frame (align_options'
	 * phone_cost or end_cost by the state's slot), or NULL; NULL as a
	 * whole when there is no prior */
	const float **cost;
	double *cur, *nxt;
	/* frames that the survivor of each state has spent in it (the
	 * duration prior, align.h) */
	int *dcur, *dnxt;
	int *band_lo, *band_n;       /* per frame: first state and width of its band */
	uint8_t **band;              /* per frame: back-pointers (predecessor index) */
	struct bp_pool pool;
	struct hmm_scorer sc;
	int lo, hi;                  /* live states; hi < 0: none */
	double best;                 /* the best score at the current frame */
};

static void viterbi_init(struct viterbi *vt, const struct hmm_set *set, const struct graph *g, size_t T,
                         double beam, int cap, const struct align_options *opt)
{
	memset(vt, 0, sizeof *vt);
	int S = vt->S = g->nstates;
	vt->g = g;
	vt->beam = beam;
	vt->cap = cap;
	if (opt && (opt->phone_cost || opt->end_cost)) {
		vt->cost = xmalloc(sizeof *vt->cost * (size_t)S);
		for (int v = 0; v < S; v++) {
			enum slot_kind k = g->slots[g->state_slot[v]].kind;
			vt->cost[v] = k == SLOT_PHONE ? opt->phone_cost : k == SLOT_END ? opt->end_cost : NULL;
		}
	}
	vt->cur = xmalloc(sizeof(double) * (size_t)S);
	vt->nxt = xmalloc(sizeof(double) * (size_t)S);
	vt->dcur = xcalloc((size_t)S, sizeof(int));
	vt->dnxt = xcalloc((size_t)S, sizeof(int));
	for (int v = 0; v < S; v++)
		vt->cur[v] = vt->nxt[v] = -INFINITY;
	vt->band_lo = xmalloc(sizeof(int) * T);
	vt->band_n = xmalloc(sizeof(int) * T);
	vt->band = xmalloc(sizeof(uint8_t *) * T);
	hmm_scorer_init(&vt->sc, set);
}

/* The speech-span prior's cost of state v at frame t (align_options). */
static double prior_cost(const struct viterbi *vt, int v, size_t t)
{
	return vt->cost && vt->cost[v] ? vt->cost[v][t] : 0;
}

/* Frame 0: the initial states, scored. */
static void viterbi_start(struct viterbi *vt, const float *x)
{
	const struct graph *g = vt->g;
	hmm_scorer_frame(&vt->sc, 0, x);
	vt->lo = vt->S;
	vt->hi = -1;
	vt->best = -INFINITY;
	for (int v = 0; v < vt->S; v++)
		if (g->init[v] > -INFINITY) {
			vt->cur[v] = g->init[v] + hmm_scorer_state(&vt->sc, g->state_hmm[v]) - prior_cost(vt, v, 0);
			vt->dcur[v] = 1;
			if (v < vt->lo) vt->lo = v;
			if (v > vt->hi) vt->hi = v;
			if (vt->cur[v] > vt->best) vt->best = vt->cur[v];
		}
	vt->band_lo[0] = 0;
	vt->band_n[0] = 0;
	vt->band[0] = NULL;
}

/* Frame t, 1: every state reachable from the live ones takes its best
 * predecessor (back-pointer kept), within the beam of the last frame's
 * best, scored on frame t into nxt; returns the frame's best. */
static double viterbi_expand(struct viterbi *vt, size_t t, int nlo, int nhi)
{
	const struct graph *g = vt->g;
	int width = nhi - nlo + 1;
	uint8_t *bp = bp_take(&vt->pool, width);
	vt->band[t] = bp;
	vt->band_lo[t] = nlo;
	vt->band_n[t] = width;
	double fbest = -INFINITY;
	for (int v = nlo; v <= nhi; v++) {
		double b = -INFINITY;
		int arg = 0;
		/* past the cap a phone state's self-loop costs the penalty */
		bool over = vt->cap > 0 && vt->dcur[v] >= vt->cap && g->slots[g->state_slot[v]].kind == SLOT_PHONE;
		/* cur is -inf outside [lo, hi]: no range test needed */
		for (int p = g->pred_start[v], k = 0; p < g->pred_start[v + 1]; p++, k++) {
			double s = vt->cur[g->pred[p].u] + g->pred[p].lp;
			if (over && g->pred[p].u == v) s -= ALIGN_DURATION_PENALTY;
			if (s > b) { b = s; arg = k; }
		}
		bp[v - nlo] = (uint8_t)arg;
		vt->dnxt[v] = b > -INFINITY && g->pred[g->pred_start[v] + arg].u == v ? vt->dcur[v] + 1 : 1;
		if (b > -INFINITY && b >= vt->best - vt->beam) {
			b += hmm_scorer_state(&vt->sc, g->state_hmm[v]) - prior_cost(vt, v, t);
			if (b > fbest) fbest = b;
		} else {
			b = -INFINITY;
		}
		vt->nxt[v] = b;
	}
	return fbest;
}

/* Frame t, 2: the states within the beam of the frame's best become the
 * live ones (cur), the rest -inf; false when none is left. */
static bool viterbi_prune(struct viterbi *vt, int nlo, int nhi, double fbest)
{
	for (int v = vt->lo; v <= vt->hi; v++)
		vt->cur[v] = -INFINITY;
	vt->lo = vt->S;
	vt->hi = -1;
	double floor_ = fbest - vt->beam;
	for (int v = nlo; v <= nhi; v++) {
		if (vt->nxt[v] >= floor_ && vt->nxt[v] > -INFINITY) {
			vt->cur[v] = vt->nxt[v];
			vt->dcur[v] = vt->dnxt[v];
			if (v < vt->lo) vt->lo = v;
			vt->hi = v;
		}
		vt->nxt[v] = -INFINITY;
	}
	for (int v = vt->lo; v <= vt->hi; v++)
		if (!(vt->cur[v] >= floor_)) vt->cur[v] = -INFINITY;
	vt->best = fbest;
	return vt->hi >= 0;
}

/* The best live final state after the last frame, and the path to it
 * through the back-pointers; false if no final state is live. */
static bool viterbi_backtrace(const struct viterbi *vt, size_t T, int *path)
{
	const struct graph *g = vt->g;
	int end = -1;
	double b = -INFINITY;
	for (int v = vt->lo; v <= vt->hi; v++)
		if (g->final[v] > -INFINITY && vt->cur[v] + g->final[v] > b) {
			b = vt->cur[v] + g->final[v];
			end = v;
		}
	if (end < 0)
		return false;
	int u = end;
	for (size_t t = T; t-- > 0;) {
		path[t] = u;
		if (t == 0) break;
		int k = vt->band[t][u - vt->band_lo[t]];
		u = g->pred[g->pred_start[u] + k].u;
	}
	return true;
}

static void viterbi_free(struct viterbi *vt)
{
	hmm_scorer_free(&vt->sc);
	free(vt->cur);
	free(vt->nxt);
	free(vt->dcur);
	free(vt->dnxt);
	free(vt->band_lo);
	free(vt->band_n);
	bp_free(&vt->pool);
	free(vt->band);
	free(vt->cost);
}

/* One Viterbi pass with a given beam; false if no path reached the end. */
static bool viterbi(const struct hmm_set *set, const struct graph *g, const float *frames, size_t T,
                    double beam, int cap, const struct align_options *opt, int *path, size_t *peak)
{
	struct viterbi vt;
	viterbi_init(&vt, set, g, T, beam, cap, opt);
	viterbi_start(&vt, frames);
	bool ok = vt.hi >= 0;
	for (size_t t = 1; t < T && ok; t++) {
		hmm_scorer_frame(&vt.sc, (long)t, frames + t * (size_t)set->dim);
		int nlo = vt.lo, nhi = g->reach[vt.hi];
		double fbest = viterbi_expand(&vt, t, nlo, nhi);
		ok = viterbi_prune(&vt, nlo, nhi, fbest);
	}
	ok = ok && viterbi_backtrace(&vt, T, path);
	*peak = vt.pool.bytes + sizeof(double) * 2 * (size_t)vt.S + (sizeof(int) * 2 + sizeof(uint8_t *)) * T;
	viterbi_free(&vt);
	return ok;
}

/* Energy-guided even split: silences outside the loud part, the phones
 * spread evenly over it. */
static void even_split(const struct graph *g, size_t T, const float *energy, int *path)
{
	size_t s0 = 0, e0 = T;
	if (energy && T > 0) {
		float mx = energy[0];
		for (size_t t = 0; t < T; t++)
			if (energy[t] > mx) mx = energy[t];
		float thr = mx - 3 * 2.302585f;  /* 30 dB below the loudest frame */
		while (s0 < T && energy[s0] < thr) s0++;
		while (e0 > s0 && energy[e0 - 1] < thr) e0--;
	}
	size_t nph = 0;
	for (size_t i = 0; i < g->nslots; i++)
		nph += g->slots[i].kind == SLOT_PHONE;
	if (e0 - s0 < nph * 3) { s0 = 0; e0 = T; }
	size_t k = 0;
	for (size_t t = 0; t < T; t++) {
		const struct slot *s;
		if (t < s0) s = &g->slots[0];
		else if (t >= e0) s = &g->slots[g->nslots - 1];
		else {
			size_t ph = (t - s0) * nph / (e0 - s0), seen = 0;
			for (k = 0; k < g->nslots; k++)
				if (g->slots[k].kind == SLOT_PHONE && seen++ == ph) break;
			s = &g->slots[k];
			/* spread the frames of the phone over its states */
			size_t from = (ph * (e0 - s0) + nph - 1) / nph + s0, to = ((ph + 1) * (e0 - s0) + nph - 1) / nph + s0;
			size_t len = to > from ? to - from : 1, pos = t >= from ? t - from : 0;
			path[t] = s->base + (int)(pos * (size_t)s->nem / len);
			continue;
		}
		path[t] = s->base + (int)((t < s0 ? t * (size_t)s->nem / (s0 ? s0 : 1)
		                                   : (t - e0) * (size_t)s->nem / (T - e0 ? T - e0 : 1)));
	}
}

void align_run(const struct hmm_set *set, const float *frames, size_t nframes,
               const char *const *phones, size_t n, const float *energy,
               const struct align_options *opt, struct align_result *out)
{
	memset(out, 0, sizeof *out);
	struct graph g;
	graph_build(&g, set, phones, n);
	int *path = xmalloc(sizeof(int) * (nframes ? nframes : 1));
	double beam = opt && opt->beam > 0 ? opt->beam : ALIGN_DEFAULT_BEAM;
	int retries = opt && opt->retries > 0 ? opt->retries : 3;
	double rate = !opt || opt->duration == 0 ? ALIGN_DEFAULT_DURATION : opt->duration;
	int cap = rate > 0 ? duration_cap(&g, nframes, rate) : 0;
	out->duration_cap = cap;
	bool ok = false;
	for (int r = 0; r <= retries && !ok && nframes > 0; r++, beam *= 2) {
		size_t peak = 0;
		ok = viterbi(set, &g, frames, nframes, beam, cap, opt, path, &peak);
		if (peak > out->peak_bytes) out->peak_bytes = peak;
		out->beam_used = beam;
	}
	if (!ok) {
		even_split(&g, nframes, energy, path);
		out->fallback = true;
	}
	/* segments and scores along the path (the scorer's numbers are
	 * hmm_state_loglik's, vectorised) */
	double acoustic = 0, total = 0;
	struct hmm_scorer sc;
	hmm_scorer_init(&sc, set);
	for (size_t t = 0; t < nframes; t++) {
		int v = path[t], slot = g.state_slot[v];
		const float *x = frames + t * (size_t)set->dim;
		double b;
		if (set->hooks) {
			b = hmm_state_loglik(set, g.state_hmm[v], x);
		} else {
			hmm_scorer_frame(&sc, (long)t, x);
			b = hmm_scorer_state(&sc, g.state_hmm[v]);
		}
		acoustic += b;
		struct align_seg *last = out->count ? &out->segs[out->count - 1] : NULL;
		if (!last || strcmp(last->name, g.slots[slot].name) != 0 || t == 0
		    || g.state_slot[path[t - 1]] != slot) {
			out->segs = xrealloc(out->segs, sizeof *out->segs * (out->count + 1));
			last = &out->segs[out->count++];
			memset(last, 0, sizeof *last);
			snprintf(last->name, sizeof last->name, "%s", g.slots[slot].name);
			snprintf(last->model, sizeof last->model, "%s", g.slots[slot].model_name);
			last->first = (long)t;
		}
		last->frames++;
		last->score += b;
		/* transition log-probabilities of the path */
		if (t == 0) {
			total += g.init[v];
		} else {
			int u = path[t - 1];
			float lp = -INFINITY;
			for (int p = g.pred_start[v]; p < g.pred_start[v + 1]; p++)
				if (g.pred[p].u == u && g.pred[p].lp > lp) lp = g.pred[p].lp;
			if (lp > -INFINITY) total += lp;
		}
	}
	if (nframes && g.final[path[nframes - 1]] > -INFINITY)
		total += g.final[path[nframes - 1]];
	for (size_t i = 0; i < out->count; i++)
		out->segs[i].score /= (double)out->segs[i].frames;
	hmm_scorer_free(&sc);
	out->acoustic = acoustic;
	out->total = total + acoustic;
	free(path);
	graph_free(&g);
}

void align_result_free(struct align_result *r)
{
	free(r->segs);
	memset(r, 0, sizeof *r);
}
