/* melbank.h - the triangular mel filterbank of HTK (and Julius, which copies
 * HTK's front end): mel(f) = 1127 ln(1 + f/700), channels spaced evenly in
 * mel between a low and a high cut-off, each bin shared between the two
 * channels around it.  Used by the MFCC front end (which must match HTK to
 * the last detail, so this follows HTK's InitFBank/Wave2FBank) and by the
 * denoiser (log mel spectra, band gains spread back onto FFT bins).
 */
#ifndef IFACE_MELBANK_H
#define IFACE_MELBANK_H

struct melbank {
	int nfft;        /* FFT size; spectra have nfft/2 + 1 bins, 0 = DC */
	int nchan;
	int klo, khi;    /* first and last bin used (0-based) */
	int *lochan;     /* per bin: the channel below it (0..nchan), -1 unused; 0 = none below */
	float *lowt;     /* per bin: its weight toward lochan (1 - weight goes above) */
	double *centre_hz;  /* per channel 1..nchan (index 0 unused) */
	/* per 0-based channel c: its rising bins (lochan == c) are
	 * [edge[c], edge[c+1]), its falling ones (lochan == c+1)
	 * [edge[c+1], edge[c+2]); nchan + 2 entries */
	int *edge;
};

/* lo_hz < 0: no low cut-off (HTK: from bin 1); hi_hz <= 0: up to rate/2. */
void melbank_init(struct melbank *mb, int nfft, int rate, int nchan, double lo_hz, double hi_hz);
void melbank_free(struct melbank *mb);
/* The same with vocal-tract-length normalisation (HTK's WARPFREQ, Julius'
 * -vtln): centre frequencies f are moved to f/alpha between the cut-offs
 * lower_hz and upper_hz (given in unwarped Hz) and linearly to the band
 * edges outside them.  alpha < 1 reads a short (child's) vocal tract as an
 * adult one; alpha = 1 is melbank_init. */
void melbank_init_warped(struct melbank *mb, int nfft, int rate, int nchan, double lo_hz, double hi_hz,
                         double alpha, double lower_hz, double upper_hz);
/* out[c] for c = 0..nchan-1: the filterbank applied to a magnitude (or
 * power) spectrum of nfft/2 + 1 bins. */
void melbank_apply(const struct melbank *mb, const float *spectrum, double *out);
/* Spread one value per channel back onto the bins with the same triangular
 * weights (normalised), e.g. Wiener gains per band -> gains per FFT bin.
 * Bins outside the bank take the nearest channel's value. */
void melbank_to_bins(const struct melbank *mb, const double *band, float *bins);

#endif
