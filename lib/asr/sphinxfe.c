/* sphinxfe.c - the CMU Sphinx front end (see sphinxfe.h).
 *
 * The mel filterbank lives here rather than in melbank.c: Sphinx's filters
 * are not HTK's.  Each Sphinx filter is its own triangle between edges
 * rounded to DFT points, scaled to unit area, so that a bin's weights to its
 * two channels do not add up to one, and with -doublebw a bin feeds up to
 * four channels; melbank's representation (each bin split between the
 * channel below and the one above, weights w and 1 - w) cannot hold that,
 * and widening it would put a branch into HTK's exact inner loop.  So this
 * is a small sparse matrix (first bin, width, weights per filter), built
 * the way sphinxbase's fe_build_melfilters builds it, in float arithmetic
 * where sphinxbase uses float, so that edges round to the same bins.
 */
#include "asr/sphinxfe.h"

#include <fftw3.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/textin.h"

void sphinx_feparams_default(struct sphinx_feparams *p)
{
	memset(p, 0, sizeof *p);
	p->rate = 16000;
	p->frate = 100;
	p->wlen = 0.025625;
	p->nfft = 0;
	p->nfilt = 40;
	p->lowerf = 133.33334;
	p->upperf = 6855.4976;
	p->ncep = 13;
	p->lifter = 0;
	p->alpha = 0.97;
	p->unit_area = true;
	p->round_filters = true;
	p->transform = SPHINX_DCT_LEGACY;
	strcpy(p->feat, "1s_c_d_dd");
	p->cmn = SPHINX_CMN_BATCH;
	strcpy(p->agc, "none");
}

static bool parse_bool(const char *v, bool *out)
{
	if (!strcmp(v, "yes") || !strcmp(v, "true") || !strcmp(v, "1")) { *out = true; return true; }
	if (!strcmp(v, "no") || !strcmp(v, "false") || !strcmp(v, "0")) { *out = false; return true; }
	return false;
}

static bool copy_word(char *dst, size_t cap, const char *v)
{
	if (strlen(v) >= cap)
		return false;
	strcpy(dst, v);
	return true;
}

/* Set one parameter; false when the value is bad. */
static bool set_param(struct sphinx_feparams *p, const char *name, const char *v)
{
	double d;
	long l;
	if (!strcmp(name, "-samprate"))
		return parse_double(v, &d) && d >= 1000 && d <= 192000 && (p->rate = (int)d, true);
	if (!strcmp(name, "-frate"))
		return parse_long(v, &l) && l >= 1 && l <= 1000 && (p->frate = (int)l, true);
	if (!strcmp(name, "-wlen"))
		return parse_double(v, &p->wlen) && p->wlen > 0 && p->wlen < 1;
	if (!strcmp(name, "-nfft"))
		return parse_long(v, &l) && l >= 0 && l <= 65536 && (p->nfft = (int)l, true);
	if (!strcmp(name, "-nfilt"))
		return parse_long(v, &l) && l >= 1 && l <= 256 && (p->nfilt = (int)l, true);
	if (!strcmp(name, "-lowerf"))
		return parse_double(v, &p->lowerf) && p->lowerf >= 0;
	if (!strcmp(name, "-upperf"))
		return parse_double(v, &p->upperf) && p->upperf > 0;
	if (!strcmp(name, "-ncep"))
		return parse_long(v, &l) && l >= 1 && l <= SPHINX_MAX_CEP && (p->ncep = (int)l, true);
	if (!strcmp(name, "-lifter"))
		return parse_long(v, &l) && l >= 0 && l <= 1000 && (p->lifter = (int)l, true);
	if (!strcmp(name, "-alpha"))
		return parse_double(v, &p->alpha) && p->alpha >= 0 && p->alpha < 1;
	if (!strcmp(name, "-unit_area"))
		return parse_bool(v, &p->unit_area);
	if (!strcmp(name, "-round_filters"))
		return parse_bool(v, &p->round_filters);
	if (!strcmp(name, "-doublebw"))
		return parse_bool(v, &p->doublebw);
	if (!strcmp(name, "-dither"))
		return parse_bool(v, &p->dither);
	if (!strcmp(name, "-remove_dc"))
		return parse_bool(v, &p->remove_dc);
	if (!strcmp(name, "-varnorm"))
		return parse_bool(v, &p->varnorm);
	if (!strcmp(name, "-transform")) {
		if (!strcmp(v, "legacy")) p->transform = SPHINX_DCT_LEGACY;
		else if (!strcmp(v, "dct")) p->transform = SPHINX_DCT_II;
		else if (!strcmp(v, "htk")) p->transform = SPHINX_DCT_HTK;
		else return false;
		return true;
	}
	if (!strcmp(name, "-cmn")) {
		if (!strcmp(v, "none")) p->cmn = SPHINX_CMN_NONE;
		else if (!strcmp(v, "batch") || !strcmp(v, "current") || !strcmp(v, "live") || !strcmp(v, "prior"))
			p->cmn = SPHINX_CMN_BATCH;
		else return false;
		return true;
	}
	if (!strcmp(name, "-feat"))
		return copy_word(p->feat, sizeof p->feat, v);
	if (!strcmp(name, "-agc"))
		return copy_word(p->agc, sizeof p->agc, v);
	if (!strcmp(name, "-svspec"))
		return copy_word(p->svspec, sizeof p->svspec, v);
	return true;   /* -model, -cmninit, -dither and the like: no effect here */
}

void sphinx_feparams_read(struct sphinx_feparams *p, const char *path)
{
	struct textin in;
	textin_open(&in, path);
	char *line, *f[64];
	while ((line = textin_next(&in))) {
		int n = split_fields(line, f, 63);
		if (n > 63)
			die_input(in.name, in.line, "too many fields");
		if (n > 0 && f[0][0] == '#')
			continue;
		for (int i = 0; i < n; i += 2) {
			if (f[i][0] != '-')
				die_input(in.name, in.line, "expected a -name, found \"%s\"", f[i]);
			if (i + 1 >= n)
				die_input(in.name, in.line, "%s has no value", f[i]);
			if (!set_param(p, f[i], f[i + 1]))
				die_input(in.name, in.line, "bad value for %s: \"%s\"", f[i], f[i + 1]);
		}
	}
	textin_close(&in);
	if (p->upperf <= p->lowerf)
		die_input(path, 0, "-upperf (%g) is not above -lowerf (%g)", p->upperf, p->lowerf);
}

const char *sphinx_feparams_unsupported(const struct sphinx_feparams *p)
{
	if (strcmp(p->feat, "1s_c_d_dd"))
		return "only the 1s_c_d_dd feature type is supported";
	if (strcmp(p->agc, "none"))
		return "automatic gain control (-agc) is not supported";
	if (p->upperf > p->rate / 2.0)
		return "-upperf is above half the sampling rate";
	if ((size_t)(p->wlen * p->rate + 0.5) < (size_t)(p->rate / p->frate + 0.5))
		return "the window is shorter than the frame shift";
	if (p->nfft && p->nfft < (int)(p->wlen * p->rate + 0.5))
		return "-nfft is smaller than the window";
	return NULL;
}

int sphinx_feat_dim(const struct sphinx_feparams *p) { return 3 * p->ncep; }

/* FFTW's planner is not thread-safe: plans are made and destroyed under
 * this lock (fftwf_execute is safe). */
static pthread_mutex_t plan_lock = PTHREAD_MUTEX_INITIALIZER;

struct sphinx_fe {
	struct sphinx_feparams p;
	int shift, window, nfft;
	float *hamming;                 /* window values */
	int *fstart, *fwidth, *foff;    /* per filter: first bin, width, offset in coef */
	float *coef;
	double *dct;                    /* ncep * nfilt */
	double lifter[SPHINX_MAX_CEP];
	float *frame;                   /* nfft */
	fftwf_complex *spec;            /* nfft/2 + 1 */
	fftwf_plan plan;
};

static float sph_mel(float hz) { return (float)(2595.0 * log10(1.0 + hz / 700.0)); }
static float sph_melinv(float mel) { return (float)(700.0 * (pow(10.0, mel / 2595.0) - 1.0)); }

/* Filter edges in Hz: left, centre, right of filter i (fe_build_melfilters). */
static void filter_edges(const struct sphinx_fe *fe, double warp, int i, float melmin, float melbw, float fftfreq,
                         float *freqs)
{
	for (int j = 0; j < 3; j++) {
		float m = fe->p.doublebw ? (float)(i + j * 2) * melbw + melmin : (float)(i + j) * melbw + melmin;
		float hz = (float)(sph_melinv(m) / warp);
		if (fe->p.round_filters)
			hz = (float)(int)(hz / fftfreq + 0.5f) * fftfreq;
		freqs[j] = hz;
	}
}

static void build_filters(struct sphinx_fe *fe, double warp)
{
	int nf = fe->p.nfilt, half = fe->nfft / 2;
	/* VTLN: the whole bank moves to f / warp (warp < 1 reads a child's
	 * higher formants where an adult's would be), as HTK's WARPFREQ does
	 * in its linear part; filters past half the rate are cut there */
	float melmin = sph_mel((float)fe->p.lowerf), melmax = sph_mel((float)fe->p.upperf);
	float melbw = (melmax - melmin) / (float)(nf + 1);
	if (fe->p.doublebw) {
		melmin -= melbw;
		melmax += melbw;
	}
	float fftfreq = (float)fe->p.rate / (float)fe->nfft;
	fe->fstart = xcalloc((size_t)nf, sizeof(int));
	fe->fwidth = xcalloc((size_t)nf, sizeof(int));
	fe->foff = xcalloc((size_t)nf, sizeof(int));
	fe->coef = xcalloc((size_t)nf * (size_t)(half + 1), sizeof(float));
	int ncoef = 0;
	for (int i = 0; i < nf; i++) {
		float fr[3];
		filter_edges(fe, warp, i, melmin, melbw, fftfreq, fr);
		fe->fstart[i] = -1;
		for (int j = 0; j <= half; j++) {
			float hz = (float)j * fftfreq;
			if (hz < fr[0])
				continue;
			if (hz > fr[2] || j == half) {
				fe->fwidth[i] = j - fe->fstart[i];
				break;
			}
			if (fe->fstart[i] == -1)
				fe->fstart[i] = j;
		}
		if (fe->fstart[i] < 0)
			fe->fstart[i] = 0, fe->fwidth[i] = 0;
		fe->foff[i] = ncoef;
		for (int j = 0; j < fe->fwidth[i]; j++) {
			float hz = (float)(fe->fstart[i] + j) * fftfreq;
			float lo = (hz - fr[0]) / (fr[1] - fr[0]), hi = (fr[2] - hz) / (fr[2] - fr[1]);
			if (fe->p.unit_area) {
				lo *= 2 / (fr[2] - fr[0]);
				hi *= 2 / (fr[2] - fr[0]);
			}
			fe->coef[ncoef++] = lo < hi ? lo : hi;
		}
	}
}

struct sphinx_fe *sphinx_fe_new(const struct sphinx_feparams *p, double warp)
{
	const char *why = sphinx_feparams_unsupported(p);
	if (why)
		die("Sphinx front end: %s", why);
	if (!(warp > 0.5 && warp < 2))
		die("Sphinx front end: warp factor %g out of range", warp);
	struct sphinx_fe *fe = xcalloc(1, sizeof *fe);
	fe->p = *p;
	fe->shift = (int)((double)p->rate / p->frate + 0.5);
	fe->window = (int)(p->wlen * p->rate + 0.5);
	fe->nfft = p->nfft;
	if (!fe->nfft)
		for (fe->nfft = 1; fe->nfft < fe->window; fe->nfft <<= 1) {}
	fe->hamming = xmalloc(sizeof(float) * (size_t)fe->window);
	for (int i = 0; i < fe->window; i++)
		fe->hamming[i] = (float)(0.54 - 0.46 * cos(2 * M_PI * i / (fe->window - 1.0)));
	build_filters(fe, warp);
	int nf = p->nfilt;
	fe->dct = xmalloc(sizeof(double) * (size_t)(p->ncep * nf));
	for (int i = 0; i < p->ncep; i++)
		for (int j = 0; j < nf; j++) {
			double c = cos(M_PI / nf * i * (j + 0.5));
			switch (p->transform) {
			case SPHINX_DCT_LEGACY:   /* fe_spec2cep: beta 0.5 for j = 0 */
				c = i == 0 ? (j == 0 ? 0.5 : 1.0) / nf : c * (j == 0 ? 1 : 2) / (2.0 * nf);
				break;
			case SPHINX_DCT_II:
				c = i == 0 ? sqrt(1.0 / nf) : c * sqrt(2.0 / nf);
				break;
			case SPHINX_DCT_HTK:
				c = i == 0 ? sqrt(2.0 / nf) : c * sqrt(2.0 / nf);
				break;
			}
			fe->dct[i * nf + j] = c;
		}
	for (int i = 0; i < p->ncep; i++)
		fe->lifter[i] = p->lifter ? 1 + p->lifter / 2.0 * sin(i * M_PI / p->lifter) : 1.0;
	fe->frame = fftwf_alloc_real((size_t)fe->nfft);
	fe->spec = fftwf_alloc_complex((size_t)fe->nfft / 2 + 1);
	if (!fe->frame || !fe->spec)
		die("out of memory");
	pthread_mutex_lock(&plan_lock);
	fe->plan = fftwf_plan_dft_r2c_1d(fe->nfft, fe->frame, fe->spec, FFTW_ESTIMATE);
	pthread_mutex_unlock(&plan_lock);
	return fe;
}

void sphinx_fe_free(struct sphinx_fe *fe)
{
	if (!fe)
		return;
	pthread_mutex_lock(&plan_lock);
	fftwf_destroy_plan(fe->plan);
	pthread_mutex_unlock(&plan_lock);
	fftwf_free(fe->frame);
	fftwf_free(fe->spec);
	free(fe->hamming);
	free(fe->fstart);
	free(fe->fwidth);
	free(fe->foff);
	free(fe->coef);
	free(fe->dct);
	free(fe);
}

int sphinx_fe_shift(const struct sphinx_fe *fe) { return fe->shift; }
int sphinx_fe_window(const struct sphinx_fe *fe) { return fe->window; }

size_t sphinx_fe_nframes(const struct sphinx_fe *fe, size_t n)
{
	/* fe_process_frames: a frame per shift while a whole window fits;
	 * fe_end_utt: what is left over (always something) as one more */
	if (n == 0)
		return 0;
	if (n < (size_t)fe->window)
		return 1;
	return 2 + (n - (size_t)fe->window) / (size_t)fe->shift;
}

/* The dither of sample i: 1 for about a quarter of the samples, from a
 * hash of i, so that overlapping frames see the same value. */
static double dither_at(const struct sphinx_feparams *p, size_t i)
{
	if (!p->dither)
		return 0;
	uint32_t h = (uint32_t)i * 2654435761u;
	h ^= h >> 15;
	h *= 0x2c1b3c6du;
	h ^= h >> 12;
	return (h & 3) == 0 ? 1.0 : 0.0;
}

float *sphinx_fe_cepstra(struct sphinx_fe *fe, const float *x, size_t n, size_t *nframes)
{
	size_t T = sphinx_fe_nframes(fe, n);
	int ncep = fe->p.ncep, nf = fe->p.nfilt, half = fe->nfft / 2;
	float *cep = xmalloc(sizeof(float) * (T ? T : 1) * (size_t)ncep);
	double *power = xmalloc(sizeof(double) * (size_t)(half + 1));
	double logmel[256];
	for (size_t t = 0; t < T; t++) {
		size_t start = t * (size_t)fe->shift;
		int len = fe->window;
		if (start + (size_t)len > n)
			len = (int)(n - start);
		/* pre-emphasis, the sample before the frame as the prior (0 at
		 * the start) */
		double prev = start > 0 ? x[start - 1] + dither_at(&fe->p, start - 1) : 0.0;
		for (int i = 0; i < len; i++) {
			double s = x[start + (size_t)i] + dither_at(&fe->p, start + (size_t)i);
			fe->frame[i] = (float)(fe->p.alpha > 0 ? s - fe->p.alpha * prev : s);
			prev = s;
		}
		for (int i = len; i < fe->nfft; i++)
			fe->frame[i] = 0;
		if (fe->p.remove_dc) {
			double mean = 0;
			for (int i = 0; i < fe->window; i++)
				mean += fe->frame[i];
			mean /= fe->window;
			for (int i = 0; i < fe->window; i++)
				fe->frame[i] -= (float)mean;
		}
		for (int i = 0; i < fe->window; i++)
			fe->frame[i] *= fe->hamming[i];
		fftwf_execute(fe->plan);
		for (int k = 0; k <= half; k++) {
			double re = fe->spec[k][0], im = fe->spec[k][1];
			power[k] = re * re + im * im;
		}
		for (int c = 0; c < nf; c++) {
			double e = 0;
			const float *w = fe->coef + fe->foff[c];
			for (int j = 0; j < fe->fwidth[c]; j++)
				e += power[fe->fstart[c] + j] * w[j];
			logmel[c] = log(e + 1e-4);
		}
		float *out = cep + t * (size_t)ncep;
		for (int i = 0; i < ncep; i++) {
			double s = 0;
			const double *d = fe->dct + i * nf;
			for (int j = 0; j < nf; j++)
				s += logmel[j] * d[j];
			out[i] = (float)(s * fe->lifter[i]);
		}
	}
	free(power);
	*nframes = T;
	return cep;
}

float *sphinx_cep_to_feat(const struct sphinx_feparams *p, float *cep, size_t T)
{
	int nc = p->ncep, dim = 3 * nc;
	if (p->cmn == SPHINX_CMN_BATCH && T > 0) {
		for (int i = 0; i < nc; i++) {
			double mean = 0, var = 0;
			for (size_t t = 0; t < T; t++)
				mean += cep[t * (size_t)nc + (size_t)i];
			mean /= (double)T;
			for (size_t t = 0; t < T; t++) {
				float *c = cep + t * (size_t)nc + i;
				*c = (float)(*c - mean);
				var += (double)*c * *c;
			}
			/* cmn.c: varnorm divides by the standard deviation */
			if (p->varnorm && var > 0) {
				double sd = sqrt(var / (double)T);
				for (size_t t = 0; t < T; t++)
					cep[t * (size_t)nc + (size_t)i] = (float)(cep[t * (size_t)nc + (size_t)i] / sd);
			}
		}
	}
	float *feat = xmalloc(sizeof(float) * (T ? T : 1) * (size_t)dim);
	for (size_t t = 0; t < T; t++) {
		/* frame t + k with the first and last frames replicated */
		const float *c[7];
		for (int k = -3; k <= 3; k++) {
			long u = (long)t + k;
			if (u < 0) u = 0;
			if (u >= (long)T) u = (long)T - 1;
			c[k + 3] = cep + (size_t)u * (size_t)nc;
		}
		float *f = feat + t * (size_t)dim;
		for (int i = 0; i < nc; i++) {
			f[i] = c[3][i];
			f[nc + i] = c[5][i] - c[1][i];
			f[2 * nc + i] = (c[6][i] - c[2][i]) - (c[4][i] - c[0][i]);
		}
	}
	return feat;
}

float *sphinx_fe_features(struct sphinx_fe *fe, const float *samples, size_t n, size_t *nframes)
{
	float *cep = sphinx_fe_cepstra(fe, samples, n, nframes);
	float *feat = sphinx_cep_to_feat(&fe->p, cep, *nframes);
	free(cep);
	return feat;
}
