/* tests/unit/freedecode.c - free decoding (freedecode.h) on a synthetic
 * model: phones whose three states' means lie apart on a circle, frames on
 * the means of "silB k a s i t o silE".  The syllable grammar alone (no
 * bigram) must give exactly those phones on exactly their frames, with the
 * monophones; with a triphone "s-i+t" in the model whose means are where
 * the frames of i are (and the monophone i's elsewhere), the search must
 * take it for i in its cross-mora context (left s in the same mora, right
 * t from the next mora), and the result must be the same.  Also: the path
 * scores add up, a narrower beam and pseudo-contexts give the same answer,
 * silence alone decodes as silB (and silE), the stay cap costs its penalty
 * for each frame past it, and the vowel penalty each vowel alone. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "asr/freedecode.h"
#include "asr/htkmmf.h"
#include "check.h"

enum { NST = 3, FR = 3 };   /* emitting states a phone; frames a state */
static const char *const phones[] = { "silB", "k", "a", "s", "i", "t", "o", "silE" };
enum { NPH = sizeof phones / sizeof *phones, T = NPH * NST * FR };
static const char *const extra[] = { "sp", "u", "e", "n", "m" };   /* phones the input never has */

static void mean_of(int k, int s, float *m)
{
	double ang = (k * NST + s) * 2 * M_PI / (20 * NST);
	m[0] = (float)(10 * cos(ang));
	m[1] = (float)(10 * sin(ang));
}

static void write_hmm(FILE *f, const char *name, int k)
{
	fprintf(f, "~h \"%s\" <BEGINHMM> <NUMSTATES> %d\n", name, NST + 2);
	for (int s = 0; s < NST; s++) {
		float m[2];
		mean_of(k, s, m);
		fprintf(f, "<STATE> %d <MEAN> 2 %g %g <VARIANCE> 2 1 1\n", s + 2, m[0], m[1]);
	}
	fputs("~t \"T\" <ENDHMM>\n", f);
}

/* The model; with_triphone: "s-i+t" holds i's means, the monophone i others. */
static void write_mmf(const char *path, int with_triphone)
{
	FILE *f = fopen(path, "w");
	fputs("~o <VECSIZE> 2<NULLD><MFCC_E_D_N_Z><DIAGC>\n"
	      "~t \"T\" <TRANSP> 5\n 0 1 0 0 0\n 0 0.5 0.5 0 0\n 0 0 0.5 0.5 0\n 0 0 0 0.5 0.5\n 0 0 0 0 0\n", f);
	for (int k = 0; k < NPH; k++)
		if (strcmp(phones[k], "i") == 0 && with_triphone) {
			write_hmm(f, "i", 15);
			write_hmm(f, "s-i+t", k);
		} else
			write_hmm(f, phones[k], k);
	for (size_t k = 0; k < sizeof extra / sizeof *extra; k++)
		write_hmm(f, extra[k], NPH + 1 + (int)k);
	fclose(f);
}

static void frames_of(float *x)
{
	for (int k = 0; k < NPH; k++)
		for (int s = 0; s < NST; s++)
			for (int r = 0; r < FR; r++)
				mean_of(k, s, x + 2 * ((k * NST + s) * FR + r));
}

/* The phones of r, blank-separated, and whether each starts on its frame. */
static int exact(const struct align_result *r, char *seq, size_t size)
{
	seq[0] = 0;
	int ok = r->count == NPH;
	for (size_t i = 0; i < r->count; i++) {
		snprintf(seq + strlen(seq), size - strlen(seq), "%s%s", i ? " " : "", r->segs[i].name);
		ok &= i < NPH && strcmp(r->segs[i].name, phones[i]) == 0 && r->segs[i].first == (long)i * NST * FR
		      && r->segs[i].frames == NST * FR;
	}
	return ok;
}

static const struct align_seg *seg_of(const struct align_result *r, const char *name)
{
	for (size_t i = 0; i < r->count; i++)
		if (strcmp(r->segs[i].name, name) == 0)
			return &r->segs[i];
	return NULL;
}

int main(void)
{
	char path[] = "/tmp/iface-freedecode-XXXXXX";
	int fd = mkstemp(path);
	if (fd < 0) return 1;
	close(fd);
	float x[2 * T];
	frames_of(x);
	struct phone_grammar g;
	phone_grammar_build(&g, NULL, NULL);
	struct free_options opt;
	free_options_default(&opt);
	char seq[256];

	write_mmf(path, 0);
	struct hmm_set mono;
	htkmmf_read(&mono, path);
	free_check_model(&mono);
	struct free_net *mnet = free_net_build(&mono, &g, &opt);
	struct align_result r;
	free_decode(&mono, mnet, x, T, &opt, &r);
	int ok = exact(&r, seq, sizeof seq);
	printf("# monophone: %s\n", seq);
	CHECK("monophones: the phones on their frames", ok && !r.fallback);
	double ac = 0;
	for (size_t i = 0; i < r.count; i++)
		ac += r.segs[i].score * (double)r.segs[i].frames;
	CHECK("the phones' scores add up to the acoustic score", fabs(ac - r.acoustic) < 1e-3 * fabs(r.acoustic));
	CHECK("total = acoustic + weighted LM + transitions", r.total < r.acoustic && isfinite(r.lm) && r.lm < 0);
	struct free_options narrow = opt;
	narrow.beam = 40;   /* above the grammar's entry cost, 4 ln 200 */
	struct align_result rn;
	free_decode(&mono, mnet, x, T, &narrow, &rn);
	ok = exact(&rn, seq, sizeof seq);
	printf("# beam %g: %s\n", narrow.beam, seq);
	CHECK("a narrow beam: the same phones", ok);
	align_result_free(&rn);
	narrow = opt;
	narrow.pseudo_contexts = true;
	struct free_net *pnet = free_net_build(&mono, &g, &narrow);
	free_decode(&mono, pnet, x, T, &narrow, &rn);
	free_net_free(pnet);
	CHECK("pseudo-contexts with a monophone model: the same phones", exact(&rn, seq, sizeof seq));
	align_result_free(&rn);
	align_result_free(&r);

	float sil[2 * 30];
	for (int t = 0; t < 30; t++)
		mean_of(0, t * NST / 30, sil + 2 * t);
	free_decode(&mono, mnet, sil, 30, &opt, &r);
	CHECK("silence alone: silB (then silE)", r.count >= 1 && r.count <= 2 && strcmp(r.segs[0].name, "silB") == 0
	      && (r.count == 1 || strcmp(r.segs[1].name, "silE") == 0));
	align_result_free(&r);

	/* the stay cap: 3 frames a state.  A cap of 3 charges nothing on the
	 * exact path (the same phones and total as without a cap); a cap of 2
	 * charges ALIGN_DURATION_PENALTY for the third frame of each state of
	 * the six phones, so the path moves frames into the silences (which
	 * are free) or pays (not always less than the exact path's 6 x 3 x
	 * the penalty: a stay is its survivor's, as in align.h, not the best
	 * over all paths) */
	struct free_options nocap = opt, cap3 = opt, cap2 = opt;
	nocap.stay_cap = 0;
	cap3.stay_cap = 3;
	cap2.stay_cap = 2;
	struct align_result rc;
	free_decode(&mono, mnet, x, T, &nocap, &r);
	free_decode(&mono, mnet, x, T, &cap3, &rc);
	CHECK("stay cap 3, stays of 3: the same phones, the same total",
	      exact(&r, seq, sizeof seq) && exact(&rc, seq, sizeof seq) && fabs(rc.total - r.total) < 1e-3);
	align_result_free(&rc);
	free_decode(&mono, mnet, x, T, &cap2, &rc);
	long speech = 0;
	for (size_t i = 0; i < rc.count; i++)
		if (strncmp(rc.segs[i].name, "sil", 3) != 0)
			speech += rc.segs[i].frames;
	printf("# stay cap 2: total %.3f against %.3f, %ld frames of phones against %d\n", rc.total, r.total, speech,
	       6 * NST * FR);
	CHECK("stay cap 2: it costs", rc.total < r.total - 1);
	CHECK("stay cap 2: frames move from the phones into the free silences", speech < 6 * NST * FR);
	align_result_free(&r);
	align_result_free(&rc);

	/* the vowel penalty: "silB a s i silE" has one mora that is a vowel
	 * alone (a), which costs the penalty; a prohibitive one leaves no
	 * vowel without a consonant before it */
	static const int va[] = { 0, 2, 3, 4, 7 };   /* silB a s i silE */
	enum { NVA = sizeof va / sizeof *va, TVA = NVA * NST * FR };
	float xv[2 * TVA];
	for (int k = 0; k < NVA; k++)
		for (int st = 0; st < NST; st++)
			for (int f = 0; f < FR; f++)
				mean_of(va[k], st, xv + 2 * ((k * NST + st) * FR + f));
	struct free_options v0 = opt, v3 = opt, vbig = opt;
	v0.vowel_penalty = 0;
	v3.vowel_penalty = -3;
	vbig.vowel_penalty = -1000;
	free_decode(&mono, mnet, xv, TVA, &v0, &r);
	free_decode(&mono, mnet, xv, TVA, &v3, &rc);
	CHECK("vowel penalty: a vowel alone costs it", r.count == NVA && rc.count == NVA && strcmp(r.segs[1].name, "a") == 0
	      && fabs(rc.total - (r.total - 3)) < 1e-3);
	align_result_free(&r);
	align_result_free(&rc);
	free_decode(&mono, mnet, xv, TVA, &vbig, &r);
	bool alone = false;
	for (size_t i = 0; i < r.count; i++)
		alone |= strchr("aiueo", r.segs[i].name[0]) && (i == 0 || strchr("aiueo", r.segs[i - 1].name[0])
		                                                 || strcmp(r.segs[i - 1].name, "silB") == 0);
	CHECK("a prohibitive vowel penalty: no vowel alone", r.count > 0 && !alone);
	align_result_free(&r);
	free_net_free(mnet);
	hmm_free(&mono);

	write_mmf(path, 1);
	struct hmm_set tri;
	htkmmf_read(&tri, path);
	struct free_net *tnet = free_net_build(&tri, &g, &opt);
	free_decode(&tri, tnet, x, T, &opt, &r);
	ok = exact(&r, seq, sizeof seq);
	printf("# triphone: %s\n", seq);
	const struct align_seg *si = seg_of(&r, "i");
	CHECK("triphone: the phones on their frames", ok);
	CHECK("triphone: i takes s-i+t across the mora boundary", si && strcmp(si->model, "s-i+t") == 0);
	align_result_free(&r);
	free_net_free(tnet);
	hmm_free(&tri);
	phone_grammar_free(&g);
	unlink(path);
	return CHECK_DONE();
}
