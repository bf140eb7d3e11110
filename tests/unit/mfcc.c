/* tests/unit/mfcc.c - the MFCC front end against known vectors: MFCC_E_D_N_Z
 * with Julius' defaults (and a VTLN warp of 0.88) of a synthetic signal, as
 * Julius 4.6's own libsent/src/wav2mfcc (Wav2MFCC, compiled outside this
 * tree for the purpose) computes them.  Agreement to 1e-3 (float rounding
 * of a different FFT; the values are of order 1-30).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "asr/mfcc.h"
#include "asr/hmm.h"

/* the test signal: 0.5 s at 16 kHz, two tones and a chirp under a slow envelope, 16-bit values */
static void test_signal(short *w, int n)
{
	for (int i = 0; i < n; i++) {
		double t = i / 16000.0;
		double env = 0.55 + 0.45 * sin(2 * 3.141592653589793 * 3.0 * t);
		double x = 6000 * sin(2 * 3.141592653589793 * 440 * t) + 2500 * sin(2 * 3.141592653589793 * 1250 * t + 0.3)
		         + 1500 * sin(2 * 3.141592653589793 * (300 + 4000 * t) * t);
		w[i] = (short)lround(env * x);
	}
}

static const int frames[4] = { 0, 10, 24, 47 };
static const float julius_1_00[4][25] = {
	{ /* frame 0 */ 1.303675f, 3.557148f, -9.176124f, 1.414080f, -3.829753f, -9.005915f, -3.557091f, -8.812240f, -4.939384f, -3.635086f, -5.976685f, -1.785286f, 1.457696f, 0.487968f, -0.943848f, -0.626933f, 0.501676f, 1.905303f, 3.183961f, 4.106745f, 3.886065f, 2.260906f, 0.073955f, -1.259154f, 0.092698f },
	{ /* frame 10 */ -1.553397f, 0.136625f, -10.984521f, 2.767390f, 0.847065f, -3.977642f, -2.355377f, -11.484117f, -5.083825f, 4.646770f, 7.201664f, 5.344745f, -0.534620f, 0.763975f, 1.645716f, 2.241271f, -1.109140f, -4.473894f, -2.713791f, 3.354645f, 5.700620f, 1.086933f, -4.431759f, -4.074194f, -0.098418f },
	{ /* frame 24 */ 0.035573f, -8.909673f, 2.555023f, 9.398825f, -23.778065f, 0.396816f, 24.040831f, -16.184757f, -16.691317f, 20.491322f, 2.333654f, -17.834742f, -0.121452f, 0.717700f, 2.453543f, -3.484472f, -0.093690f, 5.993566f, -1.433598f, -5.893297f, 4.254217f, 3.238664f, -5.699581f, -0.812735f, 0.087529f },
	{ /* frame 47 */ -6.666480f, 12.614753f, 2.984366f, -11.100944f, 27.429543f, -18.738989f, -0.843384f, 11.028673f, -18.608503f, 23.979851f, -8.111368f, -4.530563f, -0.244585f, 0.813215f, 0.093309f, 2.482503f, 0.850846f, -3.293275f, 2.394453f, -1.752249f, -0.467070f, 3.511609f, -3.125646f, 2.767402f, -0.087211f },
};
static const float julius_0_88[4][25] = {
	{ /* frame 0 */ 1.075491f, 5.689439f, -8.011749f, -1.187648f, 0.074936f, -9.737606f, -5.217516f, -7.187038f, -9.549393f, -3.920247f, -6.276888f, -6.123971f, 1.249190f, 0.526574f, -0.913124f, -0.972099f, -0.017978f, 1.341840f, 2.761692f, 3.928459f, 4.561706f, 3.991512f, 2.422057f, 0.411266f, 0.092698f },
	{ /* frame 10 */ -1.923679f, 1.977142f, -10.404453f, -0.969042f, 3.599169f, -4.107035f, -0.311676f, -5.840397f, -10.754503f, -3.130826f, 0.796978f, 5.305138f, -0.601706f, 0.446386f, 1.170853f, 2.643373f, 0.942150f, -3.150904f, -4.830655f, -0.979650f, 4.520779f, 5.209140f, 0.605495f, -3.689788f, -0.098418f },
	{ /* frame 24 */ 0.664647f, -8.064713f, -2.287561f, 13.993504f, -15.350745f, -17.952169f, 22.039753f, 9.608391f, -25.103443f, -3.407110f, 20.430302f, -2.390984f, -0.050965f, 0.227180f, 2.967239f, -2.169530f, -2.787441f, 4.784422f, 3.636921f, -5.431607f, -2.515037f, 5.693223f, 0.317885f, -5.129718f, 0.087529f },
	{ /* frame 47 */ -7.225157f, 9.415265f, 9.812912f, -16.606861f, 23.107958f, 2.354336f, -20.602255f, 18.909252f, -13.573820f, -1.175396f, 20.797577f, -13.908000f, -0.414499f, 0.728124f, 0.041997f, 1.780832f, 3.007499f, -3.098539f, 0.214566f, 1.415953f, -3.888593f, 3.314160f, 0.469343f, -2.090798f, -0.087211f },
};

static void check(const struct mfcc_config *cfg, const float *samples, const float (*want)[25], const char *name)
{
	struct mfcc_features f;
	mfcc_compute(cfg, samples, 8000, &f);
	double worst = 0;
	for (int k = 0; k < 4; k++)
		for (int i = 0; i < 25; i++) {
			double d = fabs(f.data[frames[k] * 25 + i] - want[k][i]);
			if (d > worst) worst = d;
		}
	printf("%s %s (48 frames: %zu, worst difference %.2g)\n", f.nframes == 48 && worst < 1e-3 ? "ok" : "not ok", name, f.nframes, worst);
	mfcc_features_free(&f);
}

int main(void)
{
	short w[8000];
	float x[8000];
	test_signal(w, 8000);
	for (int i = 0; i < 8000; i++)
		x[i] = w[i];
	struct hmm_set set;
	hmm_init(&set, "unit");
	set.dim = 25;
	hmm_kind_parse("MFCC_E_D_N_Z", &set.param_kind);
	struct mfcc_config cfg;
	mfcc_config_for_model(&cfg, &set);
	printf("%s dimension 25\n", mfcc_dim(&cfg) == 25 ? "ok" : "not ok");
	check(&cfg, x, julius_1_00, "MFCC_E_D_N_Z equals Julius Wav2MFCC");
	cfg.warp = 0.88;
	check(&cfg, x, julius_0_88, "VTLN warp 0.88 equals Julius -vtln 0.88 100 6500");
	struct mfcc_features f;
	mfcc_compute(&cfg, x, 399, &f);
	printf("%s shorter than a window gives no frames\n", f.nframes == 0 ? "ok" : "not ok");
	hmm_free(&set);
	return 0;
}
