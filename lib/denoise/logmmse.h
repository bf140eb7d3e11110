/* logmmse.h - the baseline denoiser: Ephraim & Malah's log-spectral
 * amplitude MMSE estimator (1985) with the decision-directed a priori SNR
 * (alpha = 0.98) and Martin's minimum-statistics noise tracking (smoothed
 * periodogram, minimum over about 1.5 s kept in 8 sub-windows, bias
 * compensation), on the same STFT as the particle filter (stft.h: 30 ms
 * frames every 10 ms, overlap-add, no delay).
 */
#ifndef IFACE_LOGMMSE_H
#define IFACE_LOGMMSE_H

#include <stddef.h>

struct logmmse_options {
	double floor_db;   /* lowest gain (dB, negative), -25 */
};

void logmmse_default_options(struct logmmse_options *o);
/* Denoise x (count samples at 16 kHz) in place. */
void logmmse_denoise(float *x, size_t count, const struct logmmse_options *o);
/* The exponential integral E1(x) for x > 0 (used by the gain; exposed for
 * the unit tests). */
double expint_e1(double x);

#endif
