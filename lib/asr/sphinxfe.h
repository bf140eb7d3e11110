/* sphinxfe.h - the CMU Sphinx front end (sphinxbase/pocketsphinx "fe" and
 * "feat"), so that a Sphinx acoustic model sees the features it was trained
 * on: the settings come from the model's feat.params.
 *
 * Per frame (sphinxbase fe_sigproc.c): samples on the 16-bit integer scale,
 * pre-emphasis y[n] = x[n] - alpha x[n-1] (x[-1] = 0), a Hamming window of
 * wlen*rate samples (0.025625 s = 410 at 16 kHz) every rate/frate samples,
 * zero-padded to nfft (the smallest power of two that holds the window),
 * power spectrum, Sphinx's own triangular mel filters (mel = 2595
 * log10(1 + f/700) between lowerf and upperf, nfilt filters, edges rounded
 * to DFT points, unit area: not HTK's, see sphinxfe.c), ln(energy + 1e-4),
 * DCT (-transform legacy, dct or htk), sine lifter 1 + L/2 sin(pi i/L).
 * Frames: one per shift while a whole window fits, plus the last partial
 * window zero-padded, as fe_end_utt does.
 * Then (feat.c): cepstral mean normalisation over the utterance (-cmn batch;
 * "current" and "live" are treated as batch since the whole utterance is at
 * hand), optional variance normalisation, and the 1s_c_d_dd vector
 * [c, c[t+2]-c[t-2], (c[t+3]-c[t-1]) - (c[t+1]-c[t-3])], with the first and
 * last frames replicated at the edges.
 */
#ifndef IFACE_SPHINXFE_H
#define IFACE_SPHINXFE_H

#include <stdbool.h>
#include <stddef.h>

enum sphinx_transform { SPHINX_DCT_LEGACY, SPHINX_DCT_II, SPHINX_DCT_HTK };
enum sphinx_cmn { SPHINX_CMN_NONE, SPHINX_CMN_BATCH };
enum { SPHINX_MAX_CEP = 40 };

/* What feat.params may say; sphinx_feparams_default fills sphinxbase's
 * defaults (which feat.params then overrides). */
struct sphinx_feparams {
	int rate;               /* -samprate, Hz */
	int frate;              /* -frate, frames per second */
	double wlen;            /* -wlen, seconds */
	int nfft;               /* -nfft, 0 = automatic */
	int nfilt;              /* -nfilt */
	double lowerf, upperf;  /* -lowerf, -upperf, Hz */
	int ncep;               /* -ncep */
	int lifter;             /* -lifter, 0 = none */
	double alpha;           /* -alpha, pre-emphasis */
	bool unit_area;         /* -unit_area */
	bool round_filters;     /* -round_filters */
	bool doublebw;          /* -doublebw */
	bool remove_dc;         /* -remove_dc */
	bool dither;            /* -dither: add 1 to a quarter of the samples
	                           (fe_sigproc.c; the same pseudo-random
	                           sequence every utterance, so results repeat) */
	enum sphinx_transform transform;
	char feat[32];          /* -feat: only 1s_c_d_dd is produced */
	enum sphinx_cmn cmn;
	bool varnorm;
	char agc[16];           /* -agc: only "none" */
	char svspec[64];        /* -svspec, "" = one stream */
};

void sphinx_feparams_default(struct sphinx_feparams *p);
/* Read feat.params ("-name value" pairs, blank-separated, any layout) into
 * p (which holds the defaults).  Unknown names are ignored; a bad value
 * dies naming the file and line (exit 2). */
void sphinx_feparams_read(struct sphinx_feparams *p, const char *path);
/* NULL when this front end can produce what p asks for, else why not
 * (a static string). */
const char *sphinx_feparams_unsupported(const struct sphinx_feparams *p);
/* Feature vector size: 3 * ncep for 1s_c_d_dd. */
int sphinx_feat_dim(const struct sphinx_feparams *p);

/* A front end ready to run: filterbank, window, DCT and FFT plan, built
 * once (the FFTW plan is made here, not per utterance).  warp is a vocal
 * tract length factor with HTK's meaning: the filterbank moves to f/warp
 * (warp < 1 for children's voices); 1.0 is none. */
struct sphinx_fe;
struct sphinx_fe *sphinx_fe_new(const struct sphinx_feparams *p, double warp);
void sphinx_fe_free(struct sphinx_fe *fe);
int sphinx_fe_shift(const struct sphinx_fe *fe);     /* samples */
int sphinx_fe_window(const struct sphinx_fe *fe);    /* samples */
/* Number of frames for n samples (0 for none). */
size_t sphinx_fe_nframes(const struct sphinx_fe *fe, size_t nsamples);

/* Cepstra of samples (mono at p->rate, on the 16-bit scale as
 * sphinxbase reads int16, like mfcc.h's): returns nframes *
 * ncep values (malloc'd), *nframes set; no normalisation. */
float *sphinx_fe_cepstra(struct sphinx_fe *fe, const float *samples, size_t n, size_t *nframes);
/* The model's features: cepstra, CMN (and varnorm), 1s_c_d_dd.  Returns
 * nframes * sphinx_feat_dim values (malloc'd). */
float *sphinx_fe_features(struct sphinx_fe *fe, const float *samples, size_t n, size_t *nframes);
/* The normalisation and dynamic part alone, on cepstra (changed in place by
 * CMN): returns nframes * 3 * ncep values. */
float *sphinx_cep_to_feat(const struct sphinx_feparams *p, float *cep, size_t nframes);

#endif
