/* tests/unit/htkmmf.c - the HTK MMF reader: a small hand-written MMF with
 * every macro kind (likelihoods checked by hand), and the Julius monophone
 * model written as an MMF and read back (same HMMs, same likelihoods). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "asr/htkmmf.h"
#include "asr/binhmm.h"

static void check(int ok, const char *what) { printf("%s %s\n", ok ? "ok" : "not ok", what); }

static const char small[] =
	"~o <STREAMINFO> 1 2 <VECSIZE> 2<NULLD><MFCC_E_D_N_Z><DIAGC>\n"
	"~v \"vf\" <VARIANCE> 2 1.0 4.0\n"
	"~u \"m0\" <MEAN> 2 0 0\n"
	"~m \"g1\" <MEAN> 2 1 1 <VARIANCE> 2 1 1\n"
	"~t \"T\" <TRANSP> 3\n 0 1 0\n 0 0.5 0.5\n 0 0 0\n"
	"~s \"S\" <NUMMIXES> 2 <MIXTURE> 1 0.25 ~u \"m0\" ~v \"vf\" <MIXTURE> 2 0.75 ~m \"g1\"\n"
	"~h \"a\" <BEGINHMM> <NUMSTATES> 3 <STATE> 2 ~s \"S\" ~t \"T\" <ENDHMM>\n"
	"~h \"b\"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n<MEAN> 2\n 0.5 0.5\n<VARIANCE> 2\n 2 2\n"
	"<TRANSP> 3\n 0 1 0\n 0 0.9 0.1\n 0 0 0\n<ENDHMM>\n";

int main(void)
{
	char path[] = "/tmp/iface-htkmmf-XXXXXX";
	int fd = mkstemp(path);
	FILE *f = fdopen(fd, "w");
	fputs(small, f);
	fclose(f);
	struct hmm_set s;
	htkmmf_read(&s, path);
	check(s.nmodels == 2 && s.nstates == 2 && s.ngauss == 3 && s.ntrans == 2 && s.dim == 2 && s.param_kind == 2502,
	      "small MMF: 2 HMMs, 2 states, 3 gaussians, 2 matrices, kind");
	float x[2] = { 0.5f, -1.0f };
	double n0 = exp(-0.5 * (0.25 + 0.25)) / (2 * M_PI * 2), n1 = exp(-0.5 * (0.25 + 4.0)) / (2 * M_PI);
	int a = hmm_find(&s, "a");
	check(a >= 0 && fabs(hmm_state_loglik(&s, s.models[a].state[0], x) - log(0.25 * n0 + 0.75 * n1)) < 1e-5,
	      "small MMF: ~u ~v ~m mixture likelihood");
	check(fabs(s.trans[s.models[a].trans].logp[1 * 3 + 2] - log(0.5)) < 1e-6, "small MMF: transitions as logs");
	hmm_free(&s);

	struct hmm_set bin, back;
	binhmm_read(&bin, "acoustic-models/julius-segkit/hmmdefs_monof_mix16_gid.binhmm");
	f = fopen(path, "w");
	htkmmf_write(&bin, f);
	fclose(f);
	htkmmf_read(&back, path);
	check(back.nmodels == bin.nmodels && back.nstates == bin.nstates && back.ngauss == bin.ngauss
	      && hmm_total_components(&back) == hmm_total_components(&bin), "monophone as MMF: same counts");
	double worst = 0;
	srand(1);
	float v[25];
	for (int trial = 0; trial < 50; trial++) {
		for (int i = 0; i < 25; i++) v[i] = (float)(rand() / (double)RAND_MAX * 4 - 2);
		for (size_t m = 0; m < bin.nmodels; m++) {
			int mb = hmm_find(&back, bin.models[m].name);
			for (int k = 0; k < 3 && mb >= 0; k++) {
				double d = fabs(hmm_state_loglik(&bin, bin.models[m].state[k], v) - hmm_state_loglik(&back, back.models[mb].state[k], v));
				if (d > worst) worst = d;
			}
		}
	}
	printf("%s monophone as MMF: same likelihoods (worst difference %.2g)\n", worst < 1e-3 ? "ok" : "not ok", worst);
	hmm_free(&bin);
	hmm_free(&back);
	remove(path);
	return 0;
}
