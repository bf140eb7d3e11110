/* mfcc.h - the HTK-compatible MFCC front end, computed exactly as Julius'
 * libsent/src/wav2mfcc does for a whole utterance (Wav2MFCC): frames of
 * `window` samples every `shift` samples (frame t covers samples
 * [t*shift, t*shift + window)), optional zero-mean, log energy (of the raw
 * frame with raw_energy, else of the windowed one), pre-emphasis
 * x[i] -= k x[i-1] (x[0] *= 1-k), Hamming window 0.54 - 0.46 cos(2 pi i/(N-1)),
 * FFT to the next power of two, magnitude (or power) spectrum, HTK's mel
 * filterbank (melbank.h, optionally VTLN-warped), log with floor 1.0, DCT
 * c_i = sqrt(2/M) sum_j m_j cos(pi i (j - 0.5)/M), lifter
 * 1 + L/2 sin(pi i / L), then energy (or c0) appended, energy normalisation
 * (_E with enormal), deltas and accelerations by the regression formula
 * with the end frames replicated, absolute energy removed (_N), and
 * cepstral mean normalisation of the static cepstra over the utterance (_Z).
 * Samples are on the 16-bit scale (Julius reads SP16).
 */
#ifndef IFACE_MFCC_H
#define IFACE_MFCC_H

#include <stdbool.h>
#include <stddef.h>

#include "asr/hmm.h"
#include "audio/audio.h"

struct mfcc_config {
	unsigned kind;          /* HTK parameter kind to produce */
	int rate, window, shift;
	double preemph;
	int nchan, nceps, lifter;
	int delta_window, accel_window;
	double lo_hz, hi_hz;    /* < 0 / <= 0: no cut-off */
	bool raw_energy, enormal, zero_mean, use_power;
	double sil_floor, escale;
	double warp;            /* VTLN factor, 1 = none */
	double warp_lower, warp_upper;  /* cut-offs of the piecewise-linear warp, Hz */
	/* A model with a front end of its own (hmm_hooks.features: CMU
	 * Sphinx): mfcc_compute hands the samples to it; rate, window and
	 * shift still describe its frames for the energy and the times. */
	const struct hmm_set *own;
};

/* Julius' defaults (16 kHz, 25 ms window, 10 ms shift, pre-emphasis 0.97,
 * 24 channels, 12 cepstra, lifter 22, delta/accel window 2, no raw energy,
 * no energy normalisation) for the model's kind, overridden by the
 * analysis settings the model embeds.  Dies (exit 2) when the front end
 * cannot produce the model's kind or vector size. */
void mfcc_config_for_model(struct mfcc_config *cfg, const struct hmm_set *set);

struct mfcc_features {
	int dim;
	size_t nframes;
	float *data;            /* nframes * dim */
};

/* Features of n samples (at cfg->rate, on the 16-bit scale).  Fewer
 * samples than one window give no frames. */
void mfcc_compute(const struct mfcc_config *cfg, const float *samples, size_t n, struct mfcc_features *out);
/* The same for nw warp factors at once (cfg->warp ignored): out[w] gets
 * warps[w]'s features.  The spectrum of each frame is computed once and
 * only the filterbank differs, so four warps cost little more than one. */
void mfcc_compute_warps(const struct mfcc_config *cfg, const double *warps, int nw, const float *samples, size_t n,
                        struct mfcc_features *out);
/* The same and mfcc_frame_energy at once for a take read block by block,
 * its samples multiplied by scale (32768: Julius' 16-bit scale), in memory
 * for the features and not the samples: *energy gets the frames' log
 * energies (malloc'd, as many as the features have frames), *nsamples
 * the take's length.  Not for a model with a front end of its own
 * (cfg->own: it needs the samples whole). */
void mfcc_compute_stream(const struct mfcc_config *cfg, const double *warps, int nw, struct audio_stream *in,
                         float scale, struct mfcc_features *out, float **energy, size_t *nsamples);
/* Half the log-determinant of the features' covariance over their frames:
 * the log of the volume they spread over.  For features y = A x of the
 * same signal under two front ends that differ by a linear map A (VTLN
 * warps, to first order), the difference of two such volumes is
 * log |det A|, the log-Jacobian that makes their likelihoods comparable.
 * NAN with fewer frames than dimensions or a singular covariance. */
double mfcc_log_volume(const struct mfcc_features *f);
/* Vector size cfg produces. */
int mfcc_dim(const struct mfcc_config *cfg);
/* Log energy of every frame (raw frame, before pre-emphasis), for
 * energy-guided decisions; out has as many frames as mfcc_compute gives. */
void mfcc_frame_energy(const struct mfcc_config *cfg, const float *samples, size_t n, float *out);
void mfcc_features_free(struct mfcc_features *f);

#endif
