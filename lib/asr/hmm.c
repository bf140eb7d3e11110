/* hmm.c - the in-memory HMM set and its likelihoods (see hmm.h). */
#include "asr/hmm.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "util/cpu.h"
#include "util/die.h"

#define LOG_2PI 1.8378770664093453

void hmm_init(struct hmm_set *set, const char *source)
{
	memset(set, 0, sizeof *set);
	set->source = xstrdup(source ? source : "model");
	strcpy(set->frontend, "htk");
}

void hmm_free(struct hmm_set *set)
{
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
	set->bmean = xrealloc(set->bmean, now * sizeof(float));
	set->bivar = xrealloc(set->bivar, now * sizeof(float));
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

void hmm_index_blocks(struct hmm_set *set)
{
	bool own_scores = set->hooks && set->hooks->state_loglik;
	free(set->state_block_at);
	free(set->state_block);
	set->state_block_at = xmalloc(sizeof(size_t) * (set->nstates + 1));
	set->state_block = NULL;
	size_t nsb = 0, sbcap = 0;
	for (size_t i = 0; i < set->nstates; i++) {
		const struct hmm_state *s = &set->states[i];
		set->state_block_at[i] = nsb;
		for (int m = 0; m < s->ncomp && !own_scores; m++) {
			size_t b = (size_t)s->gauss[m] / HMM_BLOCK, k = set->state_block_at[i];
			while (k < nsb && set->state_block[k] != b)
				k++;
			if (k == nsb) {
				GROW(set->state_block, sbcap, nsb + 1);
				set->state_block[nsb++] = b;
			}
		}
	}
	set->state_block_at[set->nstates] = nsb;
}

void hmm_finish(struct hmm_set *set)
{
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
	}
	for (size_t i = 0; i < set->nmodels; i++) {
		const struct hmm_model *m = &set->models[i];
		if (m->n < 3 || m->trans < 0 || (size_t)m->trans >= set->ntrans || set->trans[m->trans].n != m->n)
			die_input(set->source, 0, "acoustic model: HMM %s has a bad transition matrix", m->name);
		for (int k = 0; k < m->n - 2; k++)
			if (m->state[k] < 0 || (size_t)m->state[k] >= set->nstates)
				die_input(set->source, 0, "acoustic model: HMM %s refers to a missing state", m->name);
	}
	hmm_index_blocks(set);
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

int hmm_find(const struct hmm_set *set, const char *logical)
{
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

/* Block b's log-likelihoods: per lane the scalar loop's operations in its
 * order (two 4-wide SSE accumulators, GCC/Clang vector extension).  The
 * padding lanes have gconst +inf: -inf. */
void hmm_block_loglik(const struct hmm_set *set, size_t b, const float *x, float *out)
{
	size_t d = (size_t)set->dim;
	const float *m = set->bmean + b * d * HMM_BLOCK, *iv = set->bivar + b * d * HMM_BLOCK;
	vec4 acc0 = { 0 }, acc1 = { 0 };
	for (size_t i = 0; i < d; i++, m += HMM_BLOCK, iv += HMM_BLOCK) {
		vec4 m0, m1, v0, v1;
		memcpy(&m0, m, sizeof m0);
		memcpy(&m1, m + 4, sizeof m1);
		memcpy(&v0, iv, sizeof v0);
		memcpy(&v1, iv + 4, sizeof v1);
		vec4 d0 = x[i] - m0, d1 = x[i] - m1;
		acc0 += d0 * d0 * v0;
		acc1 += d1 * d1 * v1;
	}
	vec4 g0, g1;
	memcpy(&g0, set->gconst + b * HMM_BLOCK, sizeof g0);
	memcpy(&g1, set->gconst + b * HMM_BLOCK + 4, sizeof g1);
	acc0 = -0.5f * (g0 + acc0);
	acc1 = -0.5f * (g1 + acc1);
	memcpy(out, &acc0, sizeof acc0);
	memcpy(out + 4, &acc1, sizeof acc1);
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
static bool have_avx2;
__attribute__((constructor)) static void hmm_cpu_init(void) { have_avx2 = cpu_has_avx2(); }
#endif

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

static float log_sum_scalar(const float *v, int n)
{
	float mx = max_of(v, n);
	if (!(mx > -INFINITY))
		return mx;
	float s = 0;
	for (int i = 0; i < n; i++)
		if (v[i] - mx > -24.0f)  /* below that a term adds < 4e-11 of the sum */
			s += expf(v[i] - mx);
	return mx + logf(s);
}

#ifdef HMM_AVX2
#include <immintrin.h>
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
		if (v[i] - mx > -24.0f)
			s += expf(v[i] - mx);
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

float hmm_state_loglik(const struct hmm_set *set, int state, const float *x)
{
	if (set->hooks && set->hooks->state_loglik)
		return set->hooks->state_loglik(set, NULL, -1, x, state);
	const struct hmm_state *s = &set->states[state];
	if (s->ncomp <= 0)
		return -INFINITY;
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
	sc->gstamp = xmalloc(sizeof(long) * (set->ngauss + 1));
	sc->gcache = xmalloc(sizeof(float) * (set->ngauss + HMM_BLOCK));
	sc->sstamp = xmalloc(sizeof(long) * (set->nstates + 1));
	sc->scache = xmalloc(sizeof(float) * (set->nstates + 1));
	for (size_t i = 0; i < set->ngauss; i++)
		sc->gstamp[i] = -1;
	for (size_t i = 0; i < set->nstates; i++)
		sc->sstamp[i] = -1;
	if (set->hooks && set->hooks->scratch_new)
		sc->scratch = set->hooks->scratch_new(set);
}

void hmm_scorer_free(struct hmm_scorer *sc)
{
	if (sc->scratch && sc->set->hooks && sc->set->hooks->scratch_free)
		sc->set->hooks->scratch_free(sc->scratch);
	free(sc->gstamp);
	free(sc->gcache);
	free(sc->sstamp);
	free(sc->scache);
	memset(sc, 0, sizeof *sc);
}

void hmm_scorer_frame(struct hmm_scorer *sc, long t, const float *x)
{
	sc->frame = t;
	sc->x = x;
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
	/* the state's blocks not computed yet this frame (whole blocks: their
	 * neighbours are most likely this state's, or this codebook's, other
	 * components) */
	size_t need[32];
	int nneed = 0;
	for (size_t k = set->state_block_at[state]; k < set->state_block_at[state + 1]; k++) {
		size_t b = set->state_block[k];
		if (sc->gstamp[b] == sc->frame)
			continue;
		sc->gstamp[b] = sc->frame;
		need[nneed++] = b;
		if (nneed == 32) {
			blocks_loglik(set, need, nneed, sc->x, sc->gcache);
			nneed = 0;
		}
	}
	blocks_loglik(set, need, nneed, sc->x, sc->gcache);
	float buf[256], *v = n <= 256 ? buf : xmalloc(sizeof(float) * (size_t)n);
	for (int m = 0; m < n; m++)
		v[m] = s->logw[m] + sc->gcache[s->gauss[m]];
	float r = log_sum(v, n);
	if (v != buf)
		free(v);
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
