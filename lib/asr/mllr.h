/* mllr.h - per-utterance acoustic adaptation of a Gaussian-mixture HMM set by
 * maximum-likelihood linear regression of the means (MLLR, Leggetter &
 * Woodland 1995): a first decoding (forced alignment or free mode) gives a
 * segmentation, the utterance's own frames re-estimate the model's means as
 *
 *     mu' = A mu + b          (per regression class, A block-diagonal)
 *
 * and the second decoding runs with the adapted copy.  The model the
 * decoders share is never written: mllr_apply makes a copy whose only own
 * array is the means (bmean); the rest points into the original.
 *
 * Statistics.  Each segment of the first pass names its HMM (logical name);
 * a Viterbi pass inside the segment (entry to exit of that HMM, its own
 * transitions) gives the state of every frame: the same states as the
 * forced alignment's own path, and a state path for free mode, whose
 * results hold phone segments only.  In the state s aligned to frame t,
 * component m of s's mixture has the posterior
 *     gamma_m(t) = w_m N(o_t; m) / sum_k w_k N(o_t; k),
 * gathered per Gaussian g (tied-mixture states share them):
 *     occ_g = sum_t gamma_g(t),  sum_g = sum_t gamma_g(t) o_t.
 *
 * Estimation.  With diagonal covariances the rows of W = [b A] decouple
 * (Leggetter & Woodland's closed form): for feature dimension i of a block
 * of n dimensions starting at o, with xi_g = [1, mu_g,o .. mu_g,o+n-1],
 *     G_i = sum_g occ_g / var_g,i  xi_g xi_gᵀ     ((n+1) x (n+1))
 *     k_i = sum_g sum_g,i / var_g,i  xi_g
 *     w_i = G_i⁻¹ k_i,       mu'_g,i = w_i · xi_g,
 * the sums over the Gaussians of the class.  Blocks follow the model's
 * parameter kind: static, delta and acceleration streams (Julius'
 * MFCC_E_N_D_Z: 12 cepstra | 12 delta cepstra + delta energy, the absolute
 * energy removed), a transform within each stream and none across them.
 *
 * Regularisation.  A few seconds of speech is 200-1000 frames against
 * n(n+1) parameters a block (156 and 182 for Julius' blocks, 338 a class),
 * so the rows are shrunk towards the identity by a prior worth `prior`
 * frames, MAP style (ridge regression towards [0, e_i]):
 *     G_i += (prior / occ) diag(G_i),   k_i += (prior / occ) diag(G_i) [0, e_i]
 * (occ = the class's frames; each coefficient is pulled towards identity
 * by its own curvature, so the prior is in frames, whatever the scale of
 * the features).  A class with fewer than `min_full` frames gets a bias
 * alone (A = I: b_i = sum_g (sum_g,i - occ_g mu_g,i) / var_g,i /
 * sum_g occ_g / var_g,i), one with fewer than `min_bias` nothing.
 * Regression classes: one (all Gaussians) or two (the Gaussians of the
 * silence and pause HMMs, silB, silE, sp, sil, SIL, apart from those of
 * speech: the noise that fills the pauses is not the speech's).
 * Chosen on bench-denoise's Table stretch of the noise at 0 dB (vowel
 * onsets correct, adult/child, raw/denoised; unadapted 73.7 84.8 77.9
 * 82.1): two classes, prior 100, full from 100 frames: 77.3 86.9 79.1
 * 85.1.  Prior 30 or 300, one class, two iterations, three classes
 * (vowels apart) and a per-dimension variance scale after the means all
 * came within a point or two of it, either way; a bias alone for every
 * class lost on raw noisy speech (71.9 adult).  The held-out stretches
 * confirmed it (man/iface-align.1, "Adaptation").
 * Models without Gaussians (hooks, the CMU Sphinx reader) cannot be
 * adapted: mllr_supported says so.
 */
#ifndef IFACE_MLLR_H
#define IFACE_MLLR_H

#include <stdbool.h>
#include <stddef.h>

#include "asr/align.h"
#include "asr/hmm.h"

#define MLLR_MAX_BLOCKS 4
#define MLLR_MAX_CLASSES 2

struct mllr_options {
	int classes;        /* 1: global, 2: speech and silence (default) */
	double prior;       /* frames' worth of identity prior (default MLLR_DEFAULT_PRIOR) */
	double min_full;    /* fewest frames of a class for a full block transform */
	double min_bias;    /* fewest frames of a class for a bias */
	int iterations;     /* adaptation-decoding rounds (default 1) */
};

#define MLLR_DEFAULT_PRIOR 100.0
#define MLLR_DEFAULT_MIN_FULL 100.0
#define MLLR_DEFAULT_MIN_BIAS 10.0

void mllr_options_default(struct mllr_options *opt);

/* False for a set whose likelihoods come from hooks (no Gaussians). */
bool mllr_supported(const struct hmm_set *set);

/* The streams of set's feature vector as blocks [at[k], at[k+1]); returns
 * their count (one block of all dimensions when the kind does not say). */
int mllr_blocks(const struct hmm_set *set, int at[MLLR_MAX_BLOCKS + 1]);

/* Per-Gaussian occupation statistics of one utterance. */
struct mllr_stats {
	size_t ngauss;
	int dim;
	double *occ;        /* ngauss */
	double *sum;        /* ngauss * dim */
	double frames;      /* frames accumulated */
};

void mllr_stats_init(struct mllr_stats *st, const struct hmm_set *set);
void mllr_stats_free(struct mllr_stats *st);
/* Add frame x aligned to state (posteriors under set's mixture). */
void mllr_stats_add(struct mllr_stats *st, const struct hmm_set *set, int state, const float *x);
/* Add the frames of a decoding's segments (the state of each frame by
 * Viterbi within the segment's HMM); segments whose HMM set does not
 * know are skipped. */
void mllr_stats_add_result(struct mllr_stats *st, const struct hmm_set *set, const float *frames, size_t nframes,
                           const struct align_result *r);

/* A transform per class: mean' = A mean + b, A block-diagonal (stored
 * full, dim x dim, row-major). */
struct mllr_transform {
	int dim, classes;
	int nblocks, block_at[MLLR_MAX_BLOCKS + 1];
	int *gclass;                          /* per gaussian of the set: its class */
	double occ[MLLR_MAX_CLASSES];         /* frames of each class */
	char kind[MLLR_MAX_CLASSES];          /* 'f' full, 'b' bias, '-' identity */
	double *A[MLLR_MAX_CLASSES];
	double *b[MLLR_MAX_CLASSES];
};

/* Estimate from st, the statistics gathered against (a copy of) set,
 * whose means and variances are the ones the transform applies to. */
void mllr_estimate(const struct hmm_set *set, const struct mllr_stats *st, const struct mllr_options *opt,
                   struct mllr_transform *xf);
void mllr_transform_free(struct mllr_transform *xf);
/* out = set with the means transformed (out's means its own; everything
 * else shared with set: free it with mllr_model_free, never hmm_free). */
void mllr_apply(const struct hmm_set *set, const struct mllr_transform *xf, struct hmm_set *out);
void mllr_model_free(struct hmm_set *adapted);

/* The whole step: statistics of r's segmentation of frames under model
 * `post` (the posteriors; set itself or an adapted copy), a transform of
 * set's means, the adapted copy in *out.  Returns false (out untouched)
 * when no class had frames enough. */
bool mllr_adapt(const struct hmm_set *set, const struct hmm_set *post, const float *frames, size_t nframes,
                const struct align_result *r, const struct mllr_options *opt, struct hmm_set *out,
                struct mllr_transform *xf);

#endif
