/* iface-denoise - noisy speech in, suppressed speech out (paper §3): the
 * particle filter of Fujimoto & Nakamura (default) or a log-MMSE baseline.
 * See man/iface-denoise.1. */
#include <stdlib.h>
#include <string.h>

#include "audio/audio.h"
#include "denoise/gmm.h"
#include "denoise/logmmse.h"
#include "denoise/pfdenoise.h"
#include "util/cli.h"
#include "util/datadir.h"
#include "util/die.h"

static const char usage[] =
"usage: iface-denoise [--method pf|logmmse] [options] [-o OUT] [AUDIO|-]\n"
"\n"
"Suppress background noise in speech.  Reads any audio libsndfile reads (any\n"
"rate, any channels: downmixed, resampled to 16 kHz) and writes a complete\n"
"16 kHz mono 16-bit WAV of the same duration, sample-aligned (no delay).\n"
"\n"
"  -m, --method M       pf (default): particle-filter noise tracking with a\n"
"                       clean-speech GMM prior and a Wiener gain per mel band;\n"
"                       logmmse: log-MMSE estimator, minimum statistics\n"
"  -g, --gmm FILE       clean-speech GMM for pf (default: the installed\n"
"                       acoustic-models/denoise-gmm.txt)\n"
"  -p, --particles N    number of particles for pf (1-1024, default 32)\n"
"  -w, --walk SD        random-walk standard deviation per band and frame,\n"
"                       natural-log units (0-5, default 0.5)\n"
"  -a, --polyak BETA    Polyak averaging rate fed back into the transition\n"
"                       (0-1, default 0.3; 1 = no averaging)\n"
"  -r, --anchor RHO     pull of the transition toward the minimum-statistics\n"
"                       noise floor per frame (0-1, default 0.2)\n"
"  -f, --floor DB       lowest gain in dB (-80 to 0, default -25); for pf,\n"
"                       in stretches of noise only\n"
"  -F, --speech-floor DB  pf: lowest gain within 1.5 s of speech (-80 to 0,\n"
"                       default -16: deeper suppression there costs\n"
"                       alignment accuracy)\n"
"  -l, --lookahead N    pf: per band the largest gain of the frame and the\n"
"                       next N (0-10 frames of 10 ms, default 2; 0 = off)\n"
"  -x, --mix FRACTION   pf: near speech (where the floor is --speech-floor),\n"
"                       pass FRACTION of the input unsuppressed: the gain is\n"
"                       FRACTION + (1 - FRACTION) x the floored gain (0-1,\n"
"                       default 0; noise-only stretches are not mixed)\n"
"  -1, --forward-only   pf: one sweep forward in time instead of a forward\n"
"                       and a backward sweep (per band the larger noise\n"
"                       estimate of the two; less accurate alignment at 0 dB)\n"
"  -s, --seed N         random-number seed for pf (default 1)\n"
"  -N, --known-noise FILE  pf, for measurements: the noise is not tracked but\n"
"                       read from FILE (the noise alone, as long as the input,\n"
"                       e.g. the mix minus the clean speech); the clean estimate\n"
"                       is the prior's given it (a ceiling of the filter)\n"
"      --known-span MS  the known noise is averaged over +-MS milliseconds\n"
"                       (0-60000, default 50): how closely a perfect tracker\n"
"                       would follow the noise\n"
"  -E, --estimates FILE pf, for measurements: also write the per-frame\n"
"                       log-mel observation, noise and clean estimates behind\n"
"                       the gain to FILE (text, iface-denoise-estimates 1;\n"
"                       - is standard output, with -o OUT for the WAV)\n"
"  -o, --output OUT     write to OUT (atomically) instead of stdout\n"
"  -h, --help           show this help\n"
"      --version        show the version\n";

int main(int argc, char **argv)
{
	enum { OPT_KNOWN_SPAN = CLI_OPT_LONG };
	static const struct option options[] = {
		{ "method", required_argument, 0, 'm' },
		{ "gmm", required_argument, 0, 'g' },
		{ "particles", required_argument, 0, 'p' },
		{ "walk", required_argument, 0, 'w' },
		{ "polyak", required_argument, 0, 'a' },
		{ "anchor", required_argument, 0, 'r' },
		{ "floor", required_argument, 0, 'f' },
		{ "speech-floor", required_argument, 0, 'F' },
		{ "seed", required_argument, 0, 's' },
		{ "lookahead", required_argument, 0, 'l' },
		{ "mix", required_argument, 0, 'x' },
		{ "forward-only", no_argument, 0, '1' },
		{ "known-noise", required_argument, 0, 'N' },
		{ "estimates", required_argument, 0, 'E' },
		{ "known-span", required_argument, 0, OPT_KNOWN_SPAN },
		{ "output", required_argument, 0, 'o' },
		CLI_OPTIONS_END,
	};
	const char *method = "pf", *gmm_path = NULL, *out_path = "-", *noise_path = NULL, *estimates_path = NULL;
	struct pf_options pf;
	int known_span_given = 0;
	struct logmmse_options lm;
	pf_default_options(&pf);
	logmmse_default_options(&lm);
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "m:g:p:w:a:r:f:F:l:x:s:1N:E:o:h", options, NULL)) != -1;) {
		switch (c) {
		case 'm': method = optarg; break;
		case 'g': gmm_path = optarg; break;
		case 'p': pf.particles = (int)cli_integer("--particles", optarg, 1, 1024); break;
		case 'w': pf.walk_sd = cli_number("--walk", optarg, 0, 5); break;
		case 'a': pf.polyak = cli_number("--polyak", optarg, 0, 1); break;
		case 'r': pf.anchor = cli_number("--anchor", optarg, 0, 1); break;
		case 'f': pf.floor_db = lm.floor_db = cli_number("--floor", optarg, -80, 0); break;
		case 'F': pf.speech_floor_db = cli_number("--speech-floor", optarg, -80, 0); break;
		case 's': pf.seed = (unsigned long)cli_integer("--seed", optarg, 0, 4294967295L); break;
		case 'l': pf.lookahead = (int)cli_integer("--lookahead", optarg, 0, 10); break;
		case 'x': pf.raw_mix = cli_number("--mix", optarg, 0, 1); break;
		case '1': pf.smooth = 0; break;
		case 'N': noise_path = optarg; break;
		case 'E': estimates_path = optarg; break;
		case OPT_KNOWN_SPAN: /* milliseconds to frames of PF_HOP samples, rounded */
			pf.known_span = (int)((cli_integer("--known-span", optarg, 0, 60000) * (PF_RATE / 1000) + PF_HOP / 2) / PF_HOP);
			known_span_given = 1;
			break;
		case 'o': out_path = optarg; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	int use_pf = !strcmp(method, "pf");
	if (known_span_given && !noise_path)
		die_usage("--known-span: only with --known-noise");
	if (!use_pf && strcmp(method, "logmmse"))
		die_usage("--method: '%s' is neither pf nor logmmse", method);
	if (noise_path && !use_pf)
		die_usage("--known-noise: only for --method pf");
	if (estimates_path && !use_pf)
		die_usage("--estimates: only for --method pf");
	if (estimates_path && !strcmp(estimates_path, "-") && !strcmp(out_path, "-"))
		die_usage("--estimates: '-' would share standard output with the WAV (give -o OUT)");
	const char *in_path = cli_one_input(argc, argv);

	struct gmm g = { 0 };
	char *found = NULL;
	if (use_pf)
		gmm_read(&g, gmm_path ? gmm_path : (found = data_path_or_die("acoustic-models/denoise-gmm.txt")));
	struct pf_estimates est = { 0 }, *want = estimates_path ? &est : NULL;
	if (use_pf && !noise_path) {
		/* the default: the take read block by block, twice, in memory that
		 * does not grow with its length */
		struct audio_stream in;
		struct audio_writer out;
		audio_stream_open(&in, in_path, PF_RATE);
		audio_writer_open(&out, out_path, PF_RATE, false);
		pf_denoise_stream(&in, &out, &g, &pf, want);
		if (want)
			pf_estimates_write(&est, estimates_path);
		audio_writer_commit(&out);
		audio_stream_close(&in);
	} else {
		struct audio a;
		audio_read(&a, in_path, PF_RATE);
		if (noise_path) {
			struct audio n;
			audio_read(&n, noise_path, PF_RATE);
			if (n.count != a.count)
				die_input(noise_path, 0, "the known noise has %zu samples at 16 kHz, the input %zu", n.count, a.count);
			pf_denoise_known_noise(a.samples, n.samples, a.count, &g, &pf, want);
			audio_free(&n);
		} else
			logmmse_denoise(a.samples, a.count, &lm);
		if (want)
			pf_estimates_write(&est, estimates_path);
		audio_write_wav(&a, out_path);
		audio_free(&a);
	}
	pf_estimates_free(&est);
	gmm_free(&g);
	free(found);
	return 0;
}
