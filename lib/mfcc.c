/* mfcc.c - HTK/Julius-compatible MFCC front end (see mfcc.h).  FFTW's
 * planner is not thread-safe: compute features in one thread. */
#include "mfcc.h"

#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "die.h"
#include "melbank.h"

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

void mfcc_frame_energy(const struct mfcc_config *cfg, const float *samples, size_t n, float *out)
{
	size_t T = frame_count(cfg, n);
	for (size_t t = 0; t < T; t++)
		out[t] = (float)log_energy(samples + t * (size_t)cfg->shift, cfg->window);
}

/* Regression deltas of columns [src, src+len) into [dst, dst+len). */
static void deltas(float *v, size_t T, int stride, int src, int dst, int len, int win)
{
	double B = 0;
	for (int th = 1; th <= win; th++)
		B += th * th;
	for (size_t t = 0; t < T; t++)
		for (int n = 0; n < len; n++) {
			double sum = 0;
			for (int th = 1; th <= win; th++) {
				size_t a = t >= (size_t)th ? t - (size_t)th : 0;
				size_t b = t + (size_t)th < T ? t + (size_t)th : T - 1;
				sum += th * ((double)v[b * stride + src + n] - v[a * stride + src + n]);
			}
			v[t * stride + dst + n] = (float)(sum / (2.0 * B));
		}
}

void mfcc_compute(const struct mfcc_config *cfg, const float *samples, size_t n, struct mfcc_features *out)
{
	memset(out, 0, sizeof *out);
	out->dim = mfcc_dim(cfg);
	if (cfg->own) {
		out->data = cfg->own->hooks->features(cfg->own, samples, n, cfg->warp, &out->nframes);
		return;
	}
	size_t T = frame_count(cfg, n);
	out->nframes = T;
	if (T == 0)
		return;
	int N = cfg->window, nfft = 2;
	while (nfft < N)
		nfft *= 2;
	int B = base_len(cfg), full = B * (1 + !!(cfg->kind & HMM_QUAL_D) + !!(cfg->kind & HMM_QUAL_A));
	float *work = xmalloc(sizeof(float) * T * (size_t)full);
	float *frame = fftwf_malloc(sizeof(float) * (size_t)nfft);
	fftwf_complex *spec = fftwf_malloc(sizeof(fftwf_complex) * (size_t)(nfft / 2 + 1));
	fftwf_plan plan = fftwf_plan_dft_r2c_1d(nfft, frame, spec, FFTW_ESTIMATE);
	float *mag = xmalloc(sizeof(float) * (size_t)(nfft / 2 + 1));
	double *fb = xmalloc(sizeof(double) * (size_t)cfg->nchan);
	double *ham = xmalloc(sizeof(double) * (size_t)N);
	for (int i = 0; i < N; i++)
		ham[i] = 0.54 - 0.46 * cos(2 * M_PI * i / (N - 1));
	double *dct = xmalloc(sizeof(double) * (size_t)cfg->nceps * (size_t)cfg->nchan);
	for (int i = 1; i <= cfg->nceps; i++)
		for (int j = 1; j <= cfg->nchan; j++)
			dct[(i - 1) * cfg->nchan + j - 1] = cos(M_PI * i / cfg->nchan * (j - 0.5));
	double sqrt2var = sqrt(2.0 / cfg->nchan);
	double *lift = xmalloc(sizeof(double) * (size_t)cfg->nceps);
	for (int i = 0; i < cfg->nceps; i++)
		lift[i] = sqrt2var * (cfg->lifter > 0 ? 1.0 + cfg->lifter / 2.0 * sin((i + 1) * M_PI / cfg->lifter) : 1.0);
	struct melbank mb;
	melbank_init_warped(&mb, nfft, cfg->rate, cfg->nchan, cfg->lo_hz, cfg->hi_hz,
	                    cfg->warp, cfg->warp_lower, cfg->warp_upper);

	for (size_t t = 0; t < T; t++) {
		const float *x = samples + t * (size_t)cfg->shift;
		for (int i = 0; i < N; i++)
			frame[i] = x[i];
		if (cfg->zero_mean) {
			double m = 0;
			for (int i = 0; i < N; i++) m += frame[i];
			m /= N;
			for (int i = 0; i < N; i++) frame[i] -= (float)m;
		}
		double energy = cfg->raw_energy ? log_energy(frame, N) : 0;
		for (int i = N - 1; i >= 1; i--)
			frame[i] -= frame[i - 1] * (float)cfg->preemph;
		frame[0] *= (float)(1.0 - cfg->preemph);
		for (int i = 0; i < N; i++)
			frame[i] *= (float)ham[i];
		if (!cfg->raw_energy)
			energy = log_energy(frame, N);
		for (int i = N; i < nfft; i++)
			frame[i] = 0;
		fftwf_execute(plan);
		for (int k = 0; k <= nfft / 2; k++) {
			double p = (double)spec[k][0] * spec[k][0] + (double)spec[k][1] * spec[k][1];
			mag[k] = (float)(cfg->use_power ? p : sqrt(p));
		}
		melbank_apply(&mb, mag, fb);
		for (int j = 0; j < cfg->nchan; j++)
			fb[j] = log(fb[j] < 1.0 ? 1.0 : fb[j]);
		float *v = work + t * (size_t)full;
		for (int i = 0; i < cfg->nceps; i++) {
			double c = 0;
			for (int j = 0; j < cfg->nchan; j++)
				c += fb[j] * dct[i * cfg->nchan + j];
			v[i] = (float)(c * lift[i]);
		}
		int p = cfg->nceps;
		if (cfg->kind & HMM_QUAL_0) {
			double s = 0;
			for (int j = 0; j < cfg->nchan; j++) s += fb[j];
			v[p++] = (float)(s * sqrt2var);
		}
		if (cfg->kind & HMM_QUAL_E)
			v[p++] = (float)energy;
	}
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
	melbank_free(&mb);
	fftwf_destroy_plan(plan);
	fftwf_free(frame);
	fftwf_free(spec);
	free(mag);
	free(fb);
	free(ham);
	free(dct);
	free(lift);
	free(work);
}
