/* hmm.c - the in-memory HMM set and its likelihoods (see hmm.h). */
#include "asr/hmm.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "asr/hmmimage.h"
#include "util/bigalloc.h"
#include "util/cpu.h"
#include "util/die.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#define LOG_2PI 1.8378770664093453

void hmm_init(struct hmm_set *set, const char *source)
{
	memset(set, 0, sizeof *set);
	set->source = xstrdup(source ? source : "model");
	strcpy(set->frontend, "htk");
}

void hmm_free(struct hmm_set *set)
{
	if (set->image) {   /* its arrays lie in the image (hmmimage.h) */
		hmmimage_close(set);
		free(set->source);
		memset(set, 0, sizeof *set);
		return;
	}
	for (size_t i = 0; i < set->nstates; i++) {
		free(set->states[i].name);
		free(set->states[i].gauss);
		free(set->states[i].logw);
	}
	for (size_t i = 0; i < set->ntrans; i++) {
		free(set->trans[i].name);
		free(set->trans[i].logp);
	}
	for (size_t i = 0; i < set->nmodels; i++) {
		free(set->models[i].name);
		free(set->models[i].state);
	}
	for (size_t i = 0; i < set->nlogical; i++)
		free(set->logical[i].name);
	free(set->states);
	free(set->codebook_at);
	free(set->codebook_gauss);
	free(set->codebook_block_at);
	free(set->codebook_block);
	free(set->codebook_dense);
	free(set->trans);
	free(set->models);
	free(set->logical);
	free(set->bmean);
	free(set->bivar);
	free(set->state_block_at);
	free(set->state_block);
	free(set->gconst);
	free(set->source);
	if (set->hooks) {
		if (set->hooks->free_ctx)
			set->hooks->free_ctx(set->hooks->ctx);
		free(set->hooks);
	}
	memset(set, 0, sizeof *set);
}

/* Where dimension i of gaussian g lives in the blocked arrays. */
static size_t block_at(size_t dim, size_t g, size_t i)
{
	return ((g / HMM_BLOCK) * dim + i) * HMM_BLOCK + g % HMM_BLOCK;
}

void hmm_reserve_gauss(struct hmm_set *set, size_t n)
{
	if (n <= set->gauss_cap)
		return;
	size_t d = (size_t)set->dim, cap = (n + HMM_BLOCK - 1) / HMM_BLOCK * HMM_BLOCK;
	size_t was = set->gauss_cap * d, now = cap * d;
	if (!set->bmean) {   /* a set built at once (a copy: noiseadapt.h): huge pages where they pay */
		set->bmean = xmalloc_big(now * sizeof(float));
		set->bivar = xmalloc_big(now * sizeof(float));
	} else {
		set->bmean = xrealloc(set->bmean, now * sizeof(float));
		set->bivar = xrealloc(set->bivar, now * sizeof(float));
	}
	/* the lanes past the last gaussian: zeros, never garbage */
	memset(set->bmean + was, 0, (now - was) * sizeof(float));
	memset(set->bivar + was, 0, (now - was) * sizeof(float));
	set->gconst = xrealloc(set->gconst, cap * sizeof(float));
	for (size_t g = set->gauss_cap; g < cap; g++)
		set->gconst[g] = INFINITY;   /* padding lanes: log N = -inf */
	set->gauss_cap = cap;
}

int hmm_add_gauss(struct hmm_set *set, const float *mean, const float *var, double gconst)
{
	size_t d = (size_t)set->dim;
	if (set->ngauss + 1 > set->gauss_cap)
		hmm_reserve_gauss(set, set->gauss_cap ? set->gauss_cap * 2 : 256);
	size_t g = set->ngauss++;
	bool given = gconst >= 0;  /* false for NAN too */
	double gc = (double)d * LOG_2PI;
	for (size_t i = 0; i < d; i++) {
		double v = var[i] > 1e-20 ? var[i] : 1e-20;
		set->bmean[block_at(d, g, i)] = mean[i];
		set->bivar[block_at(d, g, i)] = (float)(1.0 / v);
		if (!given)
			gc += log(v);
	}
	set->gconst[g] = (float)(given ? gconst : gc);
	return (int)g;
}

float hmm_gauss_mean(const struct hmm_set *set, int g, int i)
{
	return set->bmean[block_at((size_t)set->dim, (size_t)g, (size_t)i)];
}

void hmm_gauss_set_mean(struct hmm_set *set, int g, int i, float v)
{
	set->bmean[block_at((size_t)set->dim, (size_t)g, (size_t)i)] = v;
}

float hmm_gauss_ivar(const struct hmm_set *set, int g, int i)
{
	return set->bivar[block_at((size_t)set->dim, (size_t)g, (size_t)i)];
}

static char *dup_or_null(const char *s) { return s && *s ? xstrdup(s) : NULL; }

int hmm_add_state(struct hmm_set *set, const char *name, int ncomp, const int *gauss, const float *logw)
{
	GROW(set->states, set->states_cap, set->nstates + 1);
	struct hmm_state *s = &set->states[set->nstates];
	s->name = dup_or_null(name);
	s->codebook = -1;
	s->gauss = xmalloc(sizeof(int) * (size_t)(ncomp > 0 ? ncomp : 1));
	s->logw = xmalloc(sizeof(float) * (size_t)(ncomp > 0 ? ncomp : 1));
	s->ncomp = 0;
	for (int m = 0; m < ncomp; m++) {
		if (!(logw[m] > -INFINITY) || gauss[m] < 0)
			continue;
		s->gauss[s->ncomp] = gauss[m];
		s->logw[s->ncomp++] = logw[m];
	}
	return (int)set->nstates++;
}

int hmm_add_codebook(struct hmm_set *set, int n, const int *gauss)
{
	GROW(set->codebook_at, set->codebooks_cap, set->ncodebooks + 2);
	if (set->ncodebooks == 0)
		set->codebook_at[0] = 0;
	size_t at = set->codebook_at[set->ncodebooks];
	GROW(set->codebook_gauss, set->codebook_gauss_cap, at + (size_t)n);
	memcpy(set->codebook_gauss + at, gauss, sizeof(int) * (size_t)n);
	set->codebook_at[set->ncodebooks + 1] = at + (size_t)n;
	return (int)set->ncodebooks++;
}

int hmm_add_trans(struct hmm_set *set, const char *name, int n, const float *logp)
{
	GROW(set->trans, set->trans_cap, set->ntrans + 1);
	struct hmm_trans *t = &set->trans[set->ntrans];
	t->name = dup_or_null(name);
	t->n = n;
	t->logp = xmalloc(sizeof(float) * (size_t)n * (size_t)n);
	memcpy(t->logp, logp, sizeof(float) * (size_t)n * (size_t)n);
	return (int)set->ntrans++;
}

int hmm_add_model(struct hmm_set *set, const char *name, int n, const int *state, int trans)
{
	GROW(set->models, set->models_cap, set->nmodels + 1);
	struct hmm_model *m = &set->models[set->nmodels];
	m->name = xstrdup(name);
	m->n = n;
	m->state = xmalloc(sizeof(int) * (size_t)(n > 2 ? n - 2 : 1));
	for (int i = 0; i < n - 2; i++)
		m->state[i] = state[i];
	m->trans = trans;
	return (int)set->nmodels++;
}

int hmm_find_physical(const struct hmm_set *set, const char *name)
{
	for (size_t i = 0; i < set->nmodels; i++)
		if (strcmp(set->models[i].name, name) == 0)
			return (int)i;
	return -1;
}

bool hmm_add_logical(struct hmm_set *set, const char *name, const char *physical)
{
	int m = hmm_find_physical(set, physical);
	if (m < 0)
		return false;
	hmm_add_logical_index(set, name, m);
	return true;
}

void hmm_add_logical_index(struct hmm_set *set, const char *name, int model)
{
	GROW(set->logical, set->logical_cap, set->nlogical + 1);
	set->logical[set->nlogical].name = xstrdup(name);
	set->logical[set->nlogical++].model = model;
}

static int cmp_logical(const void *a, const void *b)
{
	return strcmp(((const struct hmm_logical *)a)->name, ((const struct hmm_logical *)b)->name);
}

/* The distinct gaussian blocks of the list g[0..len), in the order of
 * first use, appended to (*block)[*nb ..) (of *cap). */
static void append_blocks(const int *g, size_t len, size_t **block, size_t *nb, size_t *cap)
{
	size_t from = *nb;
	for (size_t m = 0; m < len; m++) {
		size_t b = (size_t)g[m] / HMM_BLOCK, k = from;
		while (k < *nb && (*block)[k] != b)
			k++;
		if (k == *nb) {
			GROW(*block, *cap, *nb + 1);
			(*block)[(*nb)++] = b;
		}
	}
}

/* The distinct gaussian blocks of each of n gaussian lists, in the order
 * of first use, list i's at (*block)[(*at)[i] .. (*at)[i+1]): the lists
 * are the states' components (states), the codebooks' members (set), or
 * empty (neither). */
static void block_lists(size_t n, const struct hmm_state *states, const struct hmm_set *set, size_t **at,
                        size_t **block)
{
	free(*at);
	free(*block);
	*at = xmalloc(sizeof(size_t) * (n + 1));
	*block = NULL;
	size_t nb = 0, cap = 0;
	for (size_t i = 0; i < n; i++) {
		(*at)[i] = nb;
		const int *g = states ? states[i].gauss : set ? set->codebook_gauss + set->codebook_at[i] : NULL;
		size_t len = states ? (size_t)states[i].ncomp : set ? set->codebook_at[i + 1] - set->codebook_at[i] : 0;
		append_blocks(g, len, block, &nb, &cap);
	}
	(*at)[n] = nb;
}

void hmm_index_blocks_like(struct hmm_set *set, const struct hmm_set *like, const bool *changed)
{
	size_t n = set->nstates, nb = 0, cap = 0;
	for (size_t i = 0; i < n; i++)
		cap += changed[i] ? (size_t)set->states[i].ncomp : like->state_block_at[i + 1] - like->state_block_at[i];
	free(set->state_block_at);
	free(set->state_block);
	set->state_block_at = xmalloc(sizeof(size_t) * (n + 1));
	size_t *block = xmalloc(sizeof(size_t) * (cap ? cap : 1));
	for (size_t i = 0; i < n; i++) {
		set->state_block_at[i] = nb;
		if (changed[i]) {
			append_blocks(set->states[i].gauss, (size_t)set->states[i].ncomp, &block, &nb, &cap);
		} else {
			size_t from = like->state_block_at[i], len = like->state_block_at[i + 1] - from;
			memcpy(block + nb, like->state_block + from, sizeof(size_t) * len);
			nb += len;
		}
	}
	set->state_block_at[n] = nb;
	set->state_block = block;
}

void hmm_index_blocks(struct hmm_set *set)
{
	if (set->hooks && set->hooks->state_loglik)
		block_lists(set->nstates, NULL, NULL, &set->state_block_at, &set->state_block);
	else
		block_lists(set->nstates, set->states, NULL, &set->state_block_at, &set->state_block);
}

/* Each codebook's gaussian blocks, and whether it fills them. */
static void index_codebooks(struct hmm_set *set)
{
	block_lists(set->ncodebooks, NULL, set, &set->codebook_block_at, &set->codebook_block);
	/* codebooks that are whole blocks of consecutive gaussians */
	free(set->codebook_dense);
	set->codebook_dense = xmalloc(sizeof(bool) * (set->ncodebooks + 1));
	for (size_t c = 0; c < set->ncodebooks; c++) {
		size_t at = set->codebook_at[c], n = set->codebook_at[c + 1] - at;
		bool dense = n % HMM_BLOCK == 0 && set->codebook_gauss[at] % HMM_BLOCK == 0;
		for (size_t m = 1; m < n && dense; m++)
			dense = set->codebook_gauss[at + m] == set->codebook_gauss[at] + (int)m;
		set->codebook_dense[c] = dense;
	}
}

void hmm_finish(struct hmm_set *set)
{
	if (set->image)
		die_usage("%s: a compiled model image cannot take another logical list (compile the list into it: iface-mkmodel)",
		          set->source);
	if (set->dim <= 0 || set->nmodels == 0)
		die_input(set->source, 0, "acoustic model has no HMMs");
	bool own_scores = set->hooks && set->hooks->state_loglik;
	for (size_t i = 0; i < set->nstates && !own_scores; i++) {
		const struct hmm_state *s = &set->states[i];
		if (s->ncomp == 0)
			die_input(set->source, 0, "acoustic model: state %zu has no mixture component", i);
		for (int m = 0; m < s->ncomp; m++)
			if (s->gauss[m] < 0 || (size_t)s->gauss[m] >= set->ngauss)
				die_input(set->source, 0, "acoustic model: state %zu refers to a missing gaussian", i);
		if (s->codebook >= 0 && (size_t)s->codebook >= set->ncodebooks)
			die_input(set->source, 0, "acoustic model: state %zu refers to a missing codebook", i);
		set->states[i].ascending = true;
		for (int m = 1; m < s->ncomp; m++)
			if (s->gauss[m] <= s->gauss[m - 1])
				set->states[i].ascending = false;
	}
	for (size_t k = 0; set->ncodebooks && k < set->codebook_at[set->ncodebooks]; k++)
		if (set->codebook_gauss[k] < 0 || (size_t)set->codebook_gauss[k] >= set->ngauss)
			die_input(set->source, 0, "acoustic model: a codebook refers to a missing gaussian");
	if (set->tmix < 0 || set->tmix > HMM_TMIX_MAX)
		die_input(set->source, 0, "acoustic model: %d gaussians a tied state (at most %d)", set->tmix, HMM_TMIX_MAX);
	for (size_t i = 0; i < set->nmodels; i++) {
		const struct hmm_model *m = &set->models[i];
		if (m->n < 3 || m->trans < 0 || (size_t)m->trans >= set->ntrans || set->trans[m->trans].n != m->n)
			die_input(set->source, 0, "acoustic model: HMM %s has a bad transition matrix", m->name);
		for (int k = 0; k < m->n - 2; k++)
			if (m->state[k] < 0 || (size_t)m->state[k] >= set->nstates)
				die_input(set->source, 0, "acoustic model: HMM %s refers to a missing state", m->name);
	}
	hmm_index_blocks(set);
	index_codebooks(set);
	/* physical names are logical names too, unless a list already has them */
	if (set->nlogical)
		qsort(set->logical, set->nlogical, sizeof *set->logical, cmp_logical);
	size_t had = set->nlogical;
	for (size_t i = 0; i < set->nmodels; i++) {
		struct hmm_logical key = { set->models[i].name, 0 };
		if (had && bsearch(&key, set->logical, had, sizeof key, cmp_logical))
			continue;
		GROW(set->logical, set->logical_cap, set->nlogical + 1);
		set->logical[set->nlogical].name = xstrdup(set->models[i].name);
		set->logical[set->nlogical++].model = (int)i;
	}
	qsort(set->logical, set->nlogical, sizeof *set->logical, cmp_logical);
	/* a name listed twice: the first listing stays (qsort is not stable:
	 * equal names map to the same model in the lists we read) */
	size_t k = 0;
	for (size_t i = 0; i < set->nlogical; i++) {
		if (k && strcmp(set->logical[k - 1].name, set->logical[i].name) == 0) {
			free(set->logical[i].name);
			continue;
		}
		set->logical[k++] = set->logical[i];
	}
	set->nlogical = k;
}

static int cmp_ltab(const void *key, const void *entry, void *pool)
{
	return strcmp(key, (const char *)pool + ((const struct hmm_ltab *)entry)->name);
}

const char *hmm_logical_name(const struct hmm_set *set, size_t i)
{
	return set->ltab ? set->ltab_pool + set->ltab[i].name : set->logical[i].name;
}

int hmm_logical_model(const struct hmm_set *set, size_t i)
{
	return set->ltab ? set->ltab[i].model : set->logical[i].model;
}

int hmm_find(const struct hmm_set *set, const char *logical)
{
	if (set->ltab) {
		size_t lo = 0, hi = set->nlogical;
		while (lo < hi) {
			size_t mid = lo + (hi - lo) / 2;
			int c = cmp_ltab(logical, &set->ltab[mid], (void *)set->ltab_pool);
			if (c == 0)
				return set->ltab[mid].model;
			if (c < 0)
				hi = mid;
			else
				lo = mid + 1;
		}
		return -1;
	}
	struct hmm_logical key = { (char *)logical, 0 };
	const struct hmm_logical *l = set->nlogical
		? bsearch(&key, set->logical, set->nlogical, sizeof key, cmp_logical) : NULL;
	if (l)
		return l->model;
	return set->hooks && set->hooks->resolve ? set->hooks->resolve(set, logical) : -1;
}

float hmm_gauss_loglik(const struct hmm_set *set, int g, const float *x)
{
	size_t d = (size_t)set->dim;
	const float *m = set->bmean + block_at(d, (size_t)g, 0), *iv = set->bivar + block_at(d, (size_t)g, 0);
	float acc = 0;
	for (size_t i = 0; i < d; i++) {
		float diff = x[i] - m[i * HMM_BLOCK];
		acc += diff * diff * iv[i * HMM_BLOCK];
	}
	return -0.5f * (set->gconst[g] + acc);
}

typedef float vec4 __attribute__((vector_size(16)));
typedef float vec8 __attribute__((vector_size(32)));
typedef int ivec4 __attribute__((vector_size(16)));
typedef int ivec8 __attribute__((vector_size(32)));

/* hmm_block_loglik's numbers for block b into out, for the lanes whose
 * running sum (x - mean)^2 / variance, plus their gconst when with_gconst,
 * stays within th[d] after every dimension d; returns the lanes that
 * passed it, a bit each (all set: the block stopped there, out is not
 * written).  Julius' gprune_beam compares the sum alone, formed in the
 * same order from 0 (th: the frame before's largest sums there plus its
 * beam); an exact top-N compares the whole -2 log N so far with the list's
 * last (th[d] the same for every d: the sum only grows). */
static unsigned block_bounded(const struct hmm_set *set, size_t b, const float *x, const float *th, bool with_gconst,
                              float *out)
{
	size_t d = (size_t)set->dim;
	const float *m = set->bmean + b * d * HMM_BLOCK, *iv = set->bivar + b * d * HMM_BLOCK;
	vec4 acc0 = { 0 }, acc1 = { 0 }, g0, g1;
	memcpy(&g0, set->gconst + b * HMM_BLOCK, sizeof g0);
	memcpy(&g1, set->gconst + b * HMM_BLOCK + 4, sizeof g1);
	vec4 off0 = with_gconst ? g0 : (vec4){ 0 }, off1 = with_gconst ? g1 : (vec4){ 0 };
	ivec4 over0 = { 0 }, over1 = { 0 };
	for (size_t i = 0; i < d; i++, m += HMM_BLOCK, iv += HMM_BLOCK) {
		vec4 m0, m1, v0, v1;
		memcpy(&m0, m, sizeof m0);
		memcpy(&m1, m + 4, sizeof m1);
		memcpy(&v0, iv, sizeof v0);
		memcpy(&v1, iv + 4, sizeof v1);
		vec4 d0 = x[i] - m0, d1 = x[i] - m1;
		acc0 += d0 * d0 * v0;
		acc1 += d1 * d1 * v1;
		over0 |= acc0 + off0 > th[i];
		over1 |= acc1 + off1 > th[i];
		ivec4 all = over0 & over1;
		if ((all[0] & all[1] & all[2] & all[3]) != 0)
			return 0xff;
	}
	acc0 = -0.5f * (g0 + acc0);
	acc1 = -0.5f * (g1 + acc1);
	memcpy(out, &acc0, sizeof acc0);
	memcpy(out + 4, &acc1, sizeof acc1);
	unsigned pruned = 0;
	for (int l = 0; l < 4; l++)
		pruned |= (over0[l] != 0) << l | (over1[l] != 0) << (l + 4);
	return pruned;
}

/* Block b's log-likelihoods: per lane the scalar loop's operations in its
 * order (two 4-wide SSE accumulators, GCC/Clang vector extension), no
 * bound.  The padding lanes have gconst +inf: -inf. */
void hmm_block_loglik(const struct hmm_set *set, size_t b, const float *x, float *out)
{
	float none[1024];
	for (int d = 0; d < set->dim; d++)
		none[d] = INFINITY;
	block_bounded(set, b, x, none, false, out);
}

#ifdef CPU_X86_SIMD
#define HMM_AVX2 1
/* Two blocks at once: two independent 8-wide chains (no FMA: the target
 * has none, so nothing is contracted and every lane rounds as above). */
__attribute__((target("avx2")))
static void blocks2_avx2(const struct hmm_set *set, size_t ba, size_t bb, const float *x, float *outa, float *outb)
{
	size_t d = (size_t)set->dim;
	const float *ma = set->bmean + ba * d * HMM_BLOCK, *va = set->bivar + ba * d * HMM_BLOCK;
	const float *mb = set->bmean + bb * d * HMM_BLOCK, *vb = set->bivar + bb * d * HMM_BLOCK;
	vec8 a = { 0 }, b = { 0 }, ga, gb;
	for (size_t i = 0; i < d; i++) {
		vec8 m0, v0, m1, v1;
		memcpy(&m0, ma + i * HMM_BLOCK, sizeof m0);
		memcpy(&v0, va + i * HMM_BLOCK, sizeof v0);
		memcpy(&m1, mb + i * HMM_BLOCK, sizeof m1);
		memcpy(&v1, vb + i * HMM_BLOCK, sizeof v1);
		vec8 d0 = x[i] - m0, d1 = x[i] - m1;
		a += d0 * d0 * v0;
		b += d1 * d1 * v1;
	}
	memcpy(&ga, set->gconst + ba * HMM_BLOCK, sizeof ga);
	memcpy(&gb, set->gconst + bb * HMM_BLOCK, sizeof gb);
	a = -0.5f * (ga + a);
	b = -0.5f * (gb + b);
	memcpy(outa, &a, sizeof a);
	memcpy(outb, &b, sizeof b);
}
/* block_bounded with one 8-wide vector (the same operations per lane) */
__attribute__((target("avx2")))
static unsigned block_bounded_avx2(const struct hmm_set *set, size_t b, const float *x, const float *th,
                                   bool with_gconst, float *out)
{
	size_t d = (size_t)set->dim;
	const float *m = set->bmean + b * d * HMM_BLOCK, *iv = set->bivar + b * d * HMM_BLOCK;
	vec8 acc = { 0 }, g;
	memcpy(&g, set->gconst + b * HMM_BLOCK, sizeof g);
	vec8 off = with_gconst ? g : (vec8){ 0 };
	ivec8 over = { 0 };
	for (size_t i = 0; i < d; i++, m += HMM_BLOCK, iv += HMM_BLOCK) {
		vec8 m0, v0;
		memcpy(&m0, m, sizeof m0);
		memcpy(&v0, iv, sizeof v0);
		vec8 d0 = x[i] - m0;
		acc += d0 * d0 * v0;
		over |= acc + off > th[i];
		if (_mm256_testc_si256((__m256i)over, _mm256_set1_epi32(-1)))
			return 0xff;
	}
	acc = -0.5f * (g + acc);
	memcpy(out, &acc, sizeof acc);
	return (unsigned)_mm256_movemask_ps((__m256)over);
}
/* block_bounded_avx2 without the gconst over the blocks bs[0..n), four
 * side by side: the dimensions outer, so that each dimension's x and th
 * are broadcast once for four blocks, and a group of four stops (every
 * HMM_GROUP_CHECK dimensions) when all its lanes are over.  Per lane the
 * same operations in the same order as block_bounded_avx2; block b's
 * numbers into cache + b*HMM_BLOCK and its lanes over into pruned[b]
 * (0xff: all of them, its numbers not written, as when it stops alone). */
#define HMM_GROUP_CHECK 4
/* one dimension of one block: the running sum and the lanes over */
__attribute__((target("avx2"), always_inline))
static inline void bounded_step(vec8 *acc, ivec8 *over, const float *m, const float *v, vec8 xj, vec8 tj)
{
	vec8 mj, vj, t;
	memcpy(&mj, m, sizeof mj);
	memcpy(&vj, v, sizeof vj);
	t = xj - mj;
	*acc += t * t * vj;
	*over |= *acc > tj;
}
__attribute__((target("avx2")))
static void blocks_bounded_avx2(const struct hmm_set *set, const size_t *bs, size_t n, const float *x,
                                const float *th, unsigned char *pruned, float *cache)
{
	size_t d = (size_t)set->dim, k = 0;
	const size_t stride = d * HMM_BLOCK;
	for (; k + 4 <= n; k += 4) {
		const float *m0 = set->bmean + bs[k] * stride, *v0 = set->bivar + bs[k] * stride;
		const float *m1 = set->bmean + bs[k + 1] * stride, *v1 = set->bivar + bs[k + 1] * stride;
		const float *m2 = set->bmean + bs[k + 2] * stride, *v2 = set->bivar + bs[k + 2] * stride;
		const float *m3 = set->bmean + bs[k + 3] * stride, *v3 = set->bivar + bs[k + 3] * stride;
		vec8 a0 = { 0 }, a1 = { 0 }, a2 = { 0 }, a3 = { 0 };
		ivec8 o0 = { 0 }, o1 = { 0 }, o2 = { 0 }, o3 = { 0 };
		bool stopped = false;
		for (size_t i = 0; i < d && !stopped; i += HMM_GROUP_CHECK) {
			size_t end = i + HMM_GROUP_CHECK < d ? i + HMM_GROUP_CHECK : d;
			for (size_t j = i; j < end; j++) {
				vec8 xj = _mm256_set1_ps(x[j]), tj = _mm256_set1_ps(th[j]);
				size_t at = j * HMM_BLOCK;
				bounded_step(&a0, &o0, m0 + at, v0 + at, xj, tj);
				bounded_step(&a1, &o1, m1 + at, v1 + at, xj, tj);
				bounded_step(&a2, &o2, m2 + at, v2 + at, xj, tj);
				bounded_step(&a3, &o3, m3 + at, v3 + at, xj, tj);
			}
			stopped = _mm256_testc_si256((__m256i)(o0 & o1 & o2 & o3), _mm256_set1_epi32(-1));
		}
		const vec8 *acc[4] = { &a0, &a1, &a2, &a3 };
		const ivec8 *over[4] = { &o0, &o1, &o2, &o3 };
		for (int q = 0; q < 4; q++) {
			size_t b = bs[k + (size_t)q];
			pruned[b] = stopped ? 0xff : (unsigned char)_mm256_movemask_ps((__m256)*over[q]);
			if (pruned[b] == 0xff)
				continue;
			vec8 g, r;
			memcpy(&g, set->gconst + b * HMM_BLOCK, sizeof g);
			r = -0.5f * (g + *acc[q]);
			memcpy(cache + b * HMM_BLOCK, &r, sizeof r);
		}
	}
	for (; k < n; k++)
		pruned[bs[k]] = (unsigned char)block_bounded_avx2(set, bs[k], x, th, false, cache + bs[k] * HMM_BLOCK);
}
static bool have_avx2;
__attribute__((constructor)) static void hmm_cpu_init(void) { have_avx2 = cpu_has_avx2(); }
#endif

static unsigned block_bounded_any(const struct hmm_set *set, size_t b, const float *x, const float *th,
                                  bool with_gconst, float *out)
{
#ifdef HMM_AVX2
	if (have_avx2)
		return block_bounded_avx2(set, b, x, th, with_gconst, out);
#endif
	return block_bounded(set, b, x, th, with_gconst, out);
}

/* The blocks bs[0..n) into cache (block b at cache + b*HMM_BLOCK). */
static void blocks_loglik(const struct hmm_set *set, const size_t *bs, int n, const float *x, float *cache)
{
	int k = 0;
#ifdef HMM_AVX2
	if (have_avx2)
		for (; k + 1 < n; k += 2)
			blocks2_avx2(set, bs[k], bs[k + 1], x, cache + bs[k] * HMM_BLOCK, cache + bs[k + 1] * HMM_BLOCK);
#endif
	for (; k < n; k++)
		hmm_block_loglik(set, bs[k], x, cache + bs[k] * HMM_BLOCK);
}

/* log sum exp over n terms, n >= 1: the reference, and the fallback on
 * machines without AVX2 and FMA */
static float max_of(const float *v, int n)
{
	float mx = v[0];
	for (int i = 1; i < n; i++)
		if (v[i] > mx) mx = v[i];
	return mx;
}

/* A term of the log-add, d = v - max <= 0: below -24 it adds < 4e-11 of
 * the sum and is left out; the largest term's expf(0) is 1 exactly (a
 * tied state's two likeliest gaussians: one expf call, not two). */
static inline float exp_term(float d)
{
	return d == 0 ? 1.0f : d > -24.0f ? expf(d) : 0.0f;
}

static float log_sum_scalar(const float *v, int n)
{
	float mx = max_of(v, n);
	if (!(mx > -INFINITY))
		return mx;
	float s = 0;
	for (int i = 0; i < n; i++)
		s += exp_term(v[i] - mx);
	return mx + logf(s);
}

#ifdef HMM_AVX2
/* expf of four floats, to the bit what glibc's expf gives on a machine
 * with AVX2 and FMA (its __expf_fma, which such a machine runs: the
 * algorithm of ARM's optimized-routines, a 32-entry table of 2^(i/32) and
 * a cubic, in double, with the same fused operations in the same order),
 * for arguments in [-88, 88]; tests/unit/hmm.c compares the two. */
static const uint64_t exp2f_tab[32] = {
	0x3ff0000000000000, 0x3fefd9b0d3158574, 0x3fefb5586cf9890f, 0x3fef9301d0125b51,
	0x3fef72b83c7d517b, 0x3fef54873168b9aa, 0x3fef387a6e756238, 0x3fef1e9df51fdee1,
	0x3fef06fe0a31b715, 0x3feef1a7373aa9cb, 0x3feedea64c123422, 0x3feece086061892d,
	0x3feebfdad5362a27, 0x3feeb42b569d4f82, 0x3feeab07dd485429, 0x3feea47eb03a5585,
	0x3feea09e667f3bcd, 0x3fee9f75e8ec5f74, 0x3feea11473eb0187, 0x3feea589994cce13,
	0x3feeace5422aa0db, 0x3feeb737b0cdc5e5, 0x3feec49182a3f090, 0x3feed503b23e255d,
	0x3feee89f995ad3ad, 0x3feeff76f2fb5e47, 0x3fef199bdd85529c, 0x3fef3720dcef9069,
	0x3fef5818dcfba487, 0x3fef7c97337b9b5f, 0x3fefa4afa2a490da, 0x3fefd0765b6e4540,
};

__attribute__((target("avx2,fma")))
static __m128 expf4(__m128 x)
{
	const __m256d invln2n = _mm256_set1_pd(0x1.71547652b82fep+0 * 32), shift = _mm256_set1_pd(0x1.8p+52);
	const __m256d c0 = _mm256_set1_pd(0x1.c6af84b912394p-5 / 32 / 32 / 32);
	const __m256d c1 = _mm256_set1_pd(0x1.ebfce50fac4f3p-3 / 32 / 32);
	const __m256d c2 = _mm256_set1_pd(0x1.62e42ff0c52d6p-1 / 32);
	__m256d xd = _mm256_cvtps_pd(x);
	__m256d kd = _mm256_fmadd_pd(invln2n, xd, shift);
	__m256i ki = _mm256_castpd_si256(kd);
	kd = _mm256_sub_pd(kd, shift);
	__m256d r = _mm256_fmsub_pd(invln2n, xd, kd);
	__m256i t = _mm256_i64gather_epi64((const long long *)exp2f_tab, _mm256_and_si256(ki, _mm256_set1_epi64x(31)), 8);
	t = _mm256_add_epi64(t, _mm256_slli_epi64(ki, 47));
	__m256d sc = _mm256_castsi256_pd(t);
	__m256d z = _mm256_fmadd_pd(r, c0, c1);
	__m256d r2 = _mm256_mul_pd(r, r);
	__m256d y = _mm256_fmadd_pd(r, c2, _mm256_set1_pd(1.0));
	y = _mm256_fmadd_pd(z, r2, y);
	return _mm256_cvtpd_ps(_mm256_mul_pd(y, sc));
}

/* log_sum_scalar's number, its exponentials four at a time (the sum still
 * in order: float addition is not associative) */
__attribute__((target("avx2,fma")))
static float log_sum_avx2(const float *v, int n)
{
	float mx = max_of(v, n);
	if (!(mx > -INFINITY))
		return mx;
	float s = 0, e[4];
	__m128 vmx = _mm_set1_ps(mx), lim = _mm_set1_ps(-24.0f);
	int i = 0;
	for (; i + 4 <= n; i += 4) {
		__m128 d = _mm_sub_ps(_mm_loadu_ps(v + i), vmx);
		/* below the limit: 0 (s + 0 is s), and no exp of -inf or NaN */
		__m128 keep = _mm_cmpgt_ps(d, lim);
		_mm_storeu_ps(e, _mm_and_ps(expf4(_mm_and_ps(d, keep)), keep));
		s += e[0];
		s += e[1];
		s += e[2];
		s += e[3];
	}
	for (; i < n; i++)
		s += exp_term(v[i] - mx);
	return mx + logf(s);
}
static bool have_fma;
__attribute__((constructor)) static void hmm_fma_init(void) { have_fma = cpu_has_avx2_fma(); }
#endif

float hmm_log_sum(const float *v, int n)
{
#ifdef HMM_AVX2
	if (have_fma)
		return log_sum_avx2(v, n);
#endif
	return log_sum_scalar(v, n);
}
#define log_sum hmm_log_sum

/* Gaussian g (log N in val[g]) into the list top/tv of k <= N, best
 * first (an equal one after those already there); returns the new k. */
__attribute__((always_inline))
static inline int top_insert(int *top, float *tv, int k, int N, int g, const float *val)
{
	float v = val[g];
	if (k == N && !(v > tv[N - 1]))
		return k;
	int j = k < N ? k++ : N - 1;
	for (; j > 0 && v > tv[j - 1]; j--) {
		tv[j] = tv[j - 1];
		top[j] = top[j - 1];
	}
	tv[j] = v;
	top[j] = g;
	return k;
}

/* The positions of the k <= N largest of val[0..n) (ties: the earlier
 * first), largest first, into top; returns k. */
static int top_positions(const float *val, int n, int N, int *top)
{
	float tv[HMM_TMIX_MAX];
	int k = 0;
	for (int i = 0; i < n; i++)
		k = top_insert(top, tv, k, N, i, val);
	return k;
}

/* The component of state s that is gaussian g, or -1 (a binary search
 * where the components are in ascending order, as a tied state's are when
 * its codebook was placed in order: binhmm.c). */
static int component_of(const struct hmm_state *s, int g)
{
	if (s->ascending && s->gauss[s->ncomp - 1] - s->gauss[0] == s->ncomp - 1) {   /* consecutive */
		int m = g - s->gauss[0];
		return m >= 0 && m < s->ncomp ? m : -1;
	}
	if (!s->ascending) {
		for (int m = 0; m < s->ncomp; m++)
			if (s->gauss[m] == g)
				return m;
		return -1;
	}
	int lo = 0, hi = s->ncomp - 1;
	while (lo <= hi) {
		int mid = (lo + hi) / 2;
		if (s->gauss[mid] == g)
			return mid;
		if (s->gauss[mid] < g)
			lo = mid + 1;
		else
			hi = mid - 1;
	}
	return -1;
}

/* A tied state's log-likelihood from its codebook's likeliest gaussians
 * top[0..k) (gaussian indices; val: log N by gaussian): the state's
 * weights of those it has, log-added. */
static float tied_from_top(const struct hmm_state *s, const int *top, int k, const float *val)
{
	float v[HMM_TMIX_MAX];
	int n = 0;
	for (int i = 0; i < k; i++) {
		int m = component_of(s, top[i]);
		if (m >= 0)
			v[n++] = s->logw[m] + val[top[i]];
	}
	return n ? log_sum(v, n) : HMM_LOG_ZERO;
}

static bool scores_top(const struct hmm_set *set, const struct hmm_state *s)
{
	return set->tmix > 0 && s->codebook >= 0;
}

float hmm_state_loglik(const struct hmm_set *set, int state, const float *x)
{
	if (set->hooks && set->hooks->state_loglik)
		return set->hooks->state_loglik(set, NULL, -1, x, state);
	const struct hmm_state *s = &set->states[state];
	if (s->ncomp <= 0)
		return -INFINITY;
	if (scores_top(set, s)) {
		size_t at = set->codebook_at[s->codebook], n = set->codebook_at[s->codebook + 1] - at;
		float *v = xmalloc(sizeof(float) * (n ? n : 1)), *val = xmalloc(sizeof(float) * set->ngauss);
		for (size_t m = 0; m < n; m++)
			val[set->codebook_gauss[at + m]] = v[m] = hmm_gauss_loglik(set, set->codebook_gauss[at + m], x);
		int top[HMM_TMIX_MAX];
		int k = top_positions(v, (int)n, set->tmix, top);
		for (int i = 0; i < k; i++)
			top[i] = set->codebook_gauss[at + (size_t)top[i]];
		float r = tied_from_top(s, top, k, val);
		free(v);
		free(val);
		return r;
	}
	float buf[256], *v = s->ncomp <= 256 ? buf : xmalloc(sizeof(float) * (size_t)s->ncomp);
	for (int m = 0; m < s->ncomp; m++)
		v[m] = s->logw[m] + hmm_gauss_loglik(set, s->gauss[m], x);
	float r = log_sum(v, s->ncomp);
	if (v != buf)
		free(v);
	return r;
}

void hmm_scorer_init(struct hmm_scorer *sc, const struct hmm_set *set)
{
	memset(sc, 0, sizeof *sc);
	sc->set = set;
	sc->frame = -1;
	size_t nblocks = (set->ngauss + HMM_BLOCK - 1) / HMM_BLOCK;
	sc->gstamp = xmalloc(sizeof(long) * (nblocks + 1));
	sc->gcache = xmalloc(sizeof(float) * (set->ngauss + HMM_BLOCK));
	sc->sstamp = xmalloc(sizeof(long) * (set->nstates + 1));
	sc->scache = xmalloc(sizeof(float) * (set->nstates + 1));
	sc->cstamp = xmalloc(sizeof(long) * (set->ncodebooks + 1));
	sc->ctop = xmalloc(sizeof(int) * (set->ncodebooks * HMM_TMIX_MAX + 1));
	sc->tmix = set->tmix;
	sc->ctop_n = xmalloc(sizeof(int) * (set->ncodebooks + 1));
	for (size_t c = 0; c < set->ncodebooks; c++)
		sc->cstamp[c] = -1;
	size_t most = 1;   /* the most components of a state, gaussians of a codebook */
	for (size_t i = 0; i < set->nstates; i++)
		if ((size_t)set->states[i].ncomp > most) most = (size_t)set->states[i].ncomp;
	for (size_t c = 0; c < set->ncodebooks; c++)
		if (set->codebook_at[c + 1] - set->codebook_at[c] > most) most = set->codebook_at[c + 1] - set->codebook_at[c];
	sc->tmp = xmalloc(sizeof(float) * (most + (size_t)set->dim));
	sc->bpruned = xcalloc(set->ngauss / HMM_BLOCK + 1, 1);
	for (size_t b = 0; b < nblocks; b++)
		sc->gstamp[b] = -1;
	for (size_t i = 0; i < set->nstates; i++)
		sc->sstamp[i] = -1;
	if (set->hooks && set->hooks->scratch_new)
		sc->scratch = set->hooks->scratch_new(set);
}

void hmm_scorer_tied(struct hmm_scorer *sc, int tmix, bool exact)
{
	if (tmix < 0 || tmix > HMM_TMIX_MAX)
		die("hmm_scorer_tied: %d gaussians a tied state (at most %d)", tmix, HMM_TMIX_MAX);
	sc->tmix = sc->set->tmix > 0 ? tmix : 0;   /* a model without codebooks stays as it is */
	sc->tmix_exact = exact;
}

void hmm_scorer_free(struct hmm_scorer *sc)
{
	if (sc->scratch && sc->set->hooks && sc->set->hooks->scratch_free)
		sc->set->hooks->scratch_free(sc->scratch);
	free(sc->gstamp);
	free(sc->gcache);
	free(sc->sstamp);
	free(sc->scache);
	free(sc->cstamp);
	free(sc->ctop);
	free(sc->ctop_n);
	free(sc->tmp);
	free(sc->bpruned);
	memset(sc, 0, sizeof *sc);
}

void hmm_scorer_frame(struct hmm_scorer *sc, long t, const float *x)
{
	sc->frame = t;
	sc->x = x;
}

/* The blocks bs[at .. end) that the cache lacks this frame, computed
 * (whole blocks: their neighbours are most likely the same state's or
 * codebook's other components). */
static void scorer_blocks(struct hmm_scorer *sc, const size_t *bs, size_t at, size_t end)
{
	size_t need[32];
	int nneed = 0;
	for (size_t k = at; k < end; k++) {
		size_t b = bs[k];
		if (sc->gstamp[b] == sc->frame)
			continue;
		sc->gstamp[b] = sc->frame;
		need[nneed++] = b;
		if (nneed == 32) {
			blocks_loglik(sc->set, need, nneed, sc->x, sc->gcache);
			nneed = 0;
		}
	}
	blocks_loglik(sc->set, need, nneed, sc->x, sc->gcache);
}

/* A state's mixture, every component. */
static float scorer_mixture(struct hmm_scorer *sc, int state, const struct hmm_state *s)
{
	const struct hmm_set *set = sc->set;
	int n = s->ncomp;
	scorer_blocks(sc, set->state_block, set->state_block_at[state], set->state_block_at[state + 1]);
	float *v = sc->tmp;
	for (int m = 0; m < n; m++)
		v[m] = s->logw[m] + sc->gcache[s->gauss[m]];
	return log_sum(v, n);
}


/* Julius' gprune_beam thresholds for frame x from the frame before's list
 * last[0..nlast): th[d] = the largest running sum (x - mean)^2 / variance
 * over dimensions 0..d of those gaussians, plus HMM_TMIX_BEAM (each sum
 * formed in dimension order, the largest taken in list order from 0);
 * INFINITY without a list. */
static void julius_thresholds(const struct hmm_set *set, const float *restrict x, const int *last, int nlast,
                              float *restrict th)
{
	size_t dim = (size_t)set->dim;
	if (nlast == 0) {
		for (size_t d = 0; d < dim; d++)
			th[d] = INFINITY;
		return;
	}
	const float *m[HMM_TMIX_MAX], *iv[HMM_TMIX_MAX];
	float acc[HMM_TMIX_MAX];
	for (int i = 0; i < nlast; i++) {
		size_t g = (size_t)last[i], at = g / HMM_BLOCK * dim * HMM_BLOCK + g % HMM_BLOCK;
		m[i] = set->bmean + at;
		iv[i] = set->bivar + at;
		acc[i] = 0;
	}
	if (nlast == 2) {   /* the default tmix: two chains side by side, in registers */
		float acc0 = 0, acc1 = 0;
		for (size_t d = 0; d < dim; d++) {
			float x0 = x[d] - m[0][d * HMM_BLOCK], x1 = x[d] - m[1][d * HMM_BLOCK], mx = 0;
			acc0 += x0 * x0 * iv[0][d * HMM_BLOCK];
			acc1 += x1 * x1 * iv[1][d * HMM_BLOCK];
			mx = mx < acc0 ? acc0 : mx;
			mx = mx < acc1 ? acc1 : mx;
			th[d] = mx + HMM_TMIX_BEAM;
		}
		return;
	}
	for (size_t d = 0; d < dim; d++) {
		float mx = 0;
		for (int i = 0; i < nlast; i++) {
			float v = x[d] - m[i][d * HMM_BLOCK];
			acc[i] += v * v * iv[i][d * HMM_BLOCK];
			mx = mx < acc[i] ? acc[i] : mx;
		}
		th[d] = mx + HMM_TMIX_BEAM;
	}
}

/* Codebook c's likeliest gaussians for the current frame into the
 * scorer's top list, as Julius 4.6 finds them (its default build's
 * gprune_beam, then the tmix best): when the codebook's list of the frame
 * before is known, a gaussian is dropped as soon as its running sum over
 * the dimensions passes, at some dimension, the largest running sum there
 * of the frame before's listed gaussians plus HMM_TMIX_BEAM; the frame
 * before's listed ones are always kept.  Otherwise (the first frame, or a
 * codebook not scored the frame before) every gaussian competes. */
static void codebook_top_julius(struct hmm_scorer *sc, int c)
{
	const struct hmm_set *set = sc->set;
	int N = sc->tmix, *top = sc->ctop + (size_t)c * HMM_TMIX_MAX, nlast = 0, last[HMM_TMIX_MAX];
	float *th = sc->tmp, tv[HMM_TMIX_MAX];
	if (sc->frame > 0 && sc->cstamp[c] == sc->frame - 1)
		nlast = sc->ctop_n[c];
	memcpy(last, top, sizeof(int) * (size_t)nlast);
	julius_thresholds(set, sc->x, last, nlast, th);
	size_t b0 = set->codebook_block_at[c], b1 = set->codebook_block_at[c + 1];
#ifdef HMM_AVX2
	if (have_avx2)
		blocks_bounded_avx2(set, set->codebook_block + b0, b1 - b0, sc->x, th, sc->bpruned, sc->gcache);
	else
#endif
		for (size_t kb = b0; kb < b1; kb++) {
			size_t b = set->codebook_block[kb];
			sc->bpruned[b] = (uint8_t)block_bounded(set, b, sc->x, th, false, sc->gcache + b * HMM_BLOCK);
		}
	/* the candidates, best first: the frame before's list is never dropped */
	int k = 0;
	for (int i = 0; i < nlast; i++) {
		int g = last[i];
		if (sc->bpruned[g / HMM_BLOCK] == 0xff)   /* its block stopped early */
			sc->gcache[g] = hmm_gauss_loglik(set, g, sc->x);
		sc->bpruned[g / HMM_BLOCK] &= (unsigned char)~(1u << (g % HMM_BLOCK));
	}
	if (set->codebook_dense[c]) {
		/* the codebook fills its blocks: the lanes kept are the candidates */
		for (size_t kb = set->codebook_block_at[c]; kb < set->codebook_block_at[c + 1]; kb++) {
			size_t b = set->codebook_block[kb];
			for (unsigned keep = ~(unsigned)sc->bpruned[b] & 0xff; keep; keep &= keep - 1)
				k = top_insert(top, tv, k, N, (int)(b * HMM_BLOCK) + __builtin_ctz(keep), sc->gcache);
		}
	} else {
		for (size_t m = set->codebook_at[c]; m < set->codebook_at[c + 1]; m++) {
			int g = set->codebook_gauss[m];
			if (!(sc->bpruned[g / HMM_BLOCK] >> (g % HMM_BLOCK) & 1))
				k = top_insert(top, tv, k, N, g, sc->gcache);
		}
	}
	sc->ctop_n[c] = k;
}

/* Codebook c's tmix likeliest gaussians, exactly (Julius' "safe"
 * pruning): the frame before's list first, then each block of the
 * codebook, stopped as soon as every lane's running sum with its gconst
 * shows it cannot beat the list's last (a codebook that does not fill its
 * blocks: every gaussian computed). */
static void codebook_top_exact(struct hmm_scorer *sc, int c)
{
	const struct hmm_set *set = sc->set;
	int N = sc->tmix, *top = sc->ctop + (size_t)c * HMM_TMIX_MAX, k = 0;
	size_t dim = (size_t)set->dim;
	float tv[HMM_TMIX_MAX], *th = sc->tmp;
	size_t b0 = set->codebook_block_at[c], b1 = set->codebook_block_at[c + 1];
	if (!set->codebook_dense[c]) {
		for (size_t kb = b0; kb < b1; kb++)
			blocks_loglik(set, &set->codebook_block[kb], 1, sc->x, sc->gcache);
		for (size_t m = set->codebook_at[c]; m < set->codebook_at[c + 1]; m++)
			k = top_insert(top, tv, k, N, set->codebook_gauss[m], sc->gcache);
		sc->ctop_n[c] = k;
		return;
	}
	/* the blocks of the frame before's list first (whole: they set the
	 * limit), then the others against it */
	unsigned char *first = sc->bpruned;   /* here: 1 for the blocks done */
	int nlast = sc->frame > 0 && sc->cstamp[c] == sc->frame - 1 ? sc->ctop_n[c] : 0;
	size_t done[HMM_TMIX_MAX];
	int ndone = 0;
	for (int i = 0; i < nlast; i++) {
		size_t b = (size_t)top[i] / HMM_BLOCK;
		if (first[b])
			continue;
		first[b] = 1;
		done[ndone++] = b;
	}
	if (ndone > 0)
		blocks_loglik(set, done, ndone, sc->x, sc->gcache);
	for (int i = 0; i < ndone; i++)
		for (int l = 0; l < HMM_BLOCK; l++)
			k = top_insert(top, tv, k, N, (int)(done[i] * HMM_BLOCK) + l, sc->gcache);
	for (size_t kb = b0; kb < b1; kb++) {
		size_t b = set->codebook_block[kb];
		if (first[b])
			continue;
		/* a lane enters the list only above its last: -0.5 (gconst + sum) > tv[N-1] */
		float limit = k == N ? -2 * tv[N - 1] : INFINITY;
		for (size_t d = 0; d < dim; d++)
			th[d] = limit;
		unsigned out = block_bounded_any(set, b, sc->x, th, true, sc->gcache + b * HMM_BLOCK);
		for (unsigned keep = ~out & 0xff; keep; keep &= keep - 1)
			k = top_insert(top, tv, k, N, (int)(b * HMM_BLOCK) + __builtin_ctz(keep), sc->gcache);
	}
	for (int i = 0; i < ndone; i++)
		first[done[i]] = 0;
	sc->ctop_n[c] = k;
}

/* Codebook c's likeliest gaussians for the current frame into the
 * scorer's top list, once a frame. */
static void codebook_top(struct hmm_scorer *sc, int c)
{
	if (sc->tmix_exact)
		codebook_top_exact(sc, c);
	else
		codebook_top_julius(sc, c);
	sc->cstamp[c] = sc->frame;
}

/* A tied state: its codebook's likeliest gaussians this frame (found once
 * a frame per codebook), with the state's weights. */
static float scorer_tied(struct hmm_scorer *sc, const struct hmm_state *s)
{
	int c = s->codebook;
	if (sc->cstamp[c] != sc->frame)
		codebook_top(sc, c);
	return tied_from_top(s, sc->ctop + (size_t)c * HMM_TMIX_MAX, sc->ctop_n[c], sc->gcache);
}

float hmm_scorer_state(struct hmm_scorer *sc, int state)
{
	if (sc->sstamp[state] == sc->frame)
		return sc->scache[state];
	const struct hmm_set *set = sc->set;
	if (set->hooks && set->hooks->state_loglik) {
		float r = set->hooks->state_loglik(set, sc->scratch, sc->frame, sc->x, state);
		sc->sstamp[state] = sc->frame;
		sc->scache[state] = r;
		return r;
	}
	const struct hmm_state *s = &set->states[state];
	int n = s->ncomp;
	if (n <= 0)
		return -INFINITY;
	float r = sc->tmix > 0 && s->codebook >= 0 ? scorer_tied(sc, s) : scorer_mixture(sc, state, s);
	sc->sstamp[state] = sc->frame;
	sc->scache[state] = r;
	return r;
}

static const char *const base_names[] = {
	"WAVEFORM", "LPC", "LPREFC", "LPCEPSTRA", "LPDELCEP", "IREFC",
	"MFCC", "FBANK", "MELSPEC", "USER", "DISCRETE", "PLP",
};
static const char qual_letters[] = "ENDACZK0VT";

char *hmm_kind_name(unsigned kind, char *buf)
{
	unsigned base = kind & HMM_KIND_BASEMASK;
	if (base < sizeof base_names / sizeof *base_names)
		strcpy(buf, base_names[base]);
	else
		sprintf(buf, "KIND%u", base);
	for (int q = 0; qual_letters[q]; q++)
		if (kind & (0x40u << q)) {
			size_t n = strlen(buf);
			buf[n] = '_';
			buf[n + 1] = qual_letters[q];
			buf[n + 2] = 0;
		}
	return buf;
}

bool hmm_kind_parse(const char *name, unsigned *kind)
{
	size_t len = strcspn(name, "_");
	unsigned k = 0;
	bool found = false;
	for (unsigned b = 0; b < sizeof base_names / sizeof *base_names; b++)
		if (strlen(base_names[b]) == len && strncasecmp(name, base_names[b], len) == 0) {
			k = b;
			found = true;
		}
	if (!found)
		return false;
	for (const char *p = name + len; *p; p += 2) {
		if (p[0] != '_' || !p[1])
			return false;
		const char *q = strchr(qual_letters, p[1] >= 'a' ? p[1] - 32 : p[1]);
		if (!q)
			return false;
		k |= 0x40u << (q - qual_letters);
	}
	*kind = k;
	return true;
}

size_t hmm_total_components(const struct hmm_set *set)
{
	size_t n = 0;
	for (size_t i = 0; i < set->nstates; i++)
		n += (size_t)set->states[i].ncomp;
	return n;
}
