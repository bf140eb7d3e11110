/* gmm.c - diagonal-covariance GMM training, scoring and file I/O (gmm.h). */
#include "denoise/gmm.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/textin.h"

static void gmm_alloc(struct gmm *g, int k, int dim)
{
	memset(g, 0, sizeof *g);
	g->k = k;
	g->dim = dim;
	g->weight = xcalloc((size_t)k, sizeof(double));
	g->mean = xcalloc((size_t)k * (size_t)dim, sizeof(double));
	g->var = xcalloc((size_t)k * (size_t)dim, sizeof(double));
	g->lconst = xcalloc((size_t)k, sizeof(double));
}

void gmm_update_consts(struct gmm *g)
{
	for (int j = 0; j < g->k; j++) {
		double s = log(g->weight[j]);
		for (int d = 0; d < g->dim; d++)
			s -= 0.5 * log(2 * M_PI * g->var[j * g->dim + d]);
		g->lconst[j] = s;
	}
}

double log_sum_exp(const double *v, int n)
{
	double m = -INFINITY;
	for (int i = 0; i < n; i++)
		if (v[i] > m)
			m = v[i];
	if (!isfinite(m))
		return m;
	double s = 0;
	for (int i = 0; i < n; i++)
		s += exp(v[i] - m);
	return m + log(s);
}

double gmm_loglik(const struct gmm *g, const float *x, double *post)
{
	double stackbuf[256], *l = g->k <= 256 ? stackbuf : xmalloc(sizeof(double) * (size_t)g->k);
	for (int j = 0; j < g->k; j++) {
		const double *m = g->mean + j * g->dim, *v = g->var + j * g->dim;
		double q = 0;
		for (int d = 0; d < g->dim; d++) {
			double e = x[d] - m[d];
			q += e * e / v[d];
		}
		l[j] = g->lconst[j] - 0.5 * q;
	}
	double total = log_sum_exp(l, g->k);
	if (post)
		for (int j = 0; j < g->k; j++)
			post[j] = exp(l[j] - total);
	if (l != stackbuf)
		free(l);
	return total;
}

double gmm_avg_loglik(const struct gmm *g, const float *data, size_t n)
{
	double s = 0;
	for (size_t i = 0; i < n; i++)
		s += gmm_loglik(g, data + i * (size_t)g->dim, NULL);
	return n ? s / (double)n : 0;
}

/* A tiny deterministic generator (64-bit LCG, top bits) for the seeding. */
static double uniform(unsigned long long *state)
{
	*state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
	return (double)(*state >> 11) / 9007199254740992.0;
}

static double sqdist(const float *a, const double *b, int dim)
{
	double s = 0;
	for (int d = 0; d < dim; d++)
		s += (a[d] - b[d]) * (a[d] - b[d]);
	return s;
}

void gmm_data_moments(const float *data, size_t n, int dim, double *mean, double *var)
{
	for (int d = 0; d < dim; d++)
		mean[d] = var[d] = 0;
	for (size_t i = 0; i < n; i++)
		for (int d = 0; d < dim; d++)
			mean[d] += data[i * (size_t)dim + d] / (double)n;
	for (size_t i = 0; i < n; i++)
		for (int d = 0; d < dim; d++) {
			double e = data[i * (size_t)dim + d] - mean[d];
			var[d] += e * e / (double)n;
		}
}

void gmm_train(struct gmm *g, const float *data, size_t n, int dim, int k,
               int iters, double var_floor, unsigned long seed)
{
	if (n < (size_t)k)
		die("gmm: %zu training vectors are too few for %d components", n, k);
	gmm_alloc(g, k, dim);
	unsigned long long rng = seed * 2654435761ULL + 1;
	/* seeding: k-means++ (each new centre drawn with probability ~ D^2) */
	double *best = xmalloc(sizeof(double) * n);
	size_t first = (size_t)(uniform(&rng) * (double)n) % n;
	for (int d = 0; d < dim; d++)
		g->mean[d] = data[first * (size_t)dim + d];
	for (size_t i = 0; i < n; i++)
		best[i] = sqdist(data + i * (size_t)dim, g->mean, dim);
	for (int j = 1; j < k; j++) {
		double total = 0;
		for (size_t i = 0; i < n; i++)
			total += best[i];
		double r = uniform(&rng) * total;
		size_t pick = n - 1;
		for (size_t i = 0; i < n; i++) {
			r -= best[i];
			if (r <= 0) { pick = i; break; }
		}
		double *m = g->mean + j * dim;
		for (int d = 0; d < dim; d++)
			m[d] = data[pick * (size_t)dim + d];
		for (size_t i = 0; i < n; i++) {
			double q = sqdist(data + i * (size_t)dim, m, dim);
			if (q < best[i])
				best[i] = q;
		}
	}
	free(best);
	/* global variance as the start for every component */
	double *gmean = xcalloc((size_t)dim, sizeof(double)), *gvar = xcalloc((size_t)dim, sizeof(double));
	gmm_data_moments(data, n, dim, gmean, gvar);
	for (int j = 0; j < k; j++) {
		g->weight[j] = 1.0 / k;
		for (int d = 0; d < dim; d++)
			g->var[j * dim + d] = fmax(gvar[d] / k, var_floor);
	}
	/* EM */
	double *post = xmalloc(sizeof(double) * (size_t)k);
	double *acc0 = xmalloc(sizeof(double) * (size_t)k);
	double *acc1 = xmalloc(sizeof(double) * (size_t)k * (size_t)dim);
	double *acc2 = xmalloc(sizeof(double) * (size_t)k * (size_t)dim);
	for (int it = 0; it < iters; it++) {
		gmm_update_consts(g);
		memset(acc0, 0, sizeof(double) * (size_t)k);
		memset(acc1, 0, sizeof(double) * (size_t)k * (size_t)dim);
		memset(acc2, 0, sizeof(double) * (size_t)k * (size_t)dim);
		for (size_t i = 0; i < n; i++) {
			const float *x = data + i * (size_t)dim;
			gmm_loglik(g, x, post);
			for (int j = 0; j < k; j++) {
				if (post[j] < 1e-8)
					continue;
				acc0[j] += post[j];
				for (int d = 0; d < dim; d++) {
					acc1[j * dim + d] += post[j] * x[d];
					acc2[j * dim + d] += post[j] * x[d] * x[d];
				}
			}
		}
		for (int j = 0; j < k; j++) {
			if (acc0[j] < 1e-3) {
				/* an empty component: keep it, with a tiny weight */
				g->weight[j] = 1e-6;
				continue;
			}
			g->weight[j] = acc0[j] / (double)n;
			for (int d = 0; d < dim; d++) {
				double m = acc1[j * dim + d] / acc0[j];
				g->mean[j * dim + d] = m;
				g->var[j * dim + d] = fmax(acc2[j * dim + d] / acc0[j] - m * m, var_floor);
			}
		}
		double wsum = 0;
		for (int j = 0; j < k; j++)
			wsum += g->weight[j];
		for (int j = 0; j < k; j++)
			g->weight[j] /= wsum;
	}
	gmm_update_consts(g);
	free(post);
	free(acc0);
	free(acc1);
	free(acc2);
	free(gmean);
	free(gvar);
}

void gmm_add_meta(struct gmm *g, const char *line)
{
	g->meta = xrealloc(g->meta, sizeof(char *) * (g->meta_count + 1));
	g->meta[g->meta_count++] = xstrdup(line);
}

void gmm_write(const struct gmm *g, FILE *f)
{
	fprintf(f, "# iface-gmm 1\n");
	for (size_t i = 0; i < g->meta_count; i++)
		fprintf(f, "# %s\n", g->meta[i]);
	fprintf(f, "gmm %d %d\n", g->k, g->dim);
	for (int j = 0; j < g->k; j++) {
		fprintf(f, "weight %.8f\nmean", g->weight[j]);
		for (int d = 0; d < g->dim; d++)
			fprintf(f, " %.5f", g->mean[j * g->dim + d]);
		fprintf(f, "\nvar");
		for (int d = 0; d < g->dim; d++)
			fprintf(f, " %.6f", g->var[j * g->dim + d]);
		fprintf(f, "\n");
	}
}

/* The next non-comment line, split into fields; dies at the end of input. */
static int next_fields(struct textin *in, char **fields, int max, const char *what)
{
	char *line;
	while ((line = textin_next(in))) {
		if (line[0] == '#' || is_blank(line))
			continue;
		return split_fields(line, fields, max);
	}
	die_input(in->name, in->line, "unexpected end of file: expected %s", what);
}

static double field_number(struct textin *in, const char *tok, const char *what)
{
	double v;
	if (!parse_double(tok, &v))
		die_input(in->name, in->line, "%s: '%s' is not a number", what, tok);
	return v;
}

void gmm_read(struct gmm *g, const char *path)
{
	struct textin in;
	textin_open(&in, path);
	char *line = textin_next(&in);
	if (!line || strcmp(trim(line), "# iface-gmm 1"))
		die_input(in.name, in.line > 0 ? in.line : 1, "not an iface-gmm 1 file (first line must be '# iface-gmm 1')");
	enum { MAXF = 1024 };
	char **f = xmalloc(sizeof(char *) * (MAXF + 1));
	int nf = next_fields(&in, f, MAXF, "'gmm K DIM'");
	long k, dim;
	if (nf != 3 || strcmp(f[0], "gmm") || !parse_long(f[1], &k) || !parse_long(f[2], &dim) ||
	    k < 1 || k > 4096 || dim < 1 || dim > MAXF - 1)
		die_input(in.name, in.line, "expected 'gmm K DIM' (1 <= K <= 4096, 1 <= DIM < %d)", MAXF);
	gmm_alloc(g, (int)k, (int)dim);
	double wsum = 0;
	for (int j = 0; j < k; j++) {
		nf = next_fields(&in, f, MAXF, "'weight W'");
		if (nf != 2 || strcmp(f[0], "weight"))
			die_input(in.name, in.line, "component %d: expected 'weight W'", j + 1);
		g->weight[j] = field_number(&in, f[1], "weight");
		if (!(g->weight[j] > 0))
			die_input(in.name, in.line, "component %d: weight must be positive", j + 1);
		wsum += g->weight[j];
		static const char *const names[2] = { "mean", "var" };
		for (int r = 0; r < 2; r++) {
			nf = next_fields(&in, f, MAXF, names[r]);
			if (nf != dim + 1 || strcmp(f[0], names[r]))
				die_input(in.name, in.line, "component %d: expected '%s' and %ld numbers", j + 1, names[r], dim);
			double *dst = (r ? g->var : g->mean) + j * dim;
			for (int d = 0; d < dim; d++) {
				dst[d] = field_number(&in, f[d + 1], names[r]);
				if (r && !(dst[d] > 0))
					die_input(in.name, in.line, "component %d: variances must be positive", j + 1);
			}
		}
	}
	if (fabs(wsum - 1) > 1e-4)
		die_input(in.name, in.line, "the weights sum to %.6f, not 1", wsum);
	while ((line = textin_next(&in)))
		if (line[0] != '#' && !is_blank(line))
			die_input(in.name, in.line, "unexpected text after the last component");
	free(f);
	textin_close(&in);
	gmm_update_consts(g);
}

void gmm_free(struct gmm *g)
{
	for (size_t i = 0; i < g->meta_count; i++)
		free(g->meta[i]);
	free(g->meta);
	free(g->weight);
	free(g->mean);
	free(g->var);
	free(g->lconst);
	memset(g, 0, sizeof *g);
}
