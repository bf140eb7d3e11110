/* iface-train-gmm - train the clean-speech GMM that iface-denoise's particle
 * filter uses as its prior (log-mel features of pfdenoise.h).  See
 * man/iface-train-gmm.1; `make gmm` runs it on Debian's pocketsphinx-testdata. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "audio/audio.h"
#include "denoise/gmm.h"
#include "denoise/pfdenoise.h"
#include "util/cli.h"
#include "util/die.h"
#include "util/output.h"

static const char usage[] =
"usage: iface-train-gmm [-k K] [-i ITERS] [-g GAINS] [-s SEED] [-o OUT] AUDIO...\n"
"\n"
"Train a diagonal-covariance Gaussian mixture on the log-mel spectra (24\n"
"bands, 10 ms frames: the features of iface-denoise) of clean speech, and\n"
"write it as an iface-gmm 1 text file.  Each file is scaled to a peak of\n"
"-1 dBFS and its frames are used at each of GAINS (default -20, -10 and 0 dB)\n"
"so that the prior covers speech recorded at different levels.\n"
"\n"
"  -k, --components K   mixture components (1-256, default 16)\n"
"  -i, --iterations N   EM iterations (1-1000, default 30)\n"
"  -g, --gains LIST     comma-separated gains in dB (-60 to 20, at most 16;\n"
"                       default -20,-10,0)\n"
"  -s, --seed N         seed of the initialisation (default 1)\n"
"  -o, --output OUT     write to OUT (atomically) instead of stdout\n"
"  -h, --help           show this help\n"
"      --version        show the version\n";

enum { MAX_GAINS = 16 };

int main(int argc, char **argv)
{
	static const struct option options[] = {
		{ "components", required_argument, 0, 'k' },
		{ "iterations", required_argument, 0, 'i' },
		{ "gains", required_argument, 0, 'g' },
		{ "seed", required_argument, 0, 's' },
		{ "output", required_argument, 0, 'o' },
		CLI_OPTIONS_END,
	};
	int k = 16, iters = 30;
	double gains_db[MAX_GAINS] = { -20, -10, 0 };
	size_t ng = 3;
	unsigned long seed = 1;
	const char *out_path = "-";
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "k:i:g:s:o:h", options, NULL)) != -1;) {
		switch (c) {
		case 'k': k = (int)cli_integer("--components", optarg, 1, 256); break;
		case 'i': iters = (int)cli_integer("--iterations", optarg, 1, 1000); break;
		case 'g': ng = cli_number_list("--gains", optarg, -60, 20, gains_db, MAX_GAINS); break;
		case 's': seed = (unsigned long)cli_integer("--seed", optarg, 0, 4294967295L); break;
		case 'o': out_path = optarg; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	if (optind >= argc)
		die_usage("no training audio given (see --help)");

	float *data = NULL;
	size_t n = 0, cap = 0;
	double seconds = 0;
	for (int f = optind; f < argc; f++) {
		struct audio a;
		audio_read(&a, argv[f], PF_RATE);
		float peak = 0;
		for (size_t i = 0; i < a.count; i++)
			peak = fmaxf(peak, fabsf(a.samples[i]));
		if (peak <= 0)
			die_input(argv[f], 0, "the audio is silent: nothing to train on");
		seconds += audio_duration(&a);
		for (size_t j = 0; j < ng; j++) {
			float scale = (float)(pow(10, (gains_db[j] - 1) / 20) / peak);
			float *x = xmalloc(sizeof(float) * (a.count ? a.count : 1));
			for (size_t i = 0; i < a.count; i++)
				x[i] = a.samples[i] * scale;
			size_t nf;
			float *y = pf_logmel(x, a.count, &nf);
			GROW(data, cap, (n + nf) * PF_BANDS);
			memcpy(data + n * PF_BANDS, y, sizeof(float) * nf * PF_BANDS);
			n += nf;
			free(y);
			free(x);
		}
		audio_free(&a);
	}
	if (n < (size_t)k)
		die_usage("%zu frames of speech are too few for %d components", n, k);
	struct gmm g;
	gmm_train(&g, data, n, PF_BANDS, k, iters, 0.01, seed);
	char line[512];  /* the longest: the files line with 16 gains */
	snprintf(line, sizeof line, "feature=logmel%d rate=%d frame=%d hop=%d nfft=%d", PF_BANDS, PF_RATE, PF_FRAME, PF_HOP, PF_NFFT);
	gmm_add_meta(&g, line);
	char gains_text[16 * MAX_GAINS] = "";  /* "%g," of each gain: at most 14 bytes */
	for (size_t i = 0, len = 0; i < ng; i++)
		len += (size_t)snprintf(gains_text + len, sizeof gains_text - len, "%s%g", i ? "," : "", gains_db[i]);
	snprintf(line, sizeof line, "files=%d seconds=%.1f vectors=%zu gains_db=%s iterations=%d seed=%lu",
	         argc - optind, seconds, n, gains_text, iters, seed);
	gmm_add_meta(&g, line);
	snprintf(line, sizeof line, "avg_loglik=%.4f", gmm_avg_loglik(&g, data, n));
	gmm_add_meta(&g, line);

	struct output out;
	output_open(&out, out_path);
	gmm_write(&g, out.mem);
	output_commit(&out);
	gmm_free(&g);
	free(data);
	return 0;
}
