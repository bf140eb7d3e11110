/* mllr.c - MLLR mean adaptation from one utterance (see mllr.h). */
#include "asr/mllr.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

/* gammas below this are not gathered (a mixture's minor components) */
#define MLLR_MIN_GAMMA 1e-4

void mllr_options_default(struct mllr_options *opt)
{
	opt->classes = 2;
	opt->prior = MLLR_DEFAULT_PRIOR;
	opt->min_full = MLLR_DEFAULT_MIN_FULL;
	opt->min_bias = MLLR_DEFAULT_MIN_BIAS;
	opt->iterations = 1;
}

bool mllr_supported(const struct hmm_set *set)
{
	return !set->hooks && set->ngauss > 0 && set->bmean;
}

int mllr_blocks(const struct hmm_set *set, int at[MLLR_MAX_BLOCKS + 1])
{
	unsigned k = set->param_kind;
	int streams = 1 + ((k & HMM_QUAL_D) != 0) + ((k & HMM_QUAL_D) && (k & HMM_QUAL_A));
	/* _N: the absolute energy, last of the static stream, is left out */
	int noabs = (k & HMM_QUAL_N) && (k & HMM_QUAL_E) ? 1 : 0;
	at[0] = 0;
	if (streams == 1 || (set->dim + noabs) % streams != 0 || (set->dim + noabs) / streams <= noabs) {
		at[1] = set->dim;
		return 1;
	}
	int s = (set->dim + noabs) / streams;
	for (int i = 1; i <= streams; i++)
		at[i] = i * s - noabs;
	return streams;
}

void mllr_stats_init(struct mllr_stats *st, const struct hmm_set *set)
{
	st->ngauss = set->ngauss;
	st->dim = set->dim;
	st->occ = xcalloc(set->ngauss ? set->ngauss : 1, sizeof *st->occ);
	st->sum = xcalloc(set->ngauss ? set->ngauss * (size_t)set->dim : 1, sizeof *st->sum);
	st->frames = 0;
}

void mllr_stats_free(struct mllr_stats *st)
{
	free(st->occ);
	free(st->sum);
	memset(st, 0, sizeof *st);
}

void mllr_stats_add(struct mllr_stats *st, const struct hmm_set *set, int state, const float *x)
{
	const struct hmm_state *s = &set->states[state];
	float stack[64], *l = s->ncomp <= 64 ? stack : xmalloc(sizeof(float) * (size_t)s->ncomp);
	for (int m = 0; m < s->ncomp; m++)
		l[m] = s->logw[m] + hmm_gauss_loglik(set, s->gauss[m], x);
	float tot = hmm_log_sum(l, s->ncomp);
	for (int m = 0; m < s->ncomp && isfinite(tot); m++) {
		double gamma = exp((double)(l[m] - tot));
		if (gamma < MLLR_MIN_GAMMA)
			continue;
		size_t g = (size_t)s->gauss[m];
		st->occ[g] += gamma;
		double *sum = st->sum + g * (size_t)st->dim;
		for (int i = 0; i < st->dim; i++)
			sum[i] += gamma * x[i];
	}
	st->frames += isfinite(tot);
	if (l != stack)
		free(l);
}

/* The states of model m over F frames: Viterbi from its entry to its exit
 * under its own transitions, into path[F] (set->states indices).  False
 * when no path fits the frames. */
static bool segment_states(const struct hmm_set *set, int m, const float *x, long F, int *path)
{
	const struct hmm_model *mo = &set->models[m];
	const float *a = set->trans[mo->trans].logp;
	int n = mo->n, S = n - 2;
	if (S <= 0 || F <= 0)
		return false;
	double *d = xmalloc(sizeof(double) * (size_t)S * 2), *nd = d + S;
	int *bp = xmalloc(sizeof(int) * (size_t)S * (size_t)F);
	for (int s = 0; s < S; s++)
		d[s] = a[s + 1] + (double)hmm_state_loglik(set, mo->state[s], x);
	for (long t = 1; t < F; t++) {
		const float *xt = x + t * set->dim;
		for (int s = 0; s < S; s++) {
			double b = -INFINITY;
			int arg = 0;
			for (int u = 0; u < S; u++) {
				double v = d[u] + a[(u + 1) * n + s + 1];
				if (v > b) { b = v; arg = u; }
			}
			bp[t * S + s] = arg;
			nd[s] = b > -INFINITY ? b + (double)hmm_state_loglik(set, mo->state[s], xt) : -INFINITY;
		}
		memcpy(d, nd, sizeof(double) * (size_t)S);
	}
	int end = -1;
	double b = -INFINITY;
	for (int s = 0; s < S; s++)
		if (d[s] + a[(s + 1) * n + n - 1] > b) {
			b = d[s] + a[(s + 1) * n + n - 1];
			end = s;
		}
	for (long t = F; t-- > 0 && end >= 0;) {
		path[t] = mo->state[end];
		end = bp[t * S + end];
	}
	free(d);
	free(bp);
	return b > -INFINITY;
}

void mllr_stats_add_result(struct mllr_stats *st, const struct hmm_set *set, const float *frames, size_t nframes,
                           const struct align_result *r)
{
	int *path = NULL;
	size_t cap = 0;
	for (size_t i = 0; i < r->count; i++) {
		const struct align_seg *g = &r->segs[i];
		int m = hmm_find(set, g->model[0] ? g->model : g->name);
		if (m < 0 || g->frames <= 0 || g->first < 0 || (size_t)(g->first + g->frames) > nframes)
			continue;
		GROW(path, cap, (size_t)g->frames);
		const float *x = frames + (size_t)g->first * (size_t)set->dim;
		if (!segment_states(set, m, x, g->frames, path))
			continue;
		for (long t = 0; t < g->frames; t++)
			mllr_stats_add(st, set, path[t], x + t * set->dim);
	}
	free(path);
}


/* Solve G w = k (G symmetric positive definite, n x n) by Cholesky, in
 * place; false when G is not positive definite. */
static bool solve_spd(double *G, double *k, int n)
{
	for (int j = 0; j < n; j++) {
		double s = G[j * n + j];
		for (int p = 0; p < j; p++)
			s -= G[j * n + p] * G[j * n + p];
		if (!(s > 1e-12 * fabs(G[j * n + j])) || !(s > 0))
			return false;
		double l = sqrt(s);
		G[j * n + j] = l;
		for (int i = j + 1; i < n; i++) {
			double v = G[i * n + j];
			for (int p = 0; p < j; p++)
				v -= G[i * n + p] * G[j * n + p];
			G[i * n + j] = v / l;
		}
	}
	for (int i = 0; i < n; i++) {        /* L y = k */
		double v = k[i];
		for (int p = 0; p < i; p++)
			v -= G[i * n + p] * k[p];
		k[i] = v / G[i * n + i];
	}
	for (int i = n; i-- > 0;) {          /* Lᵀ w = y */
		double v = k[i];
		for (int p = i + 1; p < n; p++)
			v -= G[p * n + i] * k[p];
		k[i] = v / G[i * n + i];
	}
	return true;
}

/* Row i (feature dimension) of class c's full transform within block
 * [lo, hi): false when its G is singular. */
static bool full_row(const struct hmm_set *set, const struct mllr_stats *st, const struct mllr_transform *xf,
                     const struct mllr_options *opt, int c, int lo, int hi, int i, double *G, double *k)
{
	int n = hi - lo + 1, dim = set->dim;
	memset(G, 0, sizeof(double) * (size_t)n * (size_t)n);
	memset(k, 0, sizeof(double) * (size_t)n);
	double xi[MLLR_MAX_BLOCKS * 64 + 1];
	for (size_t g = 0; g < st->ngauss; g++) {
		if (xf->gclass[g] != c || st->occ[g] <= 0)
			continue;
		double iv = hmm_gauss_ivar(set, (int)g, i), w = st->occ[g] * iv, o = st->sum[g * (size_t)dim + (size_t)i] * iv;
		xi[0] = 1;
		for (int j = lo; j < hi; j++)
			xi[1 + j - lo] = hmm_gauss_mean(set, (int)g, j);
		for (int p = 0; p < n; p++) {
			k[p] += o * xi[p];
			double wp = w * xi[p];
			for (int q = 0; q <= p; q++)
				G[p * n + q] += wp * xi[q];
		}
	}
	for (int p = 0; p < n; p++)
		for (int q = 0; q < p; q++)
			G[q * n + p] = G[p * n + q];
	/* the identity prior: ridge towards [0, e_i], worth opt->prior frames */
	double lambda = opt->prior / xf->occ[c];
	for (int p = 0; p < n; p++) {
		double r = lambda * G[p * n + p];
		G[p * n + p] += r;
		if (p == 1 + i - lo)
			k[p] += r;
	}
	return solve_spd(G, k, n);
}

/* A = the dim x dim identity. */
static void identity(double *A, int dim)
{
	memset(A, 0, sizeof(double) * (size_t)dim * (size_t)dim);
	for (int i = 0; i < dim; i++)
		A[i * dim + i] = 1;
}

/* Class c's bias with A = I (the closed form of mllr.h). */
static void bias_only(const struct hmm_set *set, const struct mllr_stats *st, struct mllr_transform *xf, int c)
{
	int dim = set->dim;
	double *b = xf->b[c];
	for (int i = 0; i < dim; i++) {
		double num = 0, den = 0;
		for (size_t g = 0; g < st->ngauss; g++) {
			if (xf->gclass[g] != c || st->occ[g] <= 0)
				continue;
			double iv = hmm_gauss_ivar(set, (int)g, i);
			num += (st->sum[g * (size_t)dim + (size_t)i] - st->occ[g] * hmm_gauss_mean(set, (int)g, i)) * iv;
			den += st->occ[g] * iv;
		}
		b[i] = den > 0 ? num / den : 0;
	}
}

void mllr_estimate(const struct hmm_set *set, const struct mllr_stats *st, const struct mllr_options *opt,
                   struct mllr_transform *xf)
{
	memset(xf, 0, sizeof *xf);
	int dim = set->dim;
	xf->dim = dim;
	xf->classes = opt->classes >= 2 ? 2 : 1;
	xf->nblocks = mllr_blocks(set, xf->block_at);
	xf->gclass = xcalloc(set->ngauss ? set->ngauss : 1, sizeof *xf->gclass);
	for (size_t m = 0; m < set->nmodels && xf->classes == 2; m++) {
		if (!align_silence_name(set->models[m].name))
			continue;
		for (int s = 0; s < set->models[m].n - 2; s++) {
			const struct hmm_state *hs = &set->states[set->models[m].state[s]];
			for (int c = 0; c < hs->ncomp; c++)
				xf->gclass[hs->gauss[c]] = 1;
		}
	}
	for (size_t g = 0; g < st->ngauss; g++)
		xf->occ[xf->gclass[g]] += st->occ[g];
	int maxn = 0;
	for (int k = 0; k < xf->nblocks; k++)
		if (xf->block_at[k + 1] - xf->block_at[k] + 1 > maxn)
			maxn = xf->block_at[k + 1] - xf->block_at[k] + 1;
	double *G = xmalloc(sizeof(double) * (size_t)maxn * (size_t)maxn), *kv = xmalloc(sizeof(double) * (size_t)maxn);
	for (int c = 0; c < xf->classes; c++) {
		double *A = xf->A[c] = xcalloc((size_t)dim * (size_t)dim, sizeof(double));
		xf->b[c] = xcalloc((size_t)dim, sizeof(double));
		identity(A, dim);
		xf->kind[c] = '-';
		if (xf->occ[c] < opt->min_bias || xf->occ[c] <= 0)
			continue;
		bool full = xf->occ[c] >= opt->min_full && maxn - 1 <= MLLR_MAX_BLOCKS * 64;
		for (int k = 0; k < xf->nblocks && full; k++) {
			int lo = xf->block_at[k], hi = xf->block_at[k + 1];
			for (int i = lo; i < hi && full; i++) {
				full = full_row(set, st, xf, opt, c, lo, hi, i, G, kv);
				xf->b[c][i] = kv[0];
				for (int j = lo; j < hi; j++)
					A[i * dim + j] = kv[1 + j - lo];
			}
		}
		if (full) {
			xf->kind[c] = 'f';
			continue;
		}
		/* too few frames, or a singular block: a bias alone */
		identity(A, dim);
		bias_only(set, st, xf, c);
		xf->kind[c] = 'b';
	}
	free(G);
	free(kv);
}

void mllr_transform_free(struct mllr_transform *xf)
{
	for (int c = 0; c < MLLR_MAX_CLASSES; c++) {
		free(xf->A[c]);
		free(xf->b[c]);
	}
	free(xf->gclass);
	memset(xf, 0, sizeof *xf);
}

void mllr_apply(const struct hmm_set *set, const struct mllr_transform *xf, struct hmm_set *out)
{
	*out = *set;
	size_t d = (size_t)set->dim, n = set->gauss_cap * d;
	out->bmean = xmalloc(sizeof(float) * (n ? n : 1));
	memcpy(out->bmean, set->bmean, sizeof(float) * n);
	double mu[MLLR_MAX_BLOCKS * 64];
	for (size_t g = 0; g < set->ngauss && d <= sizeof mu / sizeof mu[0]; g++) {
		int c = xf->gclass[g];
		if (xf->kind[c] == '-')
			continue;
		const double *A = xf->A[c], *b = xf->b[c];
		for (size_t i = 0; i < d; i++)
			mu[i] = hmm_gauss_mean(set, (int)g, (int)i);
		for (int k = 0; k < xf->nblocks; k++)
			for (int i = xf->block_at[k]; i < xf->block_at[k + 1]; i++) {
				double v = b[i];
				for (int j = xf->block_at[k]; j < xf->block_at[k + 1]; j++)
					v += A[(size_t)i * d + (size_t)j] * mu[j];
				hmm_gauss_set_mean(out, (int)g, i, (float)v);
			}
	}
}

void mllr_model_free(struct hmm_set *adapted)
{
	free(adapted->bmean);
	memset(adapted, 0, sizeof *adapted);
}

bool mllr_adapt(const struct hmm_set *set, const struct hmm_set *post, const float *frames, size_t nframes,
                const struct align_result *r, const struct mllr_options *opt, struct hmm_set *out,
                struct mllr_transform *xf)
{
	struct mllr_stats st;
	mllr_stats_init(&st, set);
	mllr_stats_add_result(&st, post, frames, nframes, r);
	mllr_estimate(set, &st, opt, xf);
	mllr_stats_free(&st);
	bool any = false;
	for (int c = 0; c < xf->classes; c++)
		any |= xf->kind[c] != '-';
	if (any)
		mllr_apply(set, xf, out);
	return any;
}
