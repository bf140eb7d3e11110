/* scripts/tracking-error.c - how far the particle filter's noise estimate is
 * from the true noise, and how much of that the speech causes: for
 * scripts/bench-denoise --tracking (built by make bench-tools against libiface.a).
 *   tracking-error MIX.est ALONE.est NOISE.wav CLEAN.wav [...4 more...]
 * MIX.est: iface-denoise --estimates of the mix of CLEAN and NOISE;
 * ALONE.est: the same for NOISE alone (what the tracker does without the
 * speech).  The truth per frame and band is the noise's log band power
 * averaged over +-50 ms (pf_logmel_smoothed, the --known-noise estimate).
 * Cells (frame, band) are binned by their true speech-to-noise ratio
 * (natural log of the clean band power over the true noise's); per bin the
 * share of cells, the mean (bias) and standard deviation of estimate minus
 * truth with the speech and alone, and the leak: the difference of the two
 * biases, what the speech adds to the noise estimate. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "audio/audio.h"
#include "denoise/pfdenoise.h"
#include "util/die.h"

enum { NBINS = 4 };
static const double edges[NBINS + 1] = { -INFINITY, -2, 0, 2, INFINITY };
static const char *const names[NBINS] = { "<-2", "-2..0", "0..2", ">=2" };

struct moments { double n, sum, sum2; };

static void add(struct moments *m, double v)
{
	m->n++;
	m->sum += v;
	m->sum2 += v * v;
}

static double mean(const struct moments *m) { return m->n ? m->sum / m->n : 0; }

static double sd(const struct moments *m)
{
	double mu = mean(m);
	return m->n > 1 ? sqrt(fmax(m->sum2 / m->n - mu * mu, 0)) : 0;
}

int main(int argc, char **argv)
{
	set_progname(argv[0]);
	if (argc < 5 || (argc - 1) % 4)
		die_usage("usage: tracking-error MIX.est ALONE.est NOISE.wav CLEAN.wav [...]");
	struct moments with[NBINS] = { 0 }, alone[NBINS] = { 0 };
	double cells = 0;
	for (int i = 1; i < argc; i += 4) {
		struct pf_estimates mix, noise_only;
		pf_estimates_read(&mix, argv[i]);
		pf_estimates_read(&noise_only, argv[i + 1]);
		struct audio n, c;
		audio_read(&n, argv[i + 2], PF_RATE);
		audio_read(&c, argv[i + 3], PF_RATE);
		size_t tn, tc;
		float *truth = pf_logmel_smoothed(n.samples, n.count, PF_KNOWN_SPAN, &tn);
		float *clean = pf_logmel(c.samples, c.count, &tc);
		if (mix.nframes != tn || noise_only.nframes != tn || tc != tn)
			die_input(argv[i], 0, "%zu frames, %s %zu, %s %zu, %s %zu: not one take", mix.nframes,
			          argv[i + 1], noise_only.nframes, argv[i + 2], tn, argv[i + 3], tc);
		for (size_t j = 0; j < tn * PF_BANDS; j++) {
			double snr = clean[j] - truth[j];
			int b = 0;
			while (b < NBINS - 1 && snr >= edges[b + 1])
				b++;
			add(&with[b], mix.noise[j] - truth[j]);
			add(&alone[b], noise_only.noise[j] - truth[j]);
			cells++;
		}
		free(truth);
		free(clean);
		audio_free(&n);
		audio_free(&c);
		pf_estimates_free(&mix);
		pf_estimates_free(&noise_only);
	}
	printf("%-8s %6s  %14s  %14s  %6s\n", "S/N", "cells", "with speech", "noise alone", "leak");
	printf("%-8s %6s  %6s %7s  %6s %7s  %6s\n", "(ln)", "%", "bias", "sd", "bias", "sd", "");
	for (int b = 0; b < NBINS; b++)
		printf("%-8s %6.1f  %+6.2f %7.2f  %+6.2f %7.2f  %+6.2f\n", names[b], 100 * with[b].n / cells,
		       mean(&with[b]), sd(&with[b]), mean(&alone[b]), sd(&alone[b]), mean(&with[b]) - mean(&alone[b]));
	return 0;
}
