/* tests/unit/align_duration.c - the duration prior of the forced alignment
 * (align.h): a synthetic utterance of ten 3-state phones, 6 frames each (2
 * a state), whose frames sit on the states' means, where a burst of noise
 * covers phones 3 to 7 (30 frames).  Every mean lies on a circle of radius
 * 10 around the burst's point, that of phone 2's last state a little nearer
 * (9.9), so that this state explains the burst better by about 1 (log) a
 * frame: without the prior it holds the burst and phones 3-7 are squeezed
 * into its last 15 frames (phone 3 starts 15 frames late); with it the stay
 * costs 2 a frame past the cap (here 10 frames) and the path moves on.
 * Also: clean frames align exactly with and without the prior, and the cap
 * follows the utterance's speaking rate. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "asr/align.h"
#include "asr/htkmmf.h"

static int failed;
static void check(int ok, const char *what)
{
	printf("%s %s\n", ok ? "ok" : "not ok", what);
	failed |= !ok;
}

enum { NPH = 10, PH_FRAMES = 6, SIL = 5, T = 2 * SIL + NPH * PH_FRAMES, BURST_FROM = SIL + 2 * PH_FRAMES, BURST_LEN = 30 };
static const char *const names[NPH] = { "a", "i", "u", "e", "o", "k", "s", "t", "n", "m" };

/* the mean of state s (0-2) of phone i */
static void mean_of(int i, int s, float *x)
{
	double r = i == 1 && s == 2 ? 9.9 : 10, ang = (i * 3 + s) * 2 * M_PI / (3 * NPH);
	x[0] = (float)(r * cos(ang));
	x[1] = (float)(r * sin(ang));
}

static void write_mmf(const char *path)
{
	FILE *f = fopen(path, "w");
	fputs("~o <VECSIZE> 2<NULLD><MFCC_E_D_N_Z><DIAGC>\n"
	      "~t \"T\" <TRANSP> 5\n 0 1 0 0 0\n 0 0.5 0.5 0 0\n 0 0 0.5 0.5 0\n 0 0 0 0.5 0.5\n 0 0 0 0 0\n", f);
	for (int i = 0; i <= NPH; i++) {
		fprintf(f, "~h \"%s\" <BEGINHMM> <NUMSTATES> 5\n", i < NPH ? names[i] : "sil");
		for (int s = 0; s < 3; s++) {
			float m[2] = { 30, 30 };   /* the silence: far from everything */
			if (i < NPH) mean_of(i, s, m);
			fprintf(f, "<STATE> %d <MEAN> 2 %g %g <VARIANCE> 2 1 1\n", s + 2, m[0], m[1]);
		}
		fputs("~t \"T\" <ENDHMM>\n", f);
	}
	fclose(f);
}

/* first frame of phone k (0-based) in r, or -1 */
static long onset(const struct align_result *r, int k)
{
	int seen = 0;
	for (size_t i = 0; i < r->count; i++)
		if (strcmp(r->segs[i].name, "sil") != 0 && seen++ == k)
			return r->segs[i].first;
	return -1;
}

static void run(const struct hmm_set *set, const float *x, double duration, struct align_result *r)
{
	struct align_options opt = { .duration = duration };
	align_run(set, x, T, names, NPH, NULL, &opt, r);
}

int main(void)
{
	char path[] = "/tmp/iface-align-duration-XXXXXX";
	int fd = mkstemp(path);
	if (fd < 0) return 1;
	close(fd);
	write_mmf(path);
	struct hmm_set set;
	htkmmf_read(&set, path);
	remove(path);

	float x[T * 2];
	for (int t = 0; t < T; t++) {
		int ph = t < SIL ? -1 : t >= SIL + NPH * PH_FRAMES ? -1 : (t - SIL) / PH_FRAMES;
		if (ph < 0) { x[2 * t] = 30; x[2 * t + 1] = 30; }
		else mean_of(ph, (t - SIL) % PH_FRAMES / 2, x + 2 * t);
	}
	struct align_result clean_on, clean_off;
	run(&set, x, 0, &clean_on);
	run(&set, x, -1, &clean_off);
	int exact = 1;
	for (int k = 0; k < NPH; k++)
		exact &= onset(&clean_on, k) == SIL + k * PH_FRAMES && onset(&clean_off, k) == SIL + k * PH_FRAMES;
	check(exact, "clean frames: every phone where it is, with and without the prior");
	check(clean_on.duration_cap == 10 && clean_off.duration_cap == 0,
	      "cap = 4 x 70 frames / 30 states, rounded up; none with duration < 0");

	for (int t = BURST_FROM; t < BURST_FROM + BURST_LEN; t++)
		x[2 * t] = x[2 * t + 1] = 0;
	struct align_result on, off;
	run(&set, x, 0, &on);
	run(&set, x, -1, &off);
	long true_on = BURST_FROM, late_off = onset(&off, 2) - true_on, late_on = onset(&on, 2) - true_on;
	printf("# phone 3 starts %ld frames late without the prior, %ld with it\n", late_off, late_on);
	check(late_off >= 12, "burst, no prior: phone 2 holds the burst (the drift this guards against)");
	check(late_on >= 0 && late_on <= 8, "burst, default prior: phone 3 starts within 8 frames of the burst");
	long after = SIL + 8 * PH_FRAMES;
	check(onset(&on, 8) == after && onset(&off, 8) == after, "after the burst: phone 9 in place either way");

	align_result_free(&clean_on);
	align_result_free(&clean_off);
	align_result_free(&on);
	align_result_free(&off);
	hmm_free(&set);
	return failed;
}
