/* iface-mixnoise - add noise to speech at a given signal-to-noise ratio,
 * for the noise-robustness benchmarks (DESIGN.md "Measuring", paper
 * Tables 1-3).  See man/iface-mixnoise.1. */
#include "anim/syncscore.h"
#include "audio/audio.h"
#include "util/cli.h"
#include "util/die.h"

static const char usage[] =
"usage: iface-mixnoise -n NOISE -s SNR [--offset SEC] [-o OUT] [AUDIO|-]\n"
"\n"
"Add NOISE to AUDIO so that the ratio of their mean powers over the whole\n"
"file is SNR dB; the noise is read from SEC seconds on and looped.  Writes a\n"
"16-bit WAV at AUDIO's rate (scaled down as a whole if it would clip).\n"
"\n"
"  -n, --noise NOISE   the noise recording (any format; resampled)\n"
"  -s, --snr DB        signal-to-noise ratio in dB (-30 to 60)\n"
"      --offset SEC    where in the noise to start (default 0)\n"
"  -o, --output OUT    write to OUT (atomically) instead of stdout\n"
"  -h, --help          show this help\n"
"      --version       show the version\n";

int main(int argc, char **argv)
{
	static const struct option options[] = {
		{ "noise", required_argument, 0, 'n' },
		{ "snr", required_argument, 0, 's' },
		{ "offset", required_argument, 0, 'O' },
		{ "output", required_argument, 0, 'o' },
		{ "help", no_argument, 0, 'h' },
		{ "version", no_argument, 0, 'V' },
		{ 0, 0, 0, 0 },
	};
	const char *noise_path = NULL, *out_path = "-";
	double snr = 0, offset = 0;
	int have_snr = 0;
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "n:s:o:h", options, NULL)) != -1;) {
		switch (c) {
		case 'n': noise_path = optarg; break;
		case 's': snr = cli_number("--snr", optarg, -30, 60); have_snr = 1; break;
		case 'O': offset = cli_number("--offset", optarg, 0, 1e6); break;
		case 'o': out_path = optarg; break;
		case 'h': cli_help(usage);
		case 'V': cli_version();
		default: cli_bad_option(argv);
		}
	}
	if (!noise_path || !have_snr)
		die_usage("give the noise (-n) and the SNR (-s) (see --help)");
	const char *in_path = cli_one_input(argc, argv);
	struct audio speech, noise;
	audio_read(&speech, in_path, 0);
	audio_read(&noise, noise_path, speech.rate);
	sync_mix_noise(&speech, &noise, snr, offset);
	audio_write_wav(&speech, out_path);
	audio_free(&speech);
	audio_free(&noise);
	return 0;
}
