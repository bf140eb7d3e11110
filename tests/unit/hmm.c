/* tests/unit/hmm.c - the in-memory HMM set: gaussian and mixture
 * likelihoods against hand-computed values, logical names, kind names. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "asr/hmm.h"

static void check(int ok, const char *what) { printf("%s %s\n", ok ? "ok" : "not ok", what); }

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
	return 0;
}
