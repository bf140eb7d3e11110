/* pfdenoise.h - non-stationary noise suppression by particle filter
 * (after Fujimoto & Nakamura 2006; paper §3, doc/design.md "iface-denoise").
 *
 * Every 10 ms frame the noise log-mel spectrum n_t (24 bands) is tracked by
 * particles.  Each particle carries a noise vector n and its Polyak average
 * nbar; it moves by a random walk from the average (n_t = nbar_{t-1} + v_t),
 * is weighted by p(y_t | n_t), the likelihood of the observed log-mel
 * spectrum under the clean-speech GMM combined with n_t by log-add
 * y = x + log(1 + e^(n - x)) linearised per component (first-order VTS),
 * and then refined by one EM (extended-Kalman) step toward the noise that
 * explains y_t; nbar follows n by exponential Polyak averaging.  Systematic
 * resampling when the effective sample size falls under half the particles.
 * The filter sweeps forward over the frames, then on backward from the end;
 * per frame and band the sweep with the larger noise estimate is taken (a
 * lagging sweep underestimates the noise).
 * The MMSE clean log-mel estimate x^ and noise estimate n^ give a Wiener gain
 * e^x^ / (e^x^ + e^n^) per band, raised to the largest of the next two
 * frames' (the look-ahead), floored (shallow near speech, deep in long
 * noise-only stretches), optionally mixed with 1 near speech (raw_mix,
 * --mix: a share of the input passed unsuppressed), spread onto the FFT
 * bins, applied to the STFT and overlap-added.  man/iface-denoise.1 writes the model out in full.
 */
#ifndef IFACE_PFDENOISE_H
#define IFACE_PFDENOISE_H

#include <stddef.h>

#include "audio/audio.h"
#include "denoise/gmm.h"
#include "denoise/pfestimates.h"

/* The front end shared by the denoiser and the GMM trainer: 16 kHz audio,
 * 30 ms periodic-Hann frames every 10 ms, 512-point FFT, 24 HTK mel bands
 * over 0-8 kHz, natural log of band power (floored at PF_LOG_FLOOR). */
enum { PF_RATE = 16000, PF_FRAME = 480, PF_HOP = 160, PF_NFFT = 512, PF_BANDS = 24 };
#define PF_LOG_FLOOR (-20.0)
enum { PF_KNOWN_SPAN = 5 };

struct pf_options {
	int particles;        /* default 32 */
	double walk_sd;       /* random-walk standard deviation per band (nat), 0.5 */
	double polyak;        /* Polyak averaging rate beta in (0,1], 0.3 */
	double anchor;        /* pull rho toward the minimum-statistics floor, 0.2 */
	double floor_db;      /* lowest gain (dB) in stretches of noise only, -25 */
	double speech_floor_db; /* lowest gain (dB) within 1.5 s of speech, -16 */
	int lookahead;        /* per band the largest gain of the frame and the next N, 2 */
	double raw_mix;       /* near speech, this fraction of the input passed unsuppressed, 0 */
	int smooth;           /* 1: forward and backward sweeps (default); 0: forward only */
	unsigned long seed;   /* random-number seed, 1 */
	int known_span;       /* known noise: averaged over +-known_span frames, PF_KNOWN_SPAN */
};

void pf_default_options(struct pf_options *o);
/* Log-mel features of x (count samples at PF_RATE): *nframes vectors of
 * PF_BANDS values, malloc'd.  Frame t is the STFT frame t of stft.h. */
float *pf_logmel(const float *x, size_t count, size_t *nframes);
/* The log-mel features of x averaged in power over +-span frames: with
 * PF_KNOWN_SPAN (+-50 ms) the known noise's estimate (pf_denoise_known_noise),
 * also the reference when the tracking is measured. */
float *pf_logmel_smoothed(const float *x, size_t count, int span, size_t *nframes);
/* Denoise x (count samples at PF_RATE) in place with the clean-speech
 * prior g (dimension PF_BANDS); est, when not NULL, receives the estimates
 * (free them with pf_estimates_free). */
void pf_denoise(float *x, size_t count, const struct gmm *g, const struct pf_options *o,
                struct pf_estimates *est);
/* The same for a take read block by block (twice: the estimates, then the
 * synthesis), the output written into out as it is made: memory for the
 * per-frame estimates only (about 300 bytes a frame, 110 MB an hour), not
 * for the samples.  The same output as pf_denoise to the bit. */
void pf_denoise_stream(struct audio_stream *in, struct audio_writer *out, const struct gmm *g,
                       const struct pf_options *o, struct pf_estimates *est);
/* The same with the noise known instead of tracked (a ceiling, for
 * measuring the prior): noise holds count samples of the noise alone in x
 * (x minus the clean speech); its log band powers averaged over
 * +-o->known_span frames (default +-50 ms) are the noise estimate, and the clean estimate is the prior's given them.
 * The gain, look-ahead and floor are pf_denoise's. */
void pf_denoise_known_noise(float *x, const float *noise, size_t count, const struct gmm *g,
                            const struct pf_options *o, struct pf_estimates *est);

#endif
