/* tests/unit/sphinx.c - the CMU Sphinx reader and front end on the model
 * Debian's pocketsphinx-en-us ships (skipped when it is not installed):
 * counts read from mdef, means, variances, sendump and transition_matrices;
 * mixture weights that sum to one; triphone lookup; the aligner's view of
 * the model; and the front end against known vectors of a synthetic signal
 * as Debian's own libsphinxbase 3 (0.8+5prealpha: fe_process_utt with the
 * model's feat.params and -remove_noise no, then feat_s2mfc2feat_live with
 * 1s_c_d_dd and batch CMN), called outside this tree for the purpose.
 * Agreement to 1e-3 (FFTW in float; values of order 1-70).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "asr/hmm.h"
#include "asr/sphinxfe.h"
#include "asr/sphinxmodel.h"
#include "util/clock.h"

#define MODEL "/usr/share/pocketsphinx/model/en-us/en-us"

/* the test signal: a triangle wave and LCG noise, integers, 4000 samples */
static float *test_signal(int n)
{
	float *x = malloc(sizeof(float) * (size_t)n);
	unsigned lcg = 12345;
	for (int i = 0; i < n; i++) {
		lcg = (lcg * 1103515245u + 12345u) & 0x7fffffff;
		x[i] = (float)(40 * (abs((i * 3) % 400 - 200) - 100) + (int)((lcg >> 8) % 2001) - 1000);
	}
	return x;
}

static const struct { int frame; float v[13]; } want_cep[] = {
	{ 0, { 67.99593f, -15.15178f, 3.19080f, 4.37084f, 2.23318f, -0.58458f, 6.04283f, 8.60926f,
	      -1.81300f, -11.94852f, -6.16852f, 7.97639f, 0.47403f } },
	{ 11, { 67.10873f, -16.31611f, 1.65090f, -1.49900f, 5.82863f, 3.25420f, -1.78893f, 4.52580f,
	      19.12342f, 17.14525f, 3.48502f, 0.43466f, -1.11285f } },
	{ 23, { 68.40859f, -13.70111f, 0.55789f, 0.58504f, 9.83832f, 7.51708f, 3.41328f, 0.16634f,
	      9.12239f, 0.53776f, -2.76556f, -2.53828f, -6.31481f } },
};
static const struct { int frame; float v[39]; } want_feat[] = {
	{ 5, { -0.09401f, -1.82417f, -0.20551f, 3.47671f, 5.43018f, 0.40601f, -6.60785f, -0.96709f,
	      -1.28939f, -3.09862f, 6.12732f, -3.03505f, 4.03480f, -0.21732f, 1.25020f, -2.03044f,
	      -3.53067f, 4.97281f, 0.14189f, 5.31821f, -0.56044f, 1.28266f, -6.13256f, -12.66512f,
	      -2.76303f, 0.28733f, 1.27443f, -2.36678f, -7.09558f, 4.32822f, 0.31295f, 11.60979f,
	      10.64393f, -7.73456f, -0.02288f, 6.58737f, -8.81671f, -4.39700f, 8.12278f } },
	{ 23, { 0.34502f, 1.40632f, -2.19133f, -1.30044f, 4.69612f, 2.57871f, 0.21200f, -1.94810f,
	      7.41787f, 0.81201f, -2.13719f, -1.98817f, -6.31404f, 0.40205f, -0.35621f, -2.80719f,
	      -0.89759f, 3.35365f, 3.19831f, 3.89021f, -2.56572f, 11.09232f, 2.82145f, -3.44688f,
	      -0.35046f, -7.37591f, -0.89411f, -2.57416f, -0.24289f, -1.93253f, 5.41399f, 4.51185f,
	      -7.03356f, 9.68734f, 9.60888f, -1.62230f, -3.99547f, 13.04567f, -1.76979f } },
};

static double max_diff(const float *a, const float *b, int n)
{
	double d = 0;
	for (int i = 0; i < n; i++)
		if (fabs(a[i] - b[i]) > d) d = fabs(a[i] - b[i]);
	return d;
}

static void front_end(const struct sphinx_feparams *p)
{
	float *x = test_signal(4000);
	struct sphinx_fe *fe = sphinx_fe_new(p, 1.0);
	CHECK("fe: window 410 samples, shift 160", sphinx_fe_window(fe) == 410 && sphinx_fe_shift(fe) == 160);
	size_t T;
	float *cep = sphinx_fe_cepstra(fe, x, 4000, &T);
	CHECK("fe: 24 frames of 4000 samples (as fe_process_utt + fe_end_utt)", T == 24);
	double d = 0;
	for (size_t i = 0; i < sizeof want_cep / sizeof *want_cep; i++)
		d = fmax(d, max_diff(cep + (size_t)want_cep[i].frame * 13, want_cep[i].v, 13));
	CHECK("fe: cepstra as libsphinxbase's (frames 0, 11, 23 within 1e-3)", d < 1e-3);
	float *feat = sphinx_fe_features(fe, x, 4000, &T);
	d = 0;
	for (size_t i = 0; i < sizeof want_feat / sizeof *want_feat; i++)
		d = fmax(d, max_diff(feat + (size_t)want_feat[i].frame * 39, want_feat[i].v, 39));
	CHECK("fe: 1s_c_d_dd with batch CMN as libsphinxbase's (frames 5, 23 within 1e-3)", T == 24 && d < 1e-3);
	double mean0 = 0;
	for (size_t t = 0; t < T; t++)
		mean0 += feat[t * 39];
	CHECK("fe: CMN leaves c0 with mean 0", fabs(mean0 / (double)T) < 1e-4);
	free(feat);
	free(cep);
	sphinx_fe_free(fe);
	struct sphinx_fe *warped = sphinx_fe_new(p, 0.88);
	cep = sphinx_fe_cepstra(warped, x, 4000, &T);
	CHECK("fe: a warp factor changes the cepstra", max_diff(cep, want_cep[0].v, 13) > 0.1);
	free(cep);
	sphinx_fe_free(warped);
	free(x);
}

/* pocketsphinx-testdata's an4_ci_cont: the text mdef, a continuous model
 * (one gaussian a state) and mixture_weights instead of sendump */
static void an4(void)
{
	const char *dir = "/usr/share/pocketsphinx/test/data/an4_ci_cont";
	FILE *f = fopen("/usr/share/pocketsphinx/test/data/an4_ci_cont/mdef", "r");
	if (!f) {
		printf("skip an4: pocketsphinx-testdata is not installed\n");
		return;
	}
	fclose(f);
	struct sphinx_model m;
	sphinx_model_load(&m, dir);
	CHECK("an4 text mdef: 34 base phones, no triphones, 102 senones, 34 matrices",
	      m.n_ciphone == 34 && m.n_phone == 34 && m.n_sen == 102 && m.n_tmat == 34 && m.n_emit_state == 3);
	CHECK("an4: continuous, 102 codebooks of one 39-value gaussian", m.n_cb == 102 && m.n_stream == 1 &&
	      m.n_density == 1 && m.dim == 39 && m.sen2cb[57] == 57);
	CHECK("an4: mixture_weights, normalised", !m.from_sendump && fabs(exp(sphinx_logw(&m, 10, 0, 0)) - 1) < 1e-6);
	CHECK("an4: feat.params 40 filters, legacy DCT", m.fe.nfilt == 40 && m.fe.transform == SPHINX_DCT_LEGACY);
	int ae = sphinx_ciphone(&m, "AE");
	CHECK("an4: no triphones: lookups give the CI phone",
	      sphinx_triphone(&m, ae, sphinx_ciphone(&m, "K"), sphinx_ciphone(&m, "T"), SPHINX_WPOS_INTERNAL) == ae);
	sphinx_model_free(&m);
}

int main(void)
{
	an4();
	FILE *f = fopen(MODEL "/mdef", "rb");
	if (!f) {
		printf("skip sphinx: pocketsphinx-en-us is not installed\n");
		return 0;
	}
	fclose(f);
	double t0 = wall_seconds();
	struct sphinx_model m;
	sphinx_model_load(&m, MODEL);
	printf("# en-us loaded in %.1f ms\n", (wall_seconds() - t0) * 1e3);
	CHECK("mdef: 42 base phones, 137053 triphones", m.n_ciphone == 42 && sphinx_n_triphone(&m) == 137053);
	CHECK("mdef: 5126 tied states (126 context-independent), 3 emitting states a phone",
	      m.n_sen == 5126 && m.n_ci_sen == 126 && m.n_emit_state == 3);
	CHECK("mdef: 29324 senone sequences, 42 transition matrices", m.n_sseq == 29324 && m.n_tmat == 42);
	int fillers = 0;
	for (int i = 0; i < m.n_ciphone; i++)
		fillers += m.filler[i];
	CHECK("mdef: SIL, +NSN+ and +SPN+ are the fillers", fillers == 3 && m.sil >= 0 && m.filler[m.sil] &&
	      m.filler[sphinx_ciphone(&m, "+NSN+")] && m.filler[sphinx_ciphone(&m, "+SPN+")]);
	int aa = sphinx_ciphone(&m, "AA");
	CHECK("mdef: AA's senones are 6..8, after the fillers'",
	      sphinx_senone(&m, aa, 0) == 6 && sphinx_senone(&m, aa, 2) == 8);
	int k = sphinx_ciphone(&m, "K"), ae = sphinx_ciphone(&m, "AE"), t = sphinx_ciphone(&m, "T");
	int pid = sphinx_triphone(&m, ae, k, t, SPHINX_WPOS_INTERNAL);
	struct sphinx_phone ph = sphinx_phone(&m, pid);
	CHECK("mdef: triphone K-AE+T found with its contexts", pid >= m.n_ciphone && ph.base == ae && ph.lc == k &&
	      ph.rc == t && ph.wpos == SPHINX_WPOS_INTERNAL);
	CHECK("mdef: its senones belong to AE", m.sen2cb[sphinx_senone(&m, pid, 1)] == ae);
	CHECK("mdef: no context gives the CI phone", sphinx_triphone(&m, ae, -1, t, SPHINX_WPOS_INTERNAL) == ae);

	CHECK("gaussians: 42 codebooks x 3 streams x 128 densities, 13+13+13 values",
	      m.n_cb == 42 && m.n_stream == 3 && m.n_density == 128 && m.veclen[0] == 13 && m.veclen[1] == 13 &&
	      m.veclen[2] == 13 && m.dim == 39);
	size_t nv = (size_t)m.n_cb * (size_t)m.n_density * (size_t)m.dim;
	int bad = 0;
	for (size_t i = 0; i < nv; i++)
		bad += !(m.var[i] >= 1e-4f) || !isfinite(m.mean[i]);
	CHECK("gaussians: finite means, variances floored at 1e-4", bad == 0);

	CHECK("mixture weights: from sendump", m.from_sendump);
	double lo = 2, hi = 0;
	for (int s = 0; s < m.n_sen; s++)
		for (int fs = 0; fs < m.n_stream; fs++) {
			double sum = 0;
			for (int d = 0; d < m.n_density; d++)
				sum += exp(sphinx_logw(&m, s, fs, d));
			lo = fmin(lo, sum);
			hi = fmax(hi, sum);
		}
	printf("# mixture sums %.4f .. %.4f\n", lo, hi);
	CHECK("mixture weights: every mixture sums to 1 within the 8-bit quantisation (0.85 .. 1.02)",
	      lo > 0.85 && hi < 1.02);

	bad = 0;
	for (int i = 0; i < m.n_tmat * m.n_emit_state; i++) {
		double sum = 0;
		for (int j = 0; j <= m.n_emit_state; j++)
			sum += m.tmat[i * (m.n_emit_state + 1) + j];
		bad += fabs(sum - 1) > 1e-5;
	}
	CHECK("transition matrices: rows sum to 1", bad == 0);
	CHECK("transition matrices: SIL stays or moves on", m.tmat[(m.sil * 3) * 4] > 0 && m.tmat[(m.sil * 3) * 4 + 1] > 0);
	CHECK("noisedict: 5 filler words", m.n_noise == 5 && !strcmp(m.noise_word[0], "<s>") &&
	      !strcmp(m.noise_phone[0], "SIL"));
	CHECK("feat.params: 25 filters 130-6800 Hz, dct, lifter 22, batch CMN",
	      m.fe.nfilt == 25 && m.fe.lowerf == 130 && m.fe.upperf == 6800 && m.fe.transform == SPHINX_DCT_II &&
	      m.fe.lifter == 22 && m.fe.cmn == SPHINX_CMN_BATCH && !strcmp(m.fe.feat, "1s_c_d_dd"));

	front_end(&m.fe);

	/* the aligner's view */
	struct hmm_set set;
	sphinx_hmm_load(&set, MODEL);
	CHECK("hmm set: 42 HMMs of 5 states, 5126 states, sphinx front end",
	      set.nmodels == 42 && set.models[0].n == 5 && set.nstates == 5126 && !strcmp(set.frontend, "sphinx"));
	int tri = hmm_find(&set, "K-AE+T"), again = hmm_find(&set, "K-AE+T");
	CHECK("hmm set: triphones resolve on demand, once", tri >= 42 && tri == again && set.nmodels == 43 &&
	      set.models[tri].state[1] == sphinx_senone(&m, pid, 1));
	CHECK("hmm set: p+r and l-p resolve", hmm_find(&set, "AE+T") >= 0 && hmm_find(&set, "K-AE") >= 0);
	CHECK("hmm set: fillers in names parse", hmm_find(&set, "+NSN+") >= 0 && hmm_find(&set, "AE+SIL") >= 0);
	CHECK("hmm set: unknown names do not resolve", hmm_find(&set, "K-XX+T") < 0 && hmm_find(&set, "QQ") < 0);
	float x[39];
	for (int i = 0; i < 39; i++)
		x[i] = (float)(i % 7) - 3;
	struct hmm_scorer sc;
	hmm_scorer_init(&sc, &set);
	hmm_scorer_frame(&sc, 0, x);
	float cached = hmm_scorer_state(&sc, 300), plain = hmm_state_loglik(&set, 300, x);
	CHECK("hmm set: scorer and plain state scores agree", isfinite(plain) && fabs(cached - plain) < 1e-3);
	hmm_scorer_free(&sc);
	hmm_free(&set);
	sphinx_model_free(&m);
	return CHECK_DONE();
}
