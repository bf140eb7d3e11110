/* melbank.c - HTK-compatible mel filterbank (see melbank.h). */
#include "audio/melbank.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

static double mel(double hz) { return 1127.0 * log(1.0 + hz / 700.0); }

/* HTK's WARPFREQ / Julius' VTLN_recreate_fbank_cf: the centre frequencies
 * (in mel, cf[1..maxchan]) moved by the piecewise-linear warp f -> f/alpha
 * between the cut-offs, linear to the band edges outside them. */
static void warp_centres(double *cf, int maxchan, double mlo, double mhi, double alpha, double lower, double upper)
{
	double minf = 700.0 * (exp(mlo / 1127.0) - 1.0), maxf = 700.0 * (exp(mhi / 1127.0) - 1.0);
	if (upper > maxf) upper = maxf;
	if (lower < minf) lower = minf;
	double scale = 1.0 / alpha;
	double cu = upper * 2 / (1 + scale), cl = lower * 2 / (1 + scale);
	double au = (maxf - cu * scale) / (maxf - cu), al = (cl * scale - minf) / (cl - minf);
	for (int c = 1; c <= maxchan; c++) {
		double f = 700.0 * (exp(cf[c] / 1127.0) - 1.0), g;
		if (f > cu)
			g = au * (f - cu) + scale * cu;
		else if (f < cl)
			g = al * (f - minf) + minf;
		else
			g = scale * f;
		cf[c] = c == maxchan ? mhi : mel(g);  /* the top edge stays put (rounding) */
	}
}

void melbank_init(struct melbank *mb, int nfft, int rate, int nchan, double lo_hz, double hi_hz)
{
	melbank_init_warped(mb, nfft, rate, nchan, lo_hz, hi_hz, 1.0, 0, 0);
}

void melbank_init_warped(struct melbank *mb, int nfft, int rate, int nchan, double lo_hz, double hi_hz,
                         double alpha, double lower_hz, double upper_hz)
{
	memset(mb, 0, sizeof *mb);
	mb->nfft = nfft;
	mb->nchan = nchan;
	int nbins = nfft / 2 + 1;
	double bin_hz = (double)rate / nfft;
	/* HTK counts bins from 1 (DC); klo = 2 and khi = nfft/2 in its terms */
	int klo = 1, khi = nfft / 2;
	double mlo = 0, mhi = mel((nfft / 2) * bin_hz);
	if (lo_hz >= 0) {
		klo = (int)(lo_hz / bin_hz + 2.5) - 1;
		if (klo < 1) klo = 1;
		mlo = mel(lo_hz);
	}
	if (hi_hz > 0 && hi_hz < rate / 2.0) {
		khi = (int)(hi_hz / bin_hz + 0.5);
		mhi = mel(hi_hz);
	}
	mb->klo = klo;
	mb->khi = khi;
	int maxchan = nchan + 1;
	double *cf = xmalloc(sizeof(double) * (size_t)(maxchan + 1));
	for (int c = 1; c <= maxchan; c++)
		cf[c] = (double)c / maxchan * (mhi - mlo) + mlo;
	if (alpha != 1.0)
		warp_centres(cf, maxchan, mlo, mhi, alpha, lower_hz, upper_hz);
	mb->centre_hz = xcalloc((size_t)maxchan + 1, sizeof(double));
	for (int c = 1; c <= nchan; c++)
		mb->centre_hz[c] = 700.0 * (exp(cf[c] / 1127.0) - 1.0);
	mb->lochan = xmalloc(sizeof(int) * (size_t)nbins);
	mb->lowt = xcalloc((size_t)nbins, sizeof(float));
	int chan = 1;
	for (int k = 0; k < nbins; k++) {
		double m = mel(k * bin_hz);
		if (k < klo || k > khi) {
			mb->lochan[k] = -1;
			continue;
		}
		while (chan <= maxchan && cf[chan] < m)
			chan++;
		mb->lochan[k] = chan - 1;
		int lc = chan - 1;
		double lo_c = lc > 0 ? cf[lc] : mlo;
		mb->lowt[k] = (float)((cf[lc + 1] - m) / (cf[lc + 1] - lo_c));
	}
	free(cf);
	/* lochan never decreases over the used bins */
	mb->edge = xmalloc(sizeof(int) * (size_t)(nchan + 2));
	for (int c = 0, k = klo; c <= nchan + 1; c++) {
		while (k <= khi && mb->lochan[k] < c)
			k++;
		mb->edge[c] = k;
	}
}

void melbank_free(struct melbank *mb)
{
	free(mb->lochan);
	free(mb->lowt);
	free(mb->centre_hz);
	free(mb->edge);
	memset(mb, 0, sizeof *mb);
}

void melbank_apply(const struct melbank *mb, const float *spectrum, double *out)
{
	/* channel by channel, each summed over its bins in bin order (the
	 * order HTK's bin-by-bin loop adds them in, so the same doubles):
	 * rising edge (1 - lowt) e, then falling edge lowt e */
	for (int c = 0; c < mb->nchan; c++) {
		double sum = 0;
		for (int k = mb->edge[c]; k < mb->edge[c + 1]; k++) {
			double e = spectrum[k];
			sum += e - mb->lowt[k] * e;
		}
		for (int k = mb->edge[c + 1]; k < mb->edge[c + 2]; k++)
			sum += mb->lowt[k] * (double)spectrum[k];
		out[c] = sum;
	}
}

void melbank_to_bins(const struct melbank *mb, const double *band, float *bins)
{
	int nbins = mb->nfft / 2 + 1;
	for (int k = 0; k < nbins; k++) {
		int lc = mb->lochan[k];
		if (lc < 0) {
			bins[k] = (float)(k < mb->klo ? band[0] : band[mb->nchan - 1]);
			continue;
		}
		double wlo = lc > 0 ? mb->lowt[k] : 0, whi = lc < mb->nchan ? 1 - mb->lowt[k] : 0;
		double vlo = lc > 0 ? band[lc - 1] : 0, vhi = lc < mb->nchan ? band[lc] : 0;
		double wsum = wlo + whi;
		bins[k] = (float)(wsum > 0 ? (wlo * vlo + whi * vhi) / wsum : band[lc > 0 ? lc - 1 : 0]);
	}
}
