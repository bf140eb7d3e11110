/* tests/unit/hmm.c - the in-memory HMM set: gaussian and mixture
 * likelihoods against hand-computed values, logical names, kind names. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "asr/hmm.h"

static void check(int ok, const char *what) { printf("%s %s\n", ok ? "ok" : "not ok", what); }

/* Tied mixtures: a codebook of gaussians A, B, C (and 13 far ones), one
 * state on it.  At frame 1, C is the likeliest (its distance 10, A's 30)
 * but its first dimension alone (10) passes the largest first-dimension
 * sum (0) of the frame before's two likeliest, A and B, plus Julius'
 * beam of 5: Julius' scorer keeps A and B, the exact one C and A. */
static void tied_checks(void)
{
	struct hmm_set set;
	hmm_init(&set, "tied");
	set.dim = 2;
	int gs[16];
	float var[2] = { 1, 1 };
	const float means[3][2] = { { 0, sqrtf(30) }, { 0, 9 }, { sqrtf(10), 0 } };   /* A B C: x = (0, 0) at frame 1 */
	for (int g = 0; g < 16; g++) {
		float m[2] = { 100 + g, 100 };
		gs[g] = hmm_add_gauss(&set, g < 3 ? means[g] : m, var, -1);
	}
	float lw[16];
	for (int g = 0; g < 16; g++)
		lw[g] = logf(1.0f / 16);
	hmm_add_codebook(&set, 16, gs);
	int s = hmm_add_state(&set, "t", 16, gs, lw);
	set.states[s].codebook = 0;
	set.tied_mixture = true;
	set.tmix = HMM_TMIX_DEFAULT;
	float tr[9] = { -INFINITY, 0, -INFINITY, -INFINITY, logf(0.5f), logf(0.5f), -INFINITY, -INFINITY, -INFINITY };
	hmm_add_model(&set, "a", 3, &s, hmm_add_trans(&set, NULL, 3, tr));
	hmm_finish(&set);
	float x0[2] = { 0, 7 }, x1[2] = { 0, 0 };   /* frame 0: A and B the likeliest */
	double la = hmm_gauss_loglik(&set, 0, x1), lb = hmm_gauss_loglik(&set, 1, x1), lc = hmm_gauss_loglik(&set, 2, x1);
	double w = log(1.0 / 16), julius = log(exp(w + la) + exp(w + lb)), exact = log(exp(w + lc) + exp(w + la));
	struct hmm_scorer sc;
	hmm_scorer_init(&sc, &set);
	hmm_scorer_frame(&sc, 0, x0);
	hmm_scorer_state(&sc, s);
	hmm_scorer_frame(&sc, 1, x1);
	check(fabs(hmm_scorer_state(&sc, s) - julius) < 1e-4, "tied state as Julius scores it (its beam drops C)");
	hmm_scorer_free(&sc);
	hmm_scorer_init(&sc, &set);
	hmm_scorer_tied(&sc, 2, true);
	hmm_scorer_frame(&sc, 0, x0);
	hmm_scorer_state(&sc, s);
	hmm_scorer_frame(&sc, 1, x1);
	check(fabs(hmm_scorer_state(&sc, s) - exact) < 1e-4 && fabs(hmm_state_loglik(&set, s, x1) - exact) < 1e-4,
	      "tied state, exact top 2: C and A (scorer and hmm_state_loglik)");
	hmm_scorer_tied(&sc, 0, true);
	hmm_scorer_frame(&sc, 2, x1);
	float v[16];
	for (int g = 0; g < 16; g++)
		v[g] = lw[g] + hmm_gauss_loglik(&set, g, x1);
	check(fabs(hmm_scorer_state(&sc, s) - hmm_log_sum(v, 16)) < 1e-4, "tmix 0: every component");
	hmm_scorer_free(&sc);
	hmm_free(&set);
}

int main(void)
{
	struct hmm_set set;
	hmm_init(&set, "unit");
	set.dim = 2;
	float m0[2] = { 0, 0 }, v0[2] = { 1, 4 }, m1[2] = { 1, 1 }, v1[2] = { 1, 1 };
	int g0 = hmm_add_gauss(&set, m0, v0, -1), g1 = hmm_add_gauss(&set, m1, v1, -1);
	int gs[2] = { g0, g1 };
	float lw[2] = { logf(0.25f), logf(0.75f) };
	int s = hmm_add_state(&set, "s", 2, gs, lw);
	float tr[9] = { -INFINITY, 0, -INFINITY, -INFINITY, logf(0.5f), logf(0.5f), -INFINITY, -INFINITY, -INFINITY };
	int t = hmm_add_trans(&set, NULL, 3, tr);
	hmm_add_model(&set, "a", 3, &s, t);
	hmm_add_logical(&set, "k-a+i", "a");
	hmm_finish(&set);

	float x[2] = { 0.5f, -1.0f };
	double n0 = exp(-0.5 * (0.25 + 0.25)) / (2 * M_PI * 2);
	double n1 = exp(-0.5 * (0.25 + 4.0)) / (2 * M_PI);
	check(fabs(hmm_gauss_loglik(&set, g0, x) - log(n0)) < 1e-5, "gaussian log-likelihood");
	double mix = log(0.25 * n0 + 0.75 * n1);
	check(fabs(hmm_state_loglik(&set, s, x) - mix) < 1e-5, "mixture log-add");
	struct hmm_scorer sc;
	hmm_scorer_init(&sc, &set);
	hmm_scorer_frame(&sc, 0, x);
	check(fabs(hmm_scorer_state(&sc, s) - mix) < 1e-5 && fabs(hmm_scorer_state(&sc, s) - mix) < 1e-5, "scorer cache");
	hmm_scorer_free(&sc);
	/* the log-add (vectorised where the machine can) gives the scalar
	 * formula's float to the bit: the goldens depend on it */
	unsigned seed = 12345;
	long differ = 0;
	for (int k = 0; k < 200000; k++) {
		float v[21];
		int n = 1 + k % 21;
		for (int i = 0; i < n; i++) {
			seed = seed * 1103515245u + 12345u;
			v[i] = -(float)(seed >> 8) / (float)(1 << 24) * (k % 3 ? 40.0f : 90.0f) - 30.0f * (k % 5);
		}
		float mx = v[0], sum = 0;
		for (int i = 1; i < n; i++)
			if (v[i] > mx) mx = v[i];
		for (int i = 0; i < n; i++)
			if (v[i] - mx > -24.0f)
				sum += expf(v[i] - mx);
		float want = mx + logf(sum), got = hmm_log_sum(v, n);
		differ += memcmp(&want, &got, sizeof got) != 0;
	}
	check(differ == 0, "log-add identical to the scalar formula");
	check(hmm_find(&set, "k-a+i") == 0 && hmm_find(&set, "a") == 0 && hmm_find(&set, "b") == -1, "logical names");
	char buf[64];
	unsigned k = 0;
	check(strcmp(hmm_kind_name(2502, buf), "MFCC_E_N_D_Z") == 0, "kind name");
	check(hmm_kind_parse("MFCC_E_D_N_Z", &k) && k == 2502 && !hmm_kind_parse("MFCC_Q", &k), "kind parse");
	hmm_free(&set);
	tied_checks();
	return 0;
}
