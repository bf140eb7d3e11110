/* stft.c - STFT analysis / overlap-add synthesis through FFTW3, of whole
 * signals and of takes frame by frame (stft.h). */
#include "audio/stft.h"

#include <fftw3.h>
#include <math.h>
#include <stdint.h>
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

/* Frame t analysed from x, which holds the samples from x_base on
 * (sample j at x[j - x_base]) as far as the frame needs them. */
static void analyze_at(struct stft *s, const float *x, size_t x_base, size_t count, size_t t)
{
	long start = stft_frame_start(s, t);
	for (int i = 0; i < s->nfft; i++) {
		long j = start + i;
		s->frame[i] = i < s->n && j >= 0 && (size_t)j < count ? x[(size_t)j - x_base] * s->window[i] : 0.0f;
	}
	fftwf_execute(s->fwd);
}

void stft_analyze_frame(struct stft *s, const float *x, size_t count, size_t t)
{
	analyze_at(s, x, 0, count, t);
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

/* write the ring's samples [o->next, upto) into y, which holds the
 * samples from y_base on, clearing their slots */
static void ola_flush(struct stft_ola *o, size_t n, float *y, size_t y_base, size_t upto)
{
	for (; o->next < upto; o->next++) {
		y[o->next - y_base] = o->ring[o->next % n];
		o->ring[o->next % n] = 0;
	}
}

/* s->spec inverted as frame t into the ring; the samples that no later
 * frame touches into y (from y_base on) */
static void ola_add_at(struct stft_ola *o, struct stft *s, size_t t, float *y, size_t y_base, size_t count)
{
	float norm = 1.0f / (float)s->nfft;  /* FFTW's c2r is unnormalised */
	fftwf_execute(s->inv);
	long start = stft_frame_start(s, t);
	size_t n = (size_t)s->n;
	for (int i = 0; i < s->n; i++) {
		long j = start + i;
		if (j >= 0 && (size_t)j < count)
			o->ring[(size_t)j % n] += s->frame[i] * s->window[i] * norm;
	}
	/* frame t + 1 starts hop samples later: what lies before it is final */
	long upto = start + s->hop;
	if (upto > 0)
		ola_flush(o, n, y, y_base, (size_t)upto < count ? (size_t)upto : count);
}

void stft_ola_add(struct stft_ola *o, struct stft *s, size_t t, float *y, size_t count)
{
	ola_add_at(o, s, t, y, 0, count);
}

void stft_ola_finish(struct stft_ola *o, const struct stft *s, float *y, size_t count)
{
	ola_flush(o, (size_t)s->n, y, 0, count);
	free(o->ring);
	o->ring = NULL;
}

/* ---- a take frame by frame (struct stft_take) ------------------------- */

enum { TAKE_BLOCK = 16384 };   /* samples read at a time */

void stft_take_array(struct stft_take *k, float *x, size_t count)
{
	memset(k, 0, sizeof *k);
	k->buf = x;
	k->have = k->count = count;
}

void stft_take_stream(struct stft_take *k, int n, struct audio_stream *in)
{
	memset(k, 0, sizeof *k);
	k->in = in;
	k->cap = (size_t)n + TAKE_BLOCK;
	k->buf = xmalloc(sizeof(float) * k->cap);
	k->count = SIZE_MAX;
}

/* Samples [from, upto) in the buffer (fewer at the take's end, which is
 * then known): a stream's buffer first drops what lies before from. */
static void take_need(struct stft_take *k, size_t from, size_t upto)
{
	if (!k->in)
		return;
	if (from > k->base) {
		size_t drop = from - k->base < k->have ? from - k->base : k->have;
		memmove(k->buf, k->buf + drop, sizeof(float) * (k->have - drop));
		k->have -= drop;
		k->base += drop;
	}
	while (k->count == SIZE_MAX && k->base + k->have < upto) {
		size_t want = k->cap - k->have;
		size_t got = audio_stream_read(k->in, k->buf + k->have, want);
		k->have += got;
		if (got < want)
			k->count = k->base + k->have;
	}
}

bool stft_take_analyze(struct stft_take *k, struct stft *s, size_t t)
{
	long start = stft_frame_start(s, t);
	size_t from = start > 0 ? (size_t)start : 0;
	take_need(k, from, (size_t)(start + s->n > 0 ? start + s->n : 0));
	if (k->count == 0 || (start >= 0 && (size_t)start >= k->count))
		return false;
	analyze_at(s, k->buf, k->base, k->count, t);
	return true;
}

void stft_take_rewind(struct stft_take *k, struct audio_writer *out)
{
	k->out = out;
	if (k->in) {
		audio_stream_rewind(k->in, 0);
		k->base = k->have = 0;
		k->count = SIZE_MAX;
	}
}

/* a stream's finished samples [from, o->next) to its writer */
static void take_emit(struct stft_take *k, size_t from)
{
	if (k->out && k->ola.next > from)
		audio_writer_write(k->out, k->buf + (from - k->base), k->ola.next - from);
}

void stft_take_synthesize(struct stft_take *k, struct stft *s, size_t t)
{
	if (!k->ola.ring)
		stft_ola_init(&k->ola, s);
	size_t from = k->ola.next;
	ola_add_at(&k->ola, s, t, k->buf, k->base, k->count);
	take_emit(k, from);
}

void stft_take_finish(struct stft_take *k, const struct stft *s)
{
	if (k->ola.ring) {
		size_t from = k->ola.next;
		ola_flush(&k->ola, (size_t)s->n, k->buf, k->base, k->count);
		take_emit(k, from);
		free(k->ola.ring);
	}
	if (k->in)
		free(k->buf);
	memset(k, 0, sizeof *k);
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
