/* tests/unit/denoise.c - the denoiser's building blocks: STFT perfect
 * reconstruction and alignment, E1, GMM training / file round trip,
 * minimum statistics, and the particle filter's determinism. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "audio/stft.h"
#include "denoise/gmm.h"
#include "denoise/logmmse.h"
#include "denoise/minstat.h"
#include "denoise/pfdenoise.h"

static double max_diff(const float *a, const float *b, size_t n)
{
	double m = 0;
	for (size_t i = 0; i < n; i++)
		m = fmax(m, fabs((double)a[i] - b[i]));
	return m;
}

static void test_stft(void)
{
	struct stft s;
	stft_init(&s, 480, 160, 512);
	size_t n = 16000 + 77;
	float *x = malloc(sizeof(float) * n), *y = malloc(sizeof(float) * n);
	unsigned r = 7;
	for (size_t i = 0; i < n; i++) {
		r = r * 1103515245u + 12345u;
		x[i] = (float)((r >> 8) % 2001) / 1000.0f - 1.0f;
	}
	struct spectrogram sg;
	stft_analyze(&s, x, n, &sg);
	stft_synthesize(&s, &sg, y, n);
	CHECK("stft: overlap-add reconstructs the input (first and last samples too)", max_diff(x, y, n) < 1e-5);
	CHECK("stft: frame count covers every sample", stft_frame_start(&s, sg.nframes - 1) < (long)n &&
	      stft_frame_start(&s, sg.nframes) >= (long)n);
	/* an impulse stays where it was: no delay */
	memset(x, 0, sizeof(float) * n);
	x[1234] = 1;
	spectrogram_free(&sg);
	stft_analyze(&s, x, n, &sg);
	for (size_t i = 0; i < sg.nframes * (size_t)sg.nbins; i++)
		sg.X[i] *= 0.5f;
	stft_synthesize(&s, &sg, y, n);
	size_t peak = 0;
	for (size_t i = 0; i < n; i++)
		if (fabsf(y[i]) > fabsf(y[peak]))
			peak = i;
	CHECK("stft: a scaled spectrum scales the output in place", peak == 1234 && fabsf(y[1234] - 0.5f) < 1e-5);
	spectrogram_free(&sg);
	/* frame by frame in place (stft_ola) gives stft_synthesize's output to
	 * the bit, with a different gain in every frame and bin */
	for (size_t i = 0; i < n; i++) {
		r = r * 1103515245u + 12345u;
		x[i] = (float)((r >> 8) % 2001) / 1000.0f - 1.0f;
	}
	stft_analyze(&s, x, n, &sg);
	for (size_t i = 0; i < sg.nframes * (size_t)sg.nbins; i++)
		sg.X[i] *= (float)(i % 7) / 7.0f;
	stft_synthesize(&s, &sg, y, n);
	struct stft_ola ola;
	stft_ola_init(&ola, &s);
	for (size_t t = 0; t < sg.nframes; t++) {
		stft_analyze_frame(&s, x, n, t);
		for (int k = 0; k < s.nbins; k++)
			s.spec[k] *= (float)((t * (size_t)s.nbins + (size_t)k) % 7) / 7.0f;
		stft_ola_add(&ola, &s, t, x, n);
	}
	stft_ola_finish(&ola, &s, x, n);
	CHECK("stft: frame-by-frame synthesis in place equals the whole-signal one, to the bit",
	      memcmp(x, y, sizeof(float) * n) == 0);
	spectrogram_free(&sg);
	CHECK("stft: an empty signal has no frames", stft_frame_count(&s, 0) == 0);
	free(x);
	free(y);
	stft_free(&s);
}

static void test_e1(void)
{
	/* reference values of E1 (Abramowitz & Stegun, table 5.1) */
	CHECK("E1(0.1)", fabs(expint_e1(0.1) - 1.8229239584) < 1e-8);
	CHECK("E1(1)", fabs(expint_e1(1.0) - 0.2193839344) < 1e-9);
	CHECK("E1(5)", fabs(expint_e1(5.0) - 0.0011482956) < 1e-10);
}

static void test_gmm(void)
{
	/* two clusters in 2-D: EM finds both */
	size_t n = 400;
	float *data = malloc(sizeof(float) * n * 2);
	unsigned r = 3;
	for (size_t i = 0; i < n; i++) {
		r = r * 1103515245u + 12345u;
		double u = (double)((r >> 8) % 1000) / 1000.0 - 0.5;
		r = r * 1103515245u + 12345u;
		double v = (double)((r >> 8) % 1000) / 1000.0 - 0.5;
		double c = i % 4 == 0 ? 5 : -5;   /* weights 1/4 and 3/4 */
		data[2 * i] = (float)(c + u);
		data[2 * i + 1] = (float)(-c + v);
	}
	struct gmm g, h;
	gmm_train(&g, data, n, 2, 2, 20, 1e-3, 1);
	int hi = g.mean[0] > g.mean[2] ? 0 : 1;
	CHECK("gmm: EM finds the two means", fabs(g.mean[hi * 2] - 5) < 0.1 && fabs(g.mean[(1 - hi) * 2] + 5) < 0.1);
	CHECK("gmm: EM finds the weights", fabs(g.weight[hi] - 0.25) < 0.01);
	CHECK("gmm: EM finds the variances (uniform: 1/12)", fabs(g.var[hi * 2] - 1.0 / 12) < 0.02);
	char path[] = "/tmp/iface-gmm-test-XXXXXX";
	int fd = mkstemp(path);
	FILE *f = fdopen(fd, "w");
	gmm_add_meta(&g, "test=1");
	gmm_write(&g, f);
	fclose(f);
	gmm_read(&h, path);
	unlink(path);
	float x[2] = { 4.5f, -5.2f };
	CHECK("gmm: a written and read model scores the same", fabs(gmm_loglik(&g, x, NULL) - gmm_loglik(&h, x, NULL)) < 1e-3);
	gmm_free(&g);
	gmm_free(&h);
	free(data);
}

static void test_minstat(void)
{
	/* noise of power 1 with a loud burst: the estimate stays near 1 */
	struct minstat m;
	double init = 1, p, noise = 0;
	minstat_init(&m, 1, &init, MINSTAT_SUBLEN);
	for (int t = 0; t < 400; t++) {
		p = (t >= 100 && t < 150) ? 1000 : 1;
		minstat_update(&m, &p, &noise);
	}
	CHECK("minstat: a 0.5 s burst does not raise the noise floor", noise < 2);
	for (int t = 0; t < 400; t++) {
		p = 10;
		minstat_update(&m, &p, &noise);
	}
	CHECK("minstat: a lasting rise is followed within 4 s", noise > 9);
	minstat_free(&m);
}

static void test_pf_deterministic(void)
{
	size_t n = 8000;
	float *a = malloc(sizeof(float) * n), *b = malloc(sizeof(float) * n);
	unsigned r = 11;
	for (size_t i = 0; i < n; i++) {
		r = r * 1103515245u + 12345u;
		a[i] = ((float)((r >> 8) % 2001) / 1000.0f - 1.0f) * 0.01f + 0.3f * sinf((float)i * 0.2f) * (i > 4000);
	}
	memcpy(b, a, sizeof(float) * n);
	/* a small made-up prior: one loud and one quiet component */
	struct gmm g;
	float train[2 * PF_BANDS];
	for (int d = 0; d < PF_BANDS; d++) {
		train[d] = -8;
		train[PF_BANDS + d] = 2;
	}
	gmm_train(&g, train, 2, PF_BANDS, 2, 1, 1.0, 1);
	struct pf_options o;
	pf_default_options(&o);
	float *c = malloc(sizeof(float) * n), *d = malloc(sizeof(float) * n);
	memcpy(c, a, sizeof(float) * n);
	memcpy(d, a, sizeof(float) * n);
	pf_denoise(c, n, &g, &o, NULL);
	pf_denoise(d, n, &g, &o, NULL);
	CHECK("pf: the same seed gives the same output (forward and backward sweeps)", !memcmp(c, d, sizeof(float) * n));
	free(c);
	free(d);
	/* the attenuation with the forward sweep alone: the made-up prior
	 * explains no tone, and the backward sweep, which starts inside the
	 * tone, takes much of it for noise (real speech: tests/denoise/) */
	o.smooth = 0;
	pf_denoise(a, n, &g, &o, NULL);
	pf_denoise(b, n, &g, &o, NULL);
	CHECK("pf: the same seed gives the same output (forward only)", !memcmp(a, b, sizeof(float) * n));
	/* the noise up to 50 ms before the tone: the look-ahead gives the last
	 * frames before an onset the onset's gain */
	double ea = 0, es = 0;
	for (size_t i = 0; i < 3200; i++)
		ea += (double)a[i] * a[i];
	for (size_t i = 4000; i < n; i++)
		es += (double)a[i] * a[i];
	CHECK("pf: noise before the tone is attenuated, the tone is kept", ea < es * 1e-3);
	gmm_free(&g);
	free(a);
	free(b);
}

int main(void)
{
	test_stft();
	test_e1();
	test_gmm();
	test_minstat();
	test_pf_deterministic();
	return CHECK_DONE();
}
