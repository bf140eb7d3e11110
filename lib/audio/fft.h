/* fft.h - the real FFT of the MFCC front end, through KissFFT (Debian
 * libkissfft-dev).  FFTW (used by the denoiser and the Sphinx front end,
 * which run long enough not to notice) spends ~3 ms of CPU on the first
 * plan of each process, registering its solvers: more than aligning a
 * short line takes.  KissFFT's kiss_fftr plans in microseconds and is
 * fast enough for 100 frames a second.  One plan per thread.
 */
#ifndef IFACE_FFT_H
#define IFACE_FFT_H

struct rfft {
	int n;               /* real samples */
	void *cfg;           /* kiss_fftr_cfg */
};

/* n even, >= 4. */
void rfft_init(struct rfft *f, int n);
void rfft_free(struct rfft *f);
/* The spectrum of x (n samples): out[k] = (re, im) of bin k = 0..n/2,
 * sum_t x[t] exp(-2 pi i k t / n) (unnormalised, as FFTW's r2c). */
void rfft_forward(const struct rfft *f, const float *x, float (*out)[2]);

#endif
