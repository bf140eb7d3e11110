/* stft.c - STFT analysis / overlap-add synthesis through FFTW3 (stft.h). */
#include "audio/stft.h"

#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

void stft_init(struct stft *s, int n, int hop, int nfft)
{
	if (hop < 1 || n % hop || n / hop < 2 || nfft < n)
		die("stft: frame %d, hop %d, FFT %d do not overlap-add exactly", n, hop, nfft);
	memset(s, 0, sizeof *s);
	s->n = n;
	s->hop = hop;
	s->nfft = nfft;
	s->nbins = nfft / 2 + 1;
	s->window = xmalloc(sizeof(float) * (size_t)n);
	/* periodic Hann sums to n / (2 hop) at this hop: scale so that the
	 * product of the analysis and synthesis windows sums to 1 */
	double scale = 2.0 * hop / n;
	for (int i = 0; i < n; i++)
		s->window[i] = (float)sqrt(scale * 0.5 * (1.0 - cos(2.0 * M_PI * i / n)));
	s->frame = fftwf_malloc(sizeof(float) * (size_t)nfft);
	s->spec = fftwf_malloc(sizeof(fftwf_complex) * (size_t)s->nbins);
	if (!s->frame || !s->spec)
		die("out of memory");
	/* FFTW_ESTIMATE: deterministic plans, no timing at start-up */
	s->fwd = fftwf_plan_dft_r2c_1d(nfft, s->frame, (fftwf_complex *)s->spec, FFTW_ESTIMATE);
	s->inv = fftwf_plan_dft_c2r_1d(nfft, (fftwf_complex *)s->spec, s->frame, FFTW_ESTIMATE);
}

void stft_free(struct stft *s)
{
	fftwf_destroy_plan(s->fwd);
	fftwf_destroy_plan(s->inv);
	fftwf_free(s->frame);
	fftwf_free(s->spec);
	free(s->window);
	memset(s, 0, sizeof *s);
}

size_t stft_frame_count(const struct stft *s, size_t count)
{
	if (!count)
		return 0;
	/* frames whose start t hop - (n - hop) is before count */
	return (count + (size_t)(s->n - s->hop) + (size_t)s->hop - 1) / (size_t)s->hop;
}

long stft_frame_start(const struct stft *s, size_t t)
{
	return (long)t * s->hop - (s->n - s->hop);
}

void stft_analyze_frame(struct stft *s, const float *x, size_t count, size_t t)
{
	long start = stft_frame_start(s, t);
	for (int i = 0; i < s->nfft; i++) {
		long j = start + i;
		s->frame[i] = i < s->n && j >= 0 && j < (long)count ? x[j] * s->window[i] : 0.0f;
	}
	fftwf_execute(s->fwd);
}

void stft_analyze(struct stft *s, const float *x, size_t count, struct spectrogram *sg)
{
	sg->nframes = stft_frame_count(s, count);
	sg->nbins = s->nbins;
	sg->X = xmalloc(sizeof(float complex) * (sg->nframes ? sg->nframes : 1) * (size_t)s->nbins);
	for (size_t t = 0; t < sg->nframes; t++) {
		stft_analyze_frame(s, x, count, t);
		memcpy(sg->X + t * (size_t)s->nbins, s->spec, sizeof(float complex) * (size_t)s->nbins);
	}
}

void stft_ola_init(struct stft_ola *o, const struct stft *s)
{
	o->ring = xcalloc((size_t)s->n, sizeof(float));
	o->next = 0;
}

/* write the ring's samples [o->next, upto) into y, clearing their slots */
static void ola_flush(struct stft_ola *o, size_t n, float *y, size_t upto)
{
	for (; o->next < upto; o->next++) {
		y[o->next] = o->ring[o->next % n];
		o->ring[o->next % n] = 0;
	}
}

void stft_ola_add(struct stft_ola *o, struct stft *s, size_t t, float *y, size_t count)
{
	float norm = 1.0f / (float)s->nfft;  /* FFTW's c2r is unnormalised */
	fftwf_execute(s->inv);
	long start = stft_frame_start(s, t);
	size_t n = (size_t)s->n;
	for (int i = 0; i < s->n; i++) {
		long j = start + i;
		if (j >= 0 && j < (long)count)
			o->ring[(size_t)j % n] += s->frame[i] * s->window[i] * norm;
	}
	/* frame t + 1 starts hop samples later: what lies before it is final */
	long upto = start + s->hop;
	if (upto > 0)
		ola_flush(o, n, y, (size_t)upto < count ? (size_t)upto : count);
}

void stft_ola_finish(struct stft_ola *o, const struct stft *s, float *y, size_t count)
{
	ola_flush(o, (size_t)s->n, y, count);
	free(o->ring);
	o->ring = NULL;
}

void stft_synthesize(struct stft *s, const struct spectrogram *sg, float *y, size_t count)
{
	if (count)
		memset(y, 0, sizeof(float) * count);
	float norm = 1.0f / (float)s->nfft;  /* FFTW's c2r is unnormalised */
	for (size_t t = 0; t < sg->nframes; t++) {
		memcpy(s->spec, sg->X + t * (size_t)s->nbins, sizeof(float complex) * (size_t)s->nbins);
		fftwf_execute(s->inv);
		long start = stft_frame_start(s, t);
		for (int i = 0; i < s->n; i++) {
			long j = start + i;
			if (j >= 0 && j < (long)count)
				y[j] += s->frame[i] * s->window[i] * norm;
		}
	}
}

void spectrogram_free(struct spectrogram *sg)
{
	free(sg->X);
	memset(sg, 0, sizeof *sg);
}

static int cmp_pair(const void *a, const void *b)
{
	const double *x = a, *y = b;
	if (x[0] != y[0])
		return x[0] < y[0] ? -1 : 1;
	return x[1] < y[1] ? -1 : x[1] > y[1];
}

size_t quietest_frames(const double *energy, size_t n, double fraction, size_t *idx)
{
	if (!n)
		return 0;
	double *pairs = xmalloc(sizeof(double) * 2 * n);
	for (size_t t = 0; t < n; t++) {
		pairs[2 * t] = energy[t];
		pairs[2 * t + 1] = (double)t;
	}
	qsort(pairs, n, 2 * sizeof(double), cmp_pair);
	size_t use = (size_t)ceil(fraction * (double)n);
	if (use < 1)
		use = 1;
	if (use > n)
		use = n;
	for (size_t i = 0; i < use; i++)
		idx[i] = (size_t)pairs[2 * i + 1];
	free(pairs);
	return use;
}

static double bin_power(float complex v)
{
	return (double)crealf(v) * crealf(v) + (double)cimagf(v) * cimagf(v);
}

void spectrogram_quiet_power(const struct spectrogram *sg, double fraction, double *out)
{
	int nb = sg->nbins;
	for (int k = 0; k < nb; k++)
		out[k] = 0;
	if (!sg->nframes)
		return;
	double *energy = xcalloc(sg->nframes, sizeof(double));
	size_t *idx = xmalloc(sizeof(size_t) * sg->nframes);
	for (size_t t = 0; t < sg->nframes; t++)
		for (int k = 0; k < nb; k++)
			energy[t] += bin_power(sg->X[t * (size_t)nb + k]);
	size_t use = quietest_frames(energy, sg->nframes, fraction, idx);
	for (size_t i = 0; i < use; i++)
		for (int k = 0; k < nb; k++)
			out[k] += bin_power(sg->X[idx[i] * (size_t)nb + k]) / (double)use;
	free(energy);
	free(idx);
}
