/* fft.h - the real FFT of the MFCC front end: a power-of-two size, planned
 * once in microseconds (FFTW's planner costs 3.4 ms the first time in a
 * process, more than aligning a short line takes), computed as a complex
 * FFT of half the size (iterative radix 2, split real and imaginary
 * arrays, four butterflies at a time) and the usual split into the real
 * signal's spectrum.  Single precision; relative error about 1e-7 of the
 * spectrum's peak, like FFTW's.  One plan per thread (it holds work
 * arrays).
 */
#ifndef IFACE_FFT_H
#define IFACE_FFT_H

struct rfft {
	int n, m;            /* n real samples, m = n/2 complex points */
	int *rev;            /* bit reversal of 0..m-1 */
	float *twr, *twi;    /* stage twiddles: stage of half-size h at [h, 2h) */
	float *pr, *pi;      /* split twiddles exp(-2 pi i k / n), k = 0..m */
	float *re, *im;      /* work, m each */
};

/* n a power of two, >= 4. */
void rfft_init(struct rfft *f, int n);
void rfft_free(struct rfft *f);
/* The spectrum of x (n samples): out[k] = (re, im) of bin k = 0..n/2,
 * sum_t x[t] exp(-2 pi i k t / n) (FFTW's r2c, unnormalised). */
void rfft_forward(const struct rfft *f, const float *x, float (*out)[2]);

#endif
