/* pfdenoise.c - particle-filter noise tracking and Wiener suppression
 * (see pfdenoise.h and man/iface-denoise.1 for the model). */
#include "denoise/pfdenoise.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "audio/melbank.h"
#include "audio/stft.h"
#include "denoise/minstat.h"
#include "util/cpu.h"
#include "util/die.h"

enum { PF_BURN_IN = 100 };
/* For the gain floor: the clean-to-noise ratio of the estimates (dB, mean
 * over +-PF_SMOOTH frames), its maximum over +-PF_CONTEXT frames (1.5 s);
 * at and below PF_NOISE_SNR a stretch is noise only, at and above
 * PF_SPEECH_SNR it holds speech. */
static const double PF_NOISE_SNR = -10, PF_SPEECH_SNR = -3;
enum { PF_SMOOTH = 5, PF_CONTEXT = 150 };

void pf_default_options(struct pf_options *o)
{
	o->particles = 32;
	o->walk_sd = 0.5;
	o->polyak = 0.3;
	o->anchor = 0.2;
	o->floor_db = -25;
	o->speech_floor_db = -16;
	o->lookahead = 2;
	o->raw_mix = 0;
	o->smooth = 1;
	o->seed = 1;
	o->known_span = PF_KNOWN_SPAN;
}

/* splitmix64: a small, well-mixed, reproducible generator */
struct rng { unsigned long long s; };

static unsigned long long rng_next(struct rng *r)
{
	unsigned long long z = (r->s += 0x9E3779B97F4A7C15ULL);
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
	return z ^ (z >> 31);
}

static double rng_uniform(struct rng *r) { return ((double)(rng_next(r) >> 11) + 0.5) / 9007199254740992.0; }


/* The log-mel spectrum of the frame in s->spec into y (PF_BANDS values). */
static void logmel_frame(const struct stft *s, const struct melbank *mb, float *pow, float *y)
{
	double band[PF_BANDS];
	const float complex *X = s->spec;
	for (int k = 0; k < s->nbins; k++)
		pow[k] = crealf(X[k]) * crealf(X[k]) + cimagf(X[k]) * cimagf(X[k]);
	melbank_apply(mb, pow, band);
	for (int d = 0; d < PF_BANDS; d++)
		y[d] = (float)fmax(log(band[d] + 1e-30), PF_LOG_FLOOR);
}

/* The front end: the log-mel spectra of the take, frame by frame (no
 * spectrogram kept: a long take's would be 2 KB a frame); *nframes frames. */
static float *front_end(struct stft_take *k, struct stft *s, struct melbank *mb, size_t *nframes)
{
	melbank_init(mb, PF_NFFT, PF_RATE, PF_BANDS, -1, 0);
	/* room for as many frames as the take has, when it says (a stream's
	 * header): a large array grown by doubling is moved */
	size_t hint = k->count != SIZE_MAX ? k->count : k->in ? k->in->expected : 0;
	size_t cap = stft_frame_count(s, hint) + 1, T = 0;
	float *y = xmalloc(sizeof(float) * PF_BANDS * cap);
	float *pow = xmalloc(sizeof(float) * (size_t)s->nbins);
	for (; stft_take_analyze(k, s, T); T++) {
		if (T == cap) {
			cap *= 2;
			y = xrealloc(y, sizeof(float) * PF_BANDS * cap);
		}
		logmel_frame(s, mb, pow, y + T * PF_BANDS);
	}
	free(pow);
	*nframes = T;
	return y;
}

float *pf_logmel(const float *x, size_t count, size_t *nframes)
{
	struct stft s;
	struct melbank mb;
	struct stft_take k;
	stft_init(&s, PF_FRAME, PF_HOP, PF_NFFT);
	stft_take_array(&k, (float *)x, count);   /* analysed only: not written */
	float *y = front_end(&k, &s, &mb, nframes);
	stft_take_finish(&k, &s);
	melbank_free(&mb);
	stft_free(&s);
	return y;
}

float *pf_logmel_smoothed(const float *x, size_t count, int span, size_t *nframes)
{
	const int D = PF_BANDS;
	size_t T;
	float *y = pf_logmel(x, count, &T);
	float *out = xmalloc(sizeof(float) * D * (T ? T : 1));
	/* per band the running sum of the powers: any span in one pass */
	double *cum = xmalloc(sizeof(double) * (T + 1));
	for (int d = 0; d < D; d++) {
		cum[0] = 0;
		for (size_t t = 0; t < T; t++)
			cum[t + 1] = cum[t] + exp(y[t * D + d]);
		for (size_t t = 0; t < T; t++) {
			size_t lo = t > (size_t)span ? t - (size_t)span : 0, hi = t + (size_t)span + 1 < T ? t + (size_t)span + 1 : T;
			double mean = (cum[hi] - cum[lo]) / (double)(hi - lo);
			out[t * D + d] = (float)fmax(log(fmax(mean, 0) + 1e-30), PF_LOG_FLOOR);
		}
	}
	free(cum);
	free(y);
	*nframes = T;
	return out;
}

/* The filter's state: P particles of PF_BANDS noise values each. */
struct pf {
	int P, K;
	const struct gmm *g;
	float *n, *nbar, *nnew, *xhat;   /* P x D */
	float *nb2;                      /* P x D scratch of the resampling */
	double *logw, *w;                /* P */
	float *z;                        /* P x D (rounded up to 16) normal draws */
	float *noise_var;                /* D: intrinsic frame-to-frame noise variance */
	float *vn;                       /* D: walk_var + noise_var, the predicted noise variance */
	float *mu, *var, *emu, *logc;    /* GMM in float: K x D means, variances, e^-mean; K */
	double *ll;                      /* K */
	float *innov, *xk;               /* K x D scratch */
	struct rng rng;
	double walk_var, beta, rho;
};

/* The inner loop runs on vectors of 8 bands (PF_BANDS = 3 x 8) through GCC's
 * vector extensions: the same code compiles to SSE2 (pairs of 4-wide
 * operations) and, where the CPU has it, to AVX2 (particle_step_avx2).
 * Without FMA nothing is contracted, so both give the same bits.  exp and
 * log are written out here (exp: reduction by ln 2 and a degree-7 Taylor
 * polynomial; log: exponent and mantissa in [sqrt 1/2, sqrt 2), then
 * 2 atanh((m - 1)/(m + 1)) to s^9), both within a few float ulps.  glibc's
 * libmvec is not used for them: its AVX2 variants use FMA and its SSE ones
 * do not, so the output (and the golden files) would depend on the CPU. */
typedef float v8f __attribute__((vector_size(32)));
typedef int v8i __attribute__((vector_size(32)));
enum { PF_LANES = 8, PF_VECS = PF_BANDS / PF_LANES };
_Static_assert(PF_BANDS % PF_LANES == 0, "the bands fill whole vectors");

#define PF_INLINE static inline __attribute__((always_inline))
/* these helpers are always inlined: the vector ABI they would have without
 * AVX never applies */
#pragma GCC diagnostic ignored "-Wpsabi"

PF_INLINE v8f v8_load(const float *p) { v8f v; memcpy(&v, p, sizeof v); return v; }
PF_INLINE void v8_store(float *p, v8f v) { memcpy(p, &v, sizeof v); }
PF_INLINE v8f v8_select(v8i mask, v8f a, v8f b) { return (v8f)(((v8i)a & mask) | ((v8i)b & ~mask)); }

/* e^x for x in [-87, 88] (clamped there) */
PF_INLINE v8f v8_exp(v8f x)
{
	const v8f lo = { -87, -87, -87, -87, -87, -87, -87, -87 };
	const v8f hi = { 88, 88, 88, 88, 88, 88, 88, 88 };
	x = v8_select(x < lo, lo, x);
	x = v8_select(x > hi, hi, x);
	/* k = round(x / ln 2): truncation of a positive number is floor */
	v8i k = __builtin_convertvector(x * 1.44269504f + 128.5f, v8i) - 128;
	v8f kf = __builtin_convertvector(k, v8f);
	v8f r = x - kf * 0.693145752f - kf * 1.42860677e-6f;
	v8f p = (v8f){ 0 } + 1.0f / 5040;
	p = p * r + 1.0f / 720;
	p = p * r + 1.0f / 120;
	p = p * r + 1.0f / 24;
	p = p * r + 1.0f / 6;
	p = p * r + 0.5f;
	p = p * r + 1.0f;
	p = p * r + 1.0f;
	return p * (v8f)((k + 127) << 23);
}

/* log x for positive normal x */
PF_INLINE v8f v8_log(v8f x)
{
	v8i bits = (v8i)x;
	v8i ex = ((bits >> 23) & 0xff) - 127;
	v8f m = (v8f)((bits & 0x007fffff) | 0x3f800000);        /* [1, 2) */
	v8i big = m > 1.41421356f;
	m = v8_select(big, m * 0.5f, m);
	ex -= big;                                               /* big is -1 where true */
	v8f s = (m - 1.0f) / (m + 1.0f), s2 = s * s;
	v8f p = (v8f){ 0 } + 1.0f / 9;
	p = p * s2 + 1.0f / 7;
	p = p * s2 + 1.0f / 5;
	p = p * s2 + 1.0f / 3;
	p = p * s2 + 1.0f;
	return __builtin_convertvector(ex, v8f) * 0.693147181f + 2.0f * s * p;
}

/* count standard normal values into z (room for count rounded up to 16):
 * Box-Muller on vectors, both outputs used, u and v of 24 bits each from
 * one 64-bit draw (|z| < 5.9).  cos and sin of a = 2 pi (v - 1/2) from
 * their Taylor series at a/4 (to the 9th and 10th power) and two doublings. */
static void normals(struct rng *r, float *z, size_t count)
{
	for (size_t i = 0; i < count; i += 2 * PF_LANES) {
		v8f u, v;
		for (int l = 0; l < PF_LANES; l++) {
			unsigned long long b = rng_next(r);
			u[l] = ((float)(b >> 40) + 0.5f) * (1.0f / 16777216);
			v[l] = ((float)(b & 0xffffff) + 0.5f) * (1.0f / 16777216);
		}
		v8f R = v8_exp(0.5f * v8_log(-2.0f * v8_log(u)));
		v8f a = (v - 0.5f) * (float)(M_PI / 2), a2 = a * a;
		v8f sn = (v8f){ 0 } + 1.0f / 362880;
		sn = sn * a2 - 1.0f / 5040;
		sn = sn * a2 + 1.0f / 120;
		sn = sn * a2 - 1.0f / 6;
		sn = (sn * a2 + 1.0f) * a;
		v8f cs = (v8f){ 0 } - 1.0f / 3628800;
		cs = cs * a2 + 1.0f / 40320;
		cs = cs * a2 - 1.0f / 720;
		cs = cs * a2 + 1.0f / 24;
		cs = cs * a2 - 0.5f;
		cs = cs * a2 + 1.0f;
		for (int twice = 0; twice < 2; twice++) {
			v8f c2 = cs * cs - sn * sn;
			sn = 2.0f * cs * sn;
			cs = c2;
		}
		v8_store(z + i, R * cs);
		v8_store(z + i + PF_LANES, R * sn);
	}
}

PF_INLINE float v8_sum(v8f v)
{
	return ((v[0] + v[4]) + (v[1] + v[5])) + ((v[2] + v[6]) + (v[3] + v[7]));
}

/* One particle against one frame: predicted noise np -> updated noise (out
 * nn), clean estimate (xo); returns log p(y | np).  Per component k and
 * band: e = e^(n - mu) = e^n e^-mu (the vector-Taylor point x = mu), the
 * linearisation y = mu + log(1 + e) + G (x - mu) + (1 - G)(n - n_p) with
 * G = 1/(1 + e), its predicted variance, the residual, and the Kalman steps
 * of the noise and of the clean speech. */
PF_INLINE double particle_step_body(struct pf *f, const float *y, const float *np, float *nn, float *xo)
{
	const int D = PF_BANDS, K = f->K;
	const float wv = (float)f->walk_var;
	double *ll = f->ll;
	v8f en[PF_VECS], yv[PF_VECS], vn[PF_VECS];
	for (int j = 0; j < PF_VECS; j++) {
		en[j] = v8_exp(v8_load(np + j * PF_LANES));
		yv[j] = v8_load(y + j * PF_LANES);
		vn[j] = v8_load(f->vn + j * PF_LANES);
	}
	double top = -INFINITY;
	for (int k = 0; k < K; k++) {
		v8f q = { 0 }, det = { 1, 1, 1, 1, 1, 1, 1, 1 };
		for (int j = 0; j < PF_VECS; j++) {
			size_t o = (size_t)k * D + (size_t)j * PF_LANES;
			v8f mu = v8_load(f->mu + o), vx = v8_load(f->var + o);
			v8f u = 1.0f + en[j] * v8_load(f->emu + o);    /* 1 + e^(n - mu) */
			v8f G = 1.0f / u, H = 1.0f - G;                /* dy/dx, dy/dn */
			v8f my = mu + v8_log(u);                       /* log(e^mu + e^n) */
			v8f vy = G * G * vx + H * H * vn[j];
			v8f iv = 1.0f / vy, r = yv[j] - my;
			q += r * r * iv;
			det *= vy;
			v8_store(f->innov + o, wv * H * iv * r);       /* Kalman step of the noise */
			v8_store(f->xk + o, mu + G * vx * iv * r);     /* E[x | y, k] */
		}
		ll[k] = f->logc[k] - 0.5 * ((double)v8_sum(q) + (double)v8_sum(v8_log(det)));
		if (ll[k] > top)
			top = ll[k];
	}
	/* the posteriors of the components, one exp each */
	double sum = 0;
	for (int k = 0; k < K; k++)
		sum += (ll[k] = exp(ll[k] - top));
	v8f nv[PF_VECS], xv[PF_VECS];
	for (int j = 0; j < PF_VECS; j++) {
		nv[j] = v8_load(np + j * PF_LANES);
		xv[j] = (v8f){ 0 };
	}
	for (int k = 0; k < K; k++) {
		float gk = (float)(ll[k] / sum);
		if (gk < 1e-6f)
			continue;
		for (int j = 0; j < PF_VECS; j++) {
			size_t o = (size_t)k * D + (size_t)j * PF_LANES;
			nv[j] += gk * v8_load(f->innov + o);
			xv[j] += gk * v8_load(f->xk + o);
		}
	}
	for (int j = 0; j < PF_VECS; j++) {
		v8_store(nn + j * PF_LANES, nv[j]);
		v8_store(xo + j * PF_LANES, xv[j]);
	}
	return top + log(sum);
}

static double particle_step_base(struct pf *f, const float *y, const float *np, float *nn, float *xo)
{
	return particle_step_body(f, y, np, nn, xo);
}

#ifdef CPU_X86_SIMD
__attribute__((target("avx2")))
static double particle_step_avx2(struct pf *f, const float *y, const float *np, float *nn, float *xo)
{
	return particle_step_body(f, y, np, nn, xo);
}
#endif

static double (*particle_step)(struct pf *, const float *, const float *, float *, float *) = particle_step_base;

__attribute__((constructor)) static void pf_cpu_init(void)
{
#ifdef CPU_X86_SIMD
	if (cpu_has_avx2())
		particle_step = particle_step_avx2;
#endif
}

/* Systematic resampling: P equally spaced pointers into the cumulative
 * weights, one uniform offset. */
static void resample(struct pf *f, const double *w)
{
	const int P = f->P, D = PF_BANDS;
	float *n2 = f->xhat;  /* scratch: xhat is recomputed every frame */
	float *nb2 = f->nb2;
	double u = rng_uniform(&f->rng) / P, c = w[0];
	int j = 0;
	for (int i = 0; i < P; i++) {
		double target = u + (double)i / P;
		while (c < target && j < P - 1)
			c += w[++j];
		memcpy(n2 + i * D, f->n + j * D, sizeof(float) * D);
		memcpy(nb2 + i * D, f->nbar + j * D, sizeof(float) * D);
	}
	memcpy(f->n, n2, sizeof(float) * (size_t)P * D);
	memcpy(f->nbar, nb2, sizeof(float) * (size_t)P * D);
	for (int i = 0; i < P; i++)
		f->logw[i] = 0;
}

static void pf_init(struct pf *f, const struct gmm *g, const struct pf_options *o,
                    const float *y, size_t nframes)
{
	const int D = PF_BANDS;
	memset(f, 0, sizeof *f);
	f->P = o->particles;
	f->K = g->k;
	f->g = g;
	f->walk_var = o->walk_sd * o->walk_sd;
	f->beta = o->polyak;
	f->rho = o->anchor;
	f->rng.s = o->seed * 0x2545F4914F6CDD1DULL + 12345;
	size_t PD = (size_t)f->P * D, KD = (size_t)f->K * D;
	f->n = xmalloc(sizeof(float) * PD);
	f->nbar = xmalloc(sizeof(float) * PD);
	f->nnew = xmalloc(sizeof(float) * PD);
	f->xhat = xmalloc(sizeof(float) * PD);
	f->nb2 = xmalloc(sizeof(float) * PD);
	f->logw = xcalloc((size_t)f->P, sizeof(double));
	f->w = xmalloc(sizeof(double) * (size_t)f->P);
	f->z = xmalloc(sizeof(float) * (PD + 2 * PF_LANES));
	f->noise_var = xmalloc(sizeof(float) * D);
	f->vn = xmalloc(sizeof(float) * D);
	f->mu = xmalloc(sizeof(float) * KD);
	f->emu = xmalloc(sizeof(float) * KD);
	f->var = xmalloc(sizeof(float) * KD);
	f->logc = xmalloc(sizeof(float) * (size_t)f->K);
	f->ll = xmalloc(sizeof(double) * (size_t)f->K);
	f->innov = xmalloc(sizeof(float) * KD);
	f->xk = xmalloc(sizeof(float) * KD);
	for (size_t i = 0; i < KD; i++) {
		f->mu[i] = (float)g->mean[i];
		f->var[i] = (float)g->var[i];
		f->emu[i] = (float)exp(-g->mean[i]);
	}
	/* the likelihood's normaliser is formed per frame from vy; only the
	 * mixture weight and the 2 pi factor stay constant */
	for (int k = 0; k < f->K; k++)
		f->logc[k] = (float)(log(g->weight[k]) - 0.5 * D * log(2 * M_PI));

	/* start: mean and variance of the quietest 10% of the frames */
	double mean[PF_BANDS] = { 0 }, m2[PF_BANDS] = { 0 };
	size_t *idx = xmalloc(sizeof(size_t) * (nframes ? nframes : 1));
	double *energy = xmalloc(sizeof(double) * (nframes ? nframes : 1));
	for (size_t t = 0; t < nframes; t++) {
		energy[t] = 0;
		for (int d = 0; d < D; d++)
			energy[t] += exp(y[t * D + d]);
	}
	size_t use = quietest_frames(energy, nframes, 0.1, idx);
	for (size_t i = 0; i < use; i++)
		for (int d = 0; d < D; d++)
			mean[d] += y[idx[i] * D + d] / (double)use;
	for (size_t i = 0; i < use; i++)
		for (int d = 0; d < D; d++)
			m2[d] += pow(y[idx[i] * D + d] - mean[d], 2) / (double)use;
	free(idx);
	free(energy);
	for (int d = 0; d < D; d++) {
		f->noise_var[d] = (float)fmin(fmax(m2[d], 0.02), 1.0);
		f->vn[d] = (float)f->walk_var + f->noise_var[d];
	}
	normals(&f->rng, f->z, PD);
	for (size_t j = 0; j < PD; j++)
		f->n[j] = f->nbar[j] = (float)(mean[j % D] + o->walk_sd * f->z[j]);
}

static void pf_free(struct pf *f)
{
	free(f->n); free(f->nbar); free(f->nnew); free(f->xhat); free(f->nb2); free(f->logw); free(f->w); free(f->z);
	free(f->noise_var); free(f->vn); free(f->mu); free(f->var); free(f->emu); free(f->logc); free(f->ll);
	free(f->innov); free(f->xk);
}

/* One frame: move, weigh, update, average, resample; the estimates of the
 * noise and the clean speech go to nhat and xhat (PF_BANDS each). */
static void pf_frame(struct pf *f, const float *y, const double *anchor, double *nhat, double *xhat)
{
	const int P = f->P, D = PF_BANDS;
	float np[PF_BANDS];
	double *w = f->w;
	const float rho = (float)f->rho, sd = (float)sqrt(f->walk_var);
	normals(&f->rng, f->z, (size_t)P * D);
	for (int i = 0; i < P; i++) {
		for (int d = 0; d < D; d++) {
			float nb = f->nbar[i * D + d];
			np[d] = nb + rho * ((float)anchor[d] - nb) + sd * f->z[i * D + d];
		}
		f->logw[i] += particle_step(f, y, np, f->nnew + i * D, f->xhat + i * D);
	}
	double top = -INFINITY, sum = 0, sum2 = 0;
	for (int i = 0; i < P; i++)
		if (f->logw[i] > top)
			top = f->logw[i];
	for (int i = 0; i < P; i++)
		sum += (w[i] = exp(f->logw[i] - top));
	for (int i = 0; i < P; i++) {
		w[i] /= sum;
		sum2 += w[i] * w[i];
		f->logw[i] = log(w[i] + 1e-300);
	}
	for (int d = 0; d < D; d++)
		nhat[d] = xhat[d] = 0;
	for (int i = 0; i < P; i++)
		for (int d = 0; d < D; d++) {
			nhat[d] += w[i] * f->nnew[i * D + d];
			xhat[d] += w[i] * f->xhat[i * D + d];
		}
	/* Polyak averaging of each particle's noise, fed back into the next
	 * frame's transition */
	float b = (float)f->beta;
	for (size_t j = 0; j < (size_t)P * D; j++) {
		f->n[j] = f->nnew[j];
		f->nbar[j] += b * (f->nnew[j] - f->nbar[j]);
	}
	if (1.0 / sum2 < 0.5 * P)
		resample(f, w);
}

/* Run the filter over the T frames of y: a burn-in over the first second
 * (the start, from the quietest frames, is biased low), then again over
 * every frame from where it got to; with nb and xb, then on from the last
 * frame back to the first (the backward sweep starts from all that the
 * forward one learnt).  Per frame t the posterior means of the noise and of
 * the clean speech go to nf and xf (forward) and nb and xb (backward), T x
 * PF_BANDS each; noise_var receives the filter's intrinsic noise variance. */
/* The forward sweep's estimates into nf, xf; with both (the default), the
 * backward sweep's replace them per frame and band where its noise
 * estimate is the larger (the smoother, pf_run). */
static void pf_track(const struct gmm *g, const struct pf_options *o, const float *y, size_t T,
                     float *nf, float *xf, bool both, float *noise_var)
{
	const int D = PF_BANDS;
	struct pf f;
	pf_init(&f, g, o, y, T);
	double power[PF_BANDS], anchor[PF_BANDS], nh[PF_BANDS], xh[PF_BANDS];
	struct minstat ms;
	for (int d = 0; d < D; d++) {
		power[d] = exp(f.nbar[d]);
		noise_var[d] = f.noise_var[d];
	}
	minstat_init(&ms, D, power, MINSTAT_SUBLEN);
	size_t burn = T < PF_BURN_IN ? T : PF_BURN_IN;
	for (int pass = 0; pass < (both ? 3 : 2); pass++)
	for (size_t i = 0; i < (pass ? T : burn); i++) {
		size_t t = pass == 2 ? T - 1 - i : i;
		for (int d = 0; d < D; d++)
			power[d] = exp(y[t * D + d]);
		minstat_update(&ms, power, anchor);
		for (int d = 0; d < D; d++)
			anchor[d] = log(anchor[d]);
		pf_frame(&f, y + t * D, anchor, nh, xh);
		if (!pass)
			continue;
		for (int d = 0; d < D; d++)
			if (pass == 1 || (float)nh[d] > nf[t * D + d]) {
				nf[t * D + d] = (float)nh[d];
				xf[t * D + d] = (float)xh[d];
			}
	}
	minstat_free(&ms);
	pf_free(&f);
}

/* The estimates when the noise is known (pf_denoise_known_noise): n^ the
 * noise's log band power averaged over +-o->known_span frames (in power), its
 * variance 0, and x^ the prior's MMSE clean estimate given n^: one
 * particle at n^ through the particles' own step (particle_step), the
 * noise's uncertainty in the observation variance set to PF_KNOWN_VAR. */
static const double PF_KNOWN_VAR = 0.3;

static void known_noise_estimates(const struct gmm *g, const struct pf_options *o, const float *y,
                                  const float *noise, size_t count, size_t T, float *nf, float *xf, float *noise_var)
{
	const int D = PF_BANDS;
	size_t TN;
	float *smoothed = pf_logmel_smoothed(noise, count, o->known_span, &TN);
	memcpy(nf, smoothed, sizeof(float) * D * T);  /* TN == T: the same count of samples */
	free(smoothed);
	struct pf_options one = *o;
	one.particles = 1;
	struct pf f;
	pf_init(&f, g, &one, y, T);
	float updated[PF_BANDS];   /* the step's noise update: unused, the noise is known */
	for (int d = 0; d < D; d++) {
		f.vn[d] = (float)PF_KNOWN_VAR;
		noise_var[d] = 0;
	}
	for (size_t t = 0; t < T; t++)
		particle_step(&f, y + t * D, nf + t * D, updated, xf + t * D);
	pf_free(&f);
}

/* pf_denoise and pf_denoise_known_noise: the estimates of the noise and
 * the clean speech, from the filter or (noise given) from the known noise,
 * then the gain, the look-ahead, the floor and the synthesis. */
/* The Wiener gain of frame t and band d from the estimates: S / (S + N),
 * the noise power exp(n^ + var), n^ being a mean of log powers (log-normal
 * mean correction, with margin). */
static double wiener_gain(const float *nf, const float *xf, const float *noise_var, size_t t, int d)
{
	double npow = exp(nf[t * PF_BANDS + d] + noise_var[d]), xpow = exp(xf[t * PF_BANDS + d]);
	return xpow / (xpow + npow);
}

static void pf_run(struct stft_take *k, struct audio_writer *out, const float *noise, const struct gmm *g,
                   const struct pf_options *o, struct pf_estimates *est)
{
	if (g->dim != PF_BANDS)
		die("the clean-speech GMM has dimension %d, the denoiser needs %d", g->dim, PF_BANDS);
	struct stft s;
	struct melbank mb;
	size_t T;
	stft_init(&s, PF_FRAME, PF_HOP, PF_NFFT);
	float *y = front_end(k, &s, &mb, &T);
	size_t count = k->count;
	double *fsnr = xmalloc(sizeof(double) * (T ? T : 1));
	size_t TD = PF_BANDS * (T ? T : 1);
	float *nf = xmalloc(sizeof(float) * TD), *xf = xmalloc(sizeof(float) * TD);
	float noise_var[PF_BANDS];
	if (noise)
		known_noise_estimates(g, o, y, noise, count, T, nf, xf, noise_var);
	else
		/* the smoother: each sweep lags a change of the noise on its own
		 * side, and a lagging sweep underestimates the noise (the extra
		 * power is taken for speech) while an overestimate is soon
		 * corrected (y cannot fall below the noise): per frame and band the
		 * larger of the two noise estimates, with that sweep's clean
		 * estimate. */
		pf_track(g, o, y, T, nf, xf, o->smooth, noise_var);
	/* fsnr: each frame's clean-to-noise ratio in dB */
	for (size_t t = 0; t < T; t++) {
		double se = 0, ne = 0;
		for (int d = 0; d < PF_BANDS; d++) {
			se += exp(xf[t * PF_BANDS + d]);
			ne += exp(nf[t * PF_BANDS + d] + noise_var[d]);
		}
		fsnr[t] = 10 * log10((se + 1e-30) / (ne + 1e-30));
	}
	if (est) {
		est->nframes = T;
		est->observed = y;  /* handed over: y is not read past this point */
		y = NULL;
	}
	free(y);
	/* the floor: shallow (speech_floor) within 1.5 s of speech, so that weak
	 * parts of speech and the pauses of an utterance keep their shape for the
	 * aligner (deep suppression there costs alignment accuracy); deep (floor)
	 * in longer stretches where the estimates say there is only noise */
	double *smooth = xmalloc(sizeof(double) * (T ? T : 1));
	for (size_t t = 0; t < T; t++) {
		/* mean over +-50 ms first: single frames of noise can look like speech */
		double sum = 0;
		size_t n = 0;
		for (size_t u = t > PF_SMOOTH ? t - PF_SMOOTH : 0; u < T && u <= t + PF_SMOOTH; u++, n++)
			sum += fsnr[u];
		smooth[t] = sum / (double)n;
	}
	/* frame by frame: the spectrum again (the take read again), the gain
	 * applied, overlap-added (in place, or into out) */
	float *bins = xmalloc(sizeof(float) * (size_t)s.nbins);
	double band[PF_BANDS];
	stft_take_rewind(k, out);
	for (size_t t = 0; t < T; t++) {
		double top = -INFINITY;
		for (size_t u = t > PF_CONTEXT ? t - PF_CONTEXT : 0; u < T && u <= t + PF_CONTEXT; u++)
			top = fmax(top, smooth[u]);
		/* presence: 1 near speech, 0 in stretches of noise only */
		double presence = fmin(fmax((top - PF_NOISE_SNR) / (PF_SPEECH_SNR - PF_NOISE_SNR), 0), 1);
		double gmin = pow(10.0, (o->floor_db + presence * (o->speech_floor_db - o->floor_db)) / 20.0);
		/* the share of the input passed on unsuppressed (--mix), near speech */
		double keep = presence * o->raw_mix;
		for (int d = 0; d < PF_BANDS; d++) {
			/* the look-ahead: the largest gain of this frame and the next
			 * o->lookahead ones.  The gain rises before a vowel's onset
			 * rather than with it: its first, weak frames, whose noise
			 * estimate the speech already lifts, are not taken down with
			 * the noise (the aligner placed such onsets late) */
			double gain = wiener_gain(nf, xf, noise_var, t, d);
			for (size_t u = t + 1; u < T && u <= t + (size_t)o->lookahead; u++)
				gain = fmax(gain, wiener_gain(nf, xf, noise_var, u, d));
			band[d] = fmax(gain, gmin);
			band[d] = keep + (1 - keep) * band[d];
		}
		melbank_to_bins(&mb, band, bins);
		if (!stft_take_analyze(k, &s, t))
			die("the audio changed while it was read");
		float complex *X = s.spec;
		for (int b = 0; b < s.nbins; b++)
			X[b] *= bins[b];
		stft_take_synthesize(k, &s, t);
	}
	stft_take_finish(k, &s);
	if (est) {
		est->noise = nf;
		est->clean = xf;
	} else {
		free(nf);
		free(xf);
	}
	free(bins);
	free(fsnr);
	free(smooth);
	melbank_free(&mb);
	stft_free(&s);
}

void pf_denoise(float *x, size_t count, const struct gmm *g, const struct pf_options *o,
                struct pf_estimates *est)
{
	struct stft_take k;
	stft_take_array(&k, x, count);
	pf_run(&k, NULL, NULL, g, o, est);
}

void pf_denoise_stream(struct audio_stream *in, struct audio_writer *out, const struct gmm *g,
                       const struct pf_options *o, struct pf_estimates *est)
{
	struct stft_take k;
	stft_take_stream(&k, PF_FRAME, in);
	pf_run(&k, out, NULL, g, o, est);
}

void pf_denoise_known_noise(float *x, const float *noise, size_t count, const struct gmm *g,
                            const struct pf_options *o, struct pf_estimates *est)
{
	struct stft_take k;
	stft_take_array(&k, x, count);
	pf_run(&k, NULL, noise, g, o, est);
}
