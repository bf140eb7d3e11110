/* gmm.h - Gaussian mixture models with diagonal covariances: EM training
 * (deterministic: k-means++-like seeding from a given seed, then EM with a
 * variance floor) and a small documented text file format.
 *
 * File format ("# iface-gmm 1"), UTF-8 text, '#' lines are comments (the
 * first line must be the header; "# key=value" lines are provenance):
 *     # iface-gmm 1
 *     # feature=logmel24 rate=16000 ...
 *     gmm K DIM
 *     then K blocks of three lines:
 *     weight W
 *     mean M_1 ... M_DIM
 *     var V_1 ... V_DIM
 * Weights are positive and sum to 1 (within 1e-4), variances are positive.
 */
#ifndef IFACE_GMM_H
#define IFACE_GMM_H

#include <stddef.h>
#include <stdio.h>

struct gmm {
	int k, dim;
	double *weight;   /* k */
	double *mean;     /* k x dim */
	double *var;      /* k x dim */
	double *lconst;   /* k: log weight - 0.5 sum log(2 pi var) */
	char **meta;      /* provenance lines, without "# " */
	size_t meta_count;
};

/* Train a k-component GMM on n vectors of dim values (data[i * dim + d])
 * with iters EM iterations; var_floor is the smallest variance allowed. */
void gmm_train(struct gmm *g, const float *data, size_t n, int dim, int k,
               int iters, double var_floor, unsigned long seed);
/* The mean and (biased) variance of each of the dim values over n vectors,
 * into mean[dim] and var[dim]: the global statistics a GMM starts from. */
void gmm_data_moments(const float *data, size_t n, int dim, double *mean, double *var);
/* Average log-likelihood per vector of data under g. */
double gmm_avg_loglik(const struct gmm *g, const float *data, size_t n);
/* log p(x) under g; post (k values, may be NULL) receives the posteriors. */
double gmm_loglik(const struct gmm *g, const float *x, double *post);
void gmm_read(struct gmm *g, const char *path);
/* Write g to f; meta lines go out as "# line". */
void gmm_write(const struct gmm *g, FILE *f);
void gmm_add_meta(struct gmm *g, const char *line);
void gmm_update_consts(struct gmm *g);
void gmm_free(struct gmm *g);
/* log(sum exp(v[i])) over n values, without overflow. */
double log_sum_exp(const double *v, int n);

#endif
