/* mfcc.c - HTK/Julius-compatible MFCC front end (see mfcc.h); its FFT is
 * fft.h's (KissFFT), planned per call in microseconds (safe in any thread). */
#include "asr/mfcc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "audio/fft.h"
#include "audio/melbank.h"
#include "util/cpu.h"
#include "util/die.h"

void mfcc_config_for_model(struct mfcc_config *cfg, const struct hmm_set *set)
{
	memset(cfg, 0, sizeof *cfg);
	cfg->kind = set->param_kind;
	cfg->rate = 16000;
	cfg->window = 400;
	cfg->shift = 160;
	cfg->preemph = 0.97;
	cfg->nchan = 24;
	cfg->nceps = 12;
	cfg->lifter = 22;
	cfg->delta_window = 2;
	cfg->accel_window = 2;
	cfg->lo_hz = -1;
	cfg->hi_hz = -1;
	cfg->sil_floor = 50;
	cfg->escale = 1.0;
	cfg->warp = 1.0;
	cfg->warp_lower = 100;
	cfg->warp_upper = 6500;
	if (set->has_analysis) {
		const struct hmm_analysis *a = &set->analysis;
		if (a->rate > 0) cfg->rate = a->rate;
		if (a->window > 0) cfg->window = a->window;
		if (a->shift > 0) cfg->shift = a->shift;
		if (a->preemph >= 0) cfg->preemph = a->preemph;
		if (a->nchan > 0) cfg->nchan = a->nchan;
		if (a->nceps > 0) cfg->nceps = a->nceps;
		if (a->lifter >= 0) cfg->lifter = a->lifter;
		if (a->delta_window > 0) cfg->delta_window = a->delta_window;
		if (a->accel_window > 0) cfg->accel_window = a->accel_window;
		cfg->lo_hz = a->lo_hz;
		cfg->hi_hz = a->hi_hz;
		if (a->sil_floor > 0) cfg->sil_floor = a->sil_floor;
		if (a->escale > 0) cfg->escale = a->escale;
		cfg->enormal = a->enormal;
		cfg->raw_energy = a->raw_energy;
		cfg->zero_mean = a->zero_mean;
		cfg->use_power = a->use_power;
	}
	if (set->hooks && set->hooks->features) {
		cfg->own = set;
		return;
	}
	char kind[64];
	hmm_kind_name(set->param_kind, kind);
	unsigned base = set->param_kind & HMM_KIND_BASEMASK;
	unsigned quals = set->param_kind & ~(unsigned)HMM_KIND_BASEMASK;
	unsigned ok = HMM_QUAL_E | HMM_QUAL_N | HMM_QUAL_D | HMM_QUAL_A | HMM_QUAL_Z | HMM_QUAL_0;
	if (strcmp(set->frontend, "htk") != 0 || base != HMM_KIND_MFCC || (quals & ~ok)
	    || ((quals & HMM_QUAL_A) && !(quals & HMM_QUAL_D))
	    || ((quals & HMM_QUAL_N) && !(quals & (HMM_QUAL_E | HMM_QUAL_0))))
		die_input(set->source, 0, "the model's feature type %s cannot be produced by this front end (MFCC with _E _0 _D _A _N _Z only)", kind);
	/* a model trained on other cepstra counts: infer them from the size */
	int extra = mfcc_dim(cfg) - cfg->nceps * (1 + !!(quals & HMM_QUAL_D) + !!(quals & HMM_QUAL_A));
	int per = 1 + !!(quals & HMM_QUAL_D) + !!(quals & HMM_QUAL_A);
	if (set->dim != mfcc_dim(cfg) && (set->dim - extra) % per == 0 && set->dim > extra) {
		cfg->nceps = (set->dim - extra) / per;
	}
	if (set->dim != mfcc_dim(cfg))
		die_input(set->source, 0, "the model's vector size %d does not fit its feature type %s", set->dim, kind);
}

static int base_len(const struct mfcc_config *cfg)
{
	return cfg->nceps + !!(cfg->kind & HMM_QUAL_0) + !!(cfg->kind & HMM_QUAL_E);
}

int mfcc_dim(const struct mfcc_config *cfg)
{
	if (cfg->own)
		return cfg->own->dim;
	int b = base_len(cfg), n = b;
	if (cfg->kind & HMM_QUAL_D) n += b;
	if (cfg->kind & HMM_QUAL_A) n += b;
	if (cfg->kind & HMM_QUAL_N) n -= 1;
	return n;
}

void mfcc_features_free(struct mfcc_features *f)
{
	free(f->data);
	memset(f, 0, sizeof *f);
}

static size_t frame_count(const struct mfcc_config *cfg, size_t n)
{
	return n < (size_t)cfg->window ? 0 : (n - (size_t)cfg->window) / (size_t)cfg->shift + 1;
}

static double log_energy(const float *x, int n)
{
	double e = 0;
	for (int i = 0; i < n; i++)
		e += (double)x[i] * x[i];
	return log(e > 1.0 ? e : 1.0);  /* digital silence: floor, not -inf */
}

/* The log energy of the N samples of one frame, raw (mfcc_frame_energy).
 * Not a feature: the sum may run in four lanes (its last bits move). */
static float frame_energy(const float *x, int N)
{
	double e[4] = { 0, 0, 0, 0 };
	int i = 0;
	for (; i + 4 <= N; i += 4)
		for (int l = 0; l < 4; l++)
			e[l] += (double)x[i + l] * x[i + l];
	for (; i < N; i++)
		e[0] += (double)x[i] * x[i];
	double sum = (e[0] + e[1]) + (e[2] + e[3]);
	return (float)log(sum > 1.0 ? sum : 1.0);
}

void mfcc_frame_energy(const struct mfcc_config *cfg, const float *samples, size_t n, float *out)
{
	size_t T = frame_count(cfg, n);
	for (size_t t = 0; t < T; t++)
		out[t] = frame_energy(samples + t * (size_t)cfg->shift, cfg->window);
}

#ifdef CPU_X86_SIMD
#include <immintrin.h>
__attribute__((target("avx2")))
static int magnitudes_avx(const float (*spec)[2], int nbins, float *mag)
{
	int k = 0;
	for (; k + 4 <= nbins; k += 4) {
		__m256 ri = _mm256_loadu_ps(&spec[k][0]);                  /* r0 i0 r1 i1 | r2 i2 r3 i3 */
		__m256d lo = _mm256_cvtps_pd(_mm256_castps256_ps128(ri)); /* r0 i0 r1 i1 */
		__m256d hi = _mm256_cvtps_pd(_mm256_extractf128_ps(ri, 1));
		__m256d sqlo = _mm256_mul_pd(lo, lo), sqhi = _mm256_mul_pd(hi, hi);
		/* r*r + i*i per bin: hadd gives (lo0+lo1, hi0+hi1, lo2+lo3, hi2+hi3) */
		__m256d p = _mm256_hadd_pd(sqlo, sqhi);
		p = _mm256_permute4x64_pd(p, 0xd8);   /* bins 0 2 1 3 -> 0 1 2 3 */
		_mm_storeu_ps(mag + k, _mm256_cvtpd_ps(_mm256_sqrt_pd(p)));
	}
	return k;
}
#endif

typedef float v4f __attribute__((vector_size(16)));
typedef double v2d __attribute__((vector_size(16)));

/* y[i] = (x[i] - k x[i-1]) w[i], y[0] = k0 x[0] w[0]: pre-emphasis and
 * window in one pass, four samples at a time (SSE; per sample the same
 * float operations as the scalar loops). */
static void preemph_window(const float *restrict x, float *restrict y, int N, float k, float k0, const float *restrict w)
{
	int i = 1;
	for (; i + 4 <= N; i += 4) {
		v4f a, b, c;
		memcpy(&a, x + i, sizeof a);
		memcpy(&b, x + i - 1, sizeof b);
		memcpy(&c, w + i, sizeof c);
		a = (a - b * k) * c;
		memcpy(y + i, &a, sizeof a);
	}
	for (; i < N; i++)
		y[i] = (x[i] - x[i - 1] * k) * w[i];
	y[0] = x[0] * k0 * w[0];
}

/* c[i] = sum_j fb[j] dct[j*nceps + i], each sum in j order (two ceps
 * side by side). */
static void cepstra(const double *fb, int nchan, const double *dct, int nceps, double *c)
{
	int i = 0;
	for (; i + 2 <= nceps; i += 2) {
		v2d acc = { 0, 0 };
		for (int j = 0; j < nchan; j++) {
			v2d d;
			memcpy(&d, dct + j * nceps + i, sizeof d);
			acc += fb[j] * d;
		}
		memcpy(c + i, &acc, sizeof acc);
	}
	for (; i < nceps; i++) {
		double acc = 0;
		for (int j = 0; j < nchan; j++)
			acc += fb[j] * dct[j * nceps + i];
		c[i] = acc;
	}
}

/* Regression deltas of columns [src, src+len) into [dst, dst+len): each
 * value summed over th = 1..win in that order (the columns side by side,
 * which vectorises; the sums are the same doubles). */
static void deltas(float *v, size_t T, int stride, int src, int dst, int len, int win)
{
	double B = 0;
	for (int th = 1; th <= win; th++)
		B += th * th;
	double *sum = xmalloc(sizeof(double) * (size_t)len);
	for (size_t t = 0; t < T; t++) {
		for (int n = 0; n < len; n++)
			sum[n] = 0;
		for (int th = 1; th <= win; th++) {
			size_t a = t >= (size_t)th ? t - (size_t)th : 0;
			size_t b = t + (size_t)th < T ? t + (size_t)th : T - 1;
			const float *vb = v + b * stride + src, *va = v + a * stride + src;
			for (int n = 0; n < len; n++)
				sum[n] += th * ((double)vb[n] - va[n]);
		}
		for (int n = 0; n < len; n++)
			v[t * stride + dst + n] = (float)(sum[n] / (2.0 * B));
	}
	free(sum);
}

/* mag[k] = |X_k| (or |X_k|^2 with use_power) of nbins complex values,
 * the square in double as before, four at a time where AVX2 is there
 * (vsqrtpd rounds like sqrtsd, and r*r + i*i is i*i + r*r). */
static void magnitudes(const float (*spec)[2], int nbins, bool power, float *mag)
{
	int k = 0;
#ifdef CPU_X86_SIMD
	if (!power && cpu_has_avx2())
		k = magnitudes_avx(spec, nbins, mag);
#endif
	for (; k < nbins; k++) {
		double p = (double)spec[k][0] * spec[k][0] + (double)spec[k][1] * spec[k][1];
		mag[k] = (float)(power ? p : sqrt(p));
	}
}

/* Enormal, deltas, CMN and the assembly of one warp's static features
 * work (T frames of full values) into out. */
static void finish_features(const struct mfcc_config *cfg, float *work, size_t T, int full, struct mfcc_features *out)
{
	int B = base_len(cfg);
	if ((cfg->kind & HMM_QUAL_E) && cfg->enormal) {
		int e = B - 1;
		float mx = work[e];
		for (size_t t = 0; t < T; t++)
			if (work[t * full + e] > mx) mx = work[t * full + e];
		float mn = (float)(mx - cfg->sil_floor * M_LN10 / 10.0);
		for (size_t t = 0; t < T; t++) {
			float f = work[t * full + e];
			if (f < mn) f = mn;
			work[t * full + e] = (float)(1.0 - (mx - f) * cfg->escale);
		}
	}
	if (cfg->kind & HMM_QUAL_D)
		deltas(work, T, full, 0, B, B, cfg->delta_window);
	if (cfg->kind & HMM_QUAL_A)
		deltas(work, T, full, B, 2 * B, B, cfg->accel_window);
	if (cfg->kind & HMM_QUAL_Z) {
		int nz = cfg->nceps + !!(cfg->kind & HMM_QUAL_0);
		for (int i = 0; i < nz; i++) {
			double m = 0;
			for (size_t t = 0; t < T; t++) m += work[t * full + i];
			m /= (double)T;
			for (size_t t = 0; t < T; t++) work[t * full + i] -= (float)m;
		}
	}
	/* assemble, leaving out the absolute energy (last static) under _N */
	out->data = xmalloc(sizeof(float) * T * (size_t)out->dim);
	for (size_t t = 0; t < T; t++) {
		const float *v = work + t * (size_t)full;
		float *o = out->data + t * (size_t)out->dim;
		int k = 0;
		for (int i = 0; i < full; i++) {
			if ((cfg->kind & HMM_QUAL_N) && i == B - 1)
				continue;
			o[k++] = v[i];
		}
	}
}

void mfcc_compute(const struct mfcc_config *cfg, const float *samples, size_t n, struct mfcc_features *out)
{
	mfcc_compute_warps(cfg, &cfg->warp, 1, samples, n, out);
}

/* The front end over a take's frames (mfcc_compute_warps and
 * mfcc_compute_stream): its tables and scratch, and per warp the values of
 * the frames so far (full a frame: the statics, then room for the deltas
 * and accelerations). */
struct frontend {
	const struct mfcc_config *cfg;
	int nw, nfft, nbins, full;
	float **work;
	size_t cap;                /* frames of room in each work */
	struct melbank *mb;
	float *frame, *mag, *ham, *zm;
	float (*spec)[2];
	struct rfft fft;
	double *fb, *c, *dct, *lift, sqrt2var;
};

static void frontend_init(struct frontend *f, const struct mfcc_config *cfg, const double *warps, int nw, size_t frames)
{
	memset(f, 0, sizeof *f);
	f->cfg = cfg;
	f->nw = nw;
	int N = cfg->window, nchan = cfg->nchan, nceps = cfg->nceps;
	f->nfft = 2;
	while (f->nfft < N)
		f->nfft *= 2;
	f->nbins = f->nfft / 2 + 1;
	int B = base_len(cfg);
	f->full = B * (1 + !!(cfg->kind & HMM_QUAL_D) + !!(cfg->kind & HMM_QUAL_A));
	f->cap = frames ? frames : 1;
	f->work = xmalloc(sizeof(float *) * (size_t)nw);
	f->mb = xmalloc(sizeof *f->mb * (size_t)nw);
	for (int w = 0; w < nw; w++) {
		f->work[w] = xmalloc(sizeof(float) * f->cap * (size_t)f->full);
		melbank_init_warped(&f->mb[w], f->nfft, cfg->rate, nchan, cfg->lo_hz, cfg->hi_hz,
		                    warps[w], cfg->warp_lower, cfg->warp_upper);
	}
	f->frame = xmalloc(sizeof(float) * (size_t)f->nfft);
	f->spec = xmalloc(sizeof *f->spec * (size_t)f->nbins);
	rfft_init(&f->fft, f->nfft);
	f->mag = xmalloc(sizeof(float) * (size_t)f->nbins);
	f->fb = xmalloc(sizeof(double) * (size_t)nchan);
	f->c = xmalloc(sizeof(double) * (size_t)nceps);
	f->ham = xmalloc(sizeof(float) * (size_t)N);
	f->zm = xmalloc(sizeof(float) * (size_t)N);
	for (int i = 0; i < N; i++)
		f->ham[i] = (float)(0.54 - 0.46 * cos(2 * M_PI * i / (N - 1)));
	/* transposed: dct[j*nceps + i] = cos(pi (i+1) / nchan (j + 0.5)) */
	f->dct = xmalloc(sizeof(double) * (size_t)nceps * (size_t)nchan);
	for (int i = 1; i <= nceps; i++)
		for (int j = 1; j <= nchan; j++)
			f->dct[(j - 1) * nceps + i - 1] = cos(M_PI * i / nchan * (j - 0.5));
	f->sqrt2var = sqrt(2.0 / nchan);
	f->lift = xmalloc(sizeof(double) * (size_t)nceps);
	for (int i = 0; i < nceps; i++)
		f->lift[i] = f->sqrt2var * (cfg->lifter > 0 ? 1.0 + cfg->lifter / 2.0 * sin((i + 1) * M_PI / cfg->lifter) : 1.0);
}

/* Frame t's statics from its window x of cfg->window samples, for every
 * warp from the same spectrum. */
static void frontend_frame(struct frontend *f, const float *x, size_t t)
{
	const struct mfcc_config *cfg = f->cfg;
	int N = cfg->window, nchan = cfg->nchan, nceps = cfg->nceps;
	float k = (float)cfg->preemph, k0 = (float)(1.0 - cfg->preemph);
	if (t >= f->cap) {
		f->cap *= 2;
		for (int w = 0; w < f->nw; w++)
			f->work[w] = xrealloc(f->work[w], sizeof(float) * f->cap * (size_t)f->full);
	}
	double energy = 0;
	if (cfg->zero_mean) {
		double m = 0;
		for (int i = 0; i < N; i++) m += x[i];
		m /= N;
		for (int i = 0; i < N; i++) f->zm[i] = x[i] - (float)m;
		x = f->zm;
	}
	if (cfg->raw_energy)
		energy = log_energy(x, N);
	preemph_window(x, f->frame, N, k, k0, f->ham);
	if (!cfg->raw_energy)
		energy = log_energy(f->frame, N);
	for (int i = N; i < f->nfft; i++)
		f->frame[i] = 0;
	rfft_forward(&f->fft, f->frame, f->spec);
	magnitudes(f->spec, f->nbins, cfg->use_power, f->mag);
	double *fb = f->fb, *c = f->c;
	for (int w = 0; w < f->nw; w++) {
		melbank_apply(&f->mb[w], f->mag, fb);
		for (int j = 0; j < nchan; j++)
			fb[j] = log(fb[j] < 1.0 ? 1.0 : fb[j]);
		cepstra(fb, nchan, f->dct, nceps, c);
		float *v = f->work[w] + t * (size_t)f->full;
		for (int i = 0; i < nceps; i++)
			v[i] = (float)(c[i] * f->lift[i]);
		int p = nceps;
		if (cfg->kind & HMM_QUAL_0) {
			double s0 = 0;
			for (int j = 0; j < nchan; j++) s0 += fb[j];
			v[p++] = (float)(s0 * f->sqrt2var);
		}
		if (cfg->kind & HMM_QUAL_E)
			v[p++] = (float)energy;
	}
}

/* The T frames' features into out[0..nw) (the per-utterance steps), and
 * everything freed. */
static void frontend_finish(struct frontend *f, size_t T, struct mfcc_features *out)
{
	for (int w = 0; w < f->nw; w++) {
		out[w].nframes = T;
		if (T)
			finish_features(f->cfg, f->work[w], T, f->full, &out[w]);
		melbank_free(&f->mb[w]);
		free(f->work[w]);
	}
	rfft_free(&f->fft);
	free(f->frame);
	free(f->spec);
	free(f->work);
	free(f->mb);
	free(f->mag);
	free(f->fb);
	free(f->c);
	free(f->ham);
	free(f->zm);
	free(f->dct);
	free(f->lift);
}

static void features_start(const struct mfcc_config *cfg, int nw, struct mfcc_features *out)
{
	for (int w = 0; w < nw; w++) {
		memset(&out[w], 0, sizeof out[w]);
		out[w].dim = mfcc_dim(cfg);
	}
}

void mfcc_compute_warps(const struct mfcc_config *cfg, const double *warps, int nw, const float *samples, size_t n,
                        struct mfcc_features *out)
{
	features_start(cfg, nw, out);
	if (cfg->own) {
		for (int w = 0; w < nw; w++)
			out[w].data = cfg->own->hooks->features(cfg->own, samples, n, warps[w], &out[w].nframes);
		return;
	}
	size_t T = frame_count(cfg, n);
	if (T == 0)
		return;
	struct frontend f;
	frontend_init(&f, cfg, warps, nw, T);
	for (size_t t = 0; t < T; t++)
		frontend_frame(&f, samples + t * (size_t)cfg->shift, t);
	frontend_finish(&f, T, out);
}

enum { STREAM_BLOCK = 16384 };   /* samples read at a time */

void mfcc_compute_stream(const struct mfcc_config *cfg, const double *warps, int nw, struct audio_stream *in,
                         float scale, struct mfcc_features *out, float **energy, size_t *nsamples)
{
	if (cfg->own)
		die("mfcc_compute_stream: a model with a front end of its own needs the samples whole");
	features_start(cfg, nw, out);
	size_t N = (size_t)cfg->window, shift = (size_t)cfg->shift;
	size_t ecap = frame_count(cfg, in->expected) + 1, T = 0;
	float *en = xmalloc(sizeof(float) * ecap);
	struct frontend f;
	frontend_init(&f, cfg, warps, nw, ecap);
	/* the samples [base, base + have) in buf: a window and a block */
	size_t cap = N + STREAM_BLOCK, base = 0, have = 0;
	float *buf = xmalloc(sizeof(float) * cap);
	bool ended = false;
	for (;;) {
		size_t start = T * shift;
		if (start + N > base + have) {
			if (ended)
				break;
			size_t drop = start - base < have ? start - base : have;
			memmove(buf, buf + drop, sizeof(float) * (have - drop));
			have -= drop;
			base += drop;
			size_t want = cap - have, got = audio_stream_read(in, buf + have, want);
			for (size_t i = have; i < have + got; i++)
				buf[i] *= scale;
			have += got;
			ended = got < want;
			continue;
		}
		if (T == ecap) {
			ecap *= 2;
			en = xrealloc(en, sizeof(float) * ecap);
		}
		const float *x = buf + (start - base);
		en[T] = frame_energy(x, (int)N);
		frontend_frame(&f, x, T);
		T++;
	}
	frontend_finish(&f, T, out);
	free(buf);
	*energy = en;
	*nsamples = base + have;
}

double mfcc_log_volume(const struct mfcc_features *f)
{
	size_t T = f->nframes, d = (size_t)f->dim;
	if (T <= d || d == 0)
		return NAN;
	double *mean = xcalloc(d, sizeof(double)), *cov = xcalloc(d * d, sizeof(double));
	for (size_t t = 0; t < T; t++)
		for (size_t i = 0; i < d; i++)
			mean[i] += f->data[t * d + i];
	for (size_t i = 0; i < d; i++)
		mean[i] /= (double)T;
	for (size_t t = 0; t < T; t++) {
		const float *x = f->data + t * d;
		for (size_t i = 0; i < d; i++)
			for (size_t j = 0; j <= i; j++)
				cov[i * d + j] += (x[i] - mean[i]) * (x[j] - mean[j]);
	}
	/* Cholesky of the lower triangle: log det = 2 sum log L_ii */
	double logdet = 0;
	for (size_t j = 0; j < d && !isnan(logdet); j++) {
		double s = cov[j * d + j] / (double)T;
		for (size_t k = 0; k < j; k++)
			s -= cov[j * d + k] * cov[j * d + k];
		if (!(s > 0)) {
			logdet = NAN;
			break;
		}
		double l = sqrt(s);
		cov[j * d + j] = l;
		logdet += 2 * log(l);
		for (size_t i = j + 1; i < d; i++) {
			double v = cov[i * d + j] / (double)T;
			for (size_t k = 0; k < j; k++)
				v -= cov[i * d + k] * cov[j * d + k];
			cov[i * d + j] = v / l;
		}
	}
	free(mean);
	free(cov);
	return 0.5 * logdet;
}
