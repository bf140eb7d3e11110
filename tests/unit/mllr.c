/* tests/unit/mllr.c - MLLR mean adaptation (mllr.h) on a synthetic model:
 * frames drawn from Gaussians whose means were moved by a known
 * block-diagonal transform (speech) and a known shift (silence) must give
 * that transform back, through the segment-level statistics that
 * iface-align gathers (a Viterbi inside each segment's HMM); the stream
 * blocks of Julius' feature kind; the bias-only fallback; the prior's pull
 * towards the identity; the adapted copy leaving the original alone. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "asr/mllr.h"

#define DIM 6      /* MFCC_D: 3 static | 3 delta */
#define NG 24      /* speech gaussians, one single-state HMM each */
#define NSIL 4     /* silence gaussians: one 3-state "sil" HMM... */
#define PER 150    /* frames per speech gaussian */

static unsigned long seed = 2463534242UL;
static double uniform(void)
{
	seed ^= seed << 13;
	seed ^= seed >> 7;
	seed ^= seed << 17;
	return ((double)(seed % 1000000007UL) + 0.5) / 1000000007.0;
}
static double normal(void) { return sqrt(-2 * log(uniform())) * cos(2 * M_PI * uniform()); }

/* the true speech transform: A (block-diagonal) and b */
static double tA[DIM][DIM], tb[DIM] = { 1.0, -2.0, 0.5, 0.3, -0.2, 0.1 };
static const double sil_shift[DIM] = { -3.0, 1.5, 0.7, 0, 0.2, -0.4 };

static int add_model(struct hmm_set *set, const char *name, int nstates, const int *gauss)
{
	int st[3];
	float w = 0;
	for (int s = 0; s < nstates; s++)
		st[s] = hmm_add_state(set, NULL, 1, &gauss[s], &w);
	int n = nstates + 2;
	float tr[25];
	for (int i = 0; i < n * n; i++)
		tr[i] = -INFINITY;
	tr[0 * n + 1] = 0;
	for (int s = 1; s <= nstates; s++) {
		tr[s * n + s] = logf(0.6f);
		tr[s * n + s + 1] = logf(0.4f);
	}
	return hmm_add_model(set, name, n, st, hmm_add_trans(set, NULL, n, tr));
}

/* one frame drawn from gaussian g's moved mean */
static void draw(const struct hmm_set *set, int g, bool sil, float *x)
{
	double mu[DIM];
	for (int i = 0; i < DIM; i++)
		mu[i] = hmm_gauss_mean(set, g, i);
	for (int i = 0; i < DIM; i++) {
		double m = sil ? mu[i] + sil_shift[i] : tb[i];
		for (int j = 0; j < DIM && !sil; j++)
			m += tA[i][j] * mu[j];
		x[i] = (float)(m + normal() / sqrt(hmm_gauss_ivar(set, g, i)));
	}
}

int main(void)
{
	struct hmm_set set;
	hmm_init(&set, "unit");
	set.dim = DIM;
	set.param_kind = HMM_KIND_MFCC | HMM_QUAL_D;
	for (int i = 0; i < DIM; i++)
		for (int j = 0; j < DIM; j++)
			tA[i][j] = (i == j) + ((i < 3) == (j < 3) ? 0.15 * (uniform() - 0.5) : 0);
	int gauss[NG + NSIL];
	for (int g = 0; g < NG + NSIL; g++) {
		float mean[DIM], var[DIM];
		for (int i = 0; i < DIM; i++) {
			mean[i] = (float)(10 * (uniform() - 0.5));
			var[i] = (float)(0.2 + uniform());
		}
		gauss[g] = hmm_add_gauss(&set, mean, var, -1);
	}
	for (int g = 0; g < NG; g++) {
		char name[16];
		snprintf(name, sizeof name, "p%d", g);
		add_model(&set, name, 1, &gauss[g]);
	}
	add_model(&set, "sil", 3, &gauss[NG]);   /* gaussians NG..NG+2 */
	add_model(&set, "sp", 1, &gauss[NG + 3]);
	hmm_finish(&set);

	int at[MLLR_MAX_BLOCKS + 1];
	CHECK("blocks of MFCC_D", mllr_blocks(&set, at) == 2 && at[0] == 0 && at[1] == 3 && at[2] == 6);
	struct hmm_set julius = set;
	julius.dim = 25;
	julius.param_kind = HMM_KIND_MFCC | HMM_QUAL_E | HMM_QUAL_N | HMM_QUAL_D | HMM_QUAL_Z;
	CHECK("blocks of MFCC_E_N_D_Z (12 | 12 + dE)", mllr_blocks(&julius, at) == 2 && at[1] == 12 && at[2] == 25);
	julius.dim = 39;
	julius.param_kind = HMM_KIND_MFCC | HMM_QUAL_0 | HMM_QUAL_D | HMM_QUAL_A;
	CHECK("blocks of MFCC_0_D_A", mllr_blocks(&julius, at) == 3 && at[1] == 13 && at[2] == 26 && at[3] == 39);

	/* the utterance: every speech model's frames in one segment, then the
	 * silence's three states in turn, then sp */
	size_t T = (size_t)NG * PER + 3 * 200 + 100;
	float *frames = malloc(sizeof(float) * T * DIM);
	struct align_result r = { 0 };
	r.segs = calloc(NG + 2, sizeof *r.segs);
	size_t t = 0;
	for (int g = 0; g < NG; g++) {
		struct align_seg *s = &r.segs[r.count++];
		snprintf(s->name, sizeof s->name, "p%d", g);
		snprintf(s->model, sizeof s->model, "p%d", g);
		s->first = (long)t;
		s->frames = PER;
		for (int k = 0; k < PER; k++, t++)
			draw(&set, gauss[g], false, frames + t * DIM);
	}
	struct align_seg *s = &r.segs[r.count++];
	snprintf(s->name, sizeof s->name, "sil");
	snprintf(s->model, sizeof s->model, "sil");
	s->first = (long)t;
	s->frames = 600;
	for (int k = 0; k < 600; k++, t++)
		draw(&set, gauss[NG + k / 200], true, frames + t * DIM);
	s = &r.segs[r.count++];
	snprintf(s->name, sizeof s->name, "sp");
	snprintf(s->model, sizeof s->model, "sp");
	s->first = (long)t;
	s->frames = 100;
	for (int k = 0; k < 100; k++, t++)
		draw(&set, gauss[NG + 3], true, frames + t * DIM);

	struct mllr_options opt;
	mllr_options_default(&opt);
	opt.prior = 0;
	struct hmm_set ad;
	struct mllr_transform xf;
	bool ok = mllr_adapt(&set, &set, frames, T, &r, &opt, &ad, &xf);
	CHECK("adapted", ok && xf.kind[0] == 'f' && xf.classes == 2);
	CHECK("every frame counted", fabs(xf.occ[0] - NG * PER) < 1e-6 && fabs(xf.occ[1] - 700) < 1e-6);
	double errA = 0, errb = 0, offblock = 0;
	for (int i = 0; i < DIM; i++) {
		errb = fmax(errb, fabs(xf.b[0][i] - tb[i]));
		for (int j = 0; j < DIM; j++) {
			if ((i < 3) == (j < 3))
				errA = fmax(errA, fabs(xf.A[0][i * DIM + j] - tA[i][j]));
			else
				offblock = fmax(offblock, fabs(xf.A[0][i * DIM + j]));
		}
	}
	printf("# speech transform: max |A - A_true| %.4f, max |b - b_true| %.4f\n", errA, errb);
	CHECK("speech transform recovered (A within 0.02)", errA < 0.02);
	CHECK("speech bias recovered (within 0.1)", errb < 0.1);
	CHECK("nothing across the static and delta blocks", offblock == 0);
	/* the silence class: 700 frames, enough for a full transform, from
	 * only 4 means (a regression of 4 points a row: noisier); its means
	 * must still land on the shifted ones */
	double errm = 0;
	for (int g = NG; g < NG + NSIL; g++)
		for (int i = 0; i < DIM; i++)
			errm = fmax(errm, fabs(hmm_gauss_mean(&ad, gauss[g], i) - hmm_gauss_mean(&set, gauss[g], i) - sil_shift[i]));
	printf("# silence means: max error %.4f (kind %c)\n", errm, xf.kind[1]);
	CHECK("silence class moved by its own shift (within 0.3)", errm < 0.3);
	double errg = 0;
	for (int i = 0; i < DIM; i++) {
		double want = tb[i];
		for (int j = 0; j < DIM; j++)
			want += tA[i][j] * hmm_gauss_mean(&set, gauss[5], j);
		errg = fmax(errg, fabs(hmm_gauss_mean(&ad, gauss[5], i) - want));
	}
	CHECK("adapted mean = A mu + b", errg < 0.2);
	CHECK("the original model untouched", ad.bmean != set.bmean && hmm_gauss_mean(&set, gauss[5], 0) != hmm_gauss_mean(&ad, gauss[5], 0));
	/* likelihood of the utterance rises under the adapted model */
	double l0 = 0, l1 = 0;
	for (size_t k = 0; k < (size_t)NG * PER; k++) {
		int g = gauss[k / PER];
		l0 += hmm_gauss_loglik(&set, g, frames + k * DIM);
		l1 += hmm_gauss_loglik(&ad, g, frames + k * DIM);
	}
	CHECK("the adapted model fits the frames better", l1 > l0 + 1000);
	mllr_model_free(&ad);
	mllr_transform_free(&xf);

	/* one class: silence and speech share one transform */
	opt.classes = 1;
	ok = mllr_adapt(&set, &set, frames, T, &r, &opt, &ad, &xf);
	CHECK("one class holds every frame", ok && xf.classes == 1 && fabs(xf.occ[0] - (NG * PER + 700)) < 1e-6);
	mllr_model_free(&ad);
	mllr_transform_free(&xf);

	/* too few frames for a full transform: the bias alone */
	opt.classes = 2;
	opt.min_full = 1e9;
	ok = mllr_adapt(&set, &set, frames, T, &r, &opt, &ad, &xf);
	double errbias = 0;
	for (int i = 0; i < DIM; i++)
		errbias = fmax(errbias, fabs(xf.b[1][i] - sil_shift[i]));
	CHECK("bias-only fallback", ok && xf.kind[0] == 'b' && xf.kind[1] == 'b' && xf.A[0][1] == 0 && xf.A[0][0] == 1);
	CHECK("bias-only recovers the silence shift (within 0.1)", errbias < 0.1);
	mllr_model_free(&ad);
	mllr_transform_free(&xf);

	/* a prior of many frames pulls towards the identity */
	mllr_options_default(&opt);
	opt.prior = 1e7;
	ok = mllr_adapt(&set, &set, frames, T, &r, &opt, &ad, &xf);
	double dev = 0;
	for (int i = 0; i < DIM; i++)
		for (int j = 0; j < DIM; j++)
			dev = fmax(dev, fabs(xf.A[0][i * DIM + j] - (i == j)));
	CHECK("a strong prior keeps A near the identity", ok && xf.kind[0] == 'f' && dev < 0.01);
	mllr_model_free(&ad);
	mllr_transform_free(&xf);

	/* below min_bias: nothing to adapt */
	opt.min_bias = 1e9;
	CHECK("too little speech: not adapted", !mllr_adapt(&set, &set, frames, T, &r, &opt, &ad, &xf));
	mllr_transform_free(&xf);

	/* a model without gaussians of its own cannot be adapted */
	struct hmm_hooks hooks = { 0 };
	struct hmm_set hooked = set;
	hooked.hooks = &hooks;
	CHECK("hooks: not supported", !mllr_supported(&hooked) && mllr_supported(&set));

	free(r.segs);
	free(frames);
	hmm_free(&set);
	return check_failures ? 1 : CHECK_DONE();
}
