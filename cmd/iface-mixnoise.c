/* iface-mixnoise - add noise to speech at a given signal-to-noise ratio,
 * for the noise-robustness benchmarks (doc/design.md "Measuring", paper
 * Tables 1-3).  See man/iface-mixnoise.1. */
#include "audio/audio.h"
#include "audio/mixnoise.h"
#include "util/cli.h"
#include "util/die.h"

static const char usage[] =
"usage: iface-mixnoise -n NOISE -s SNR [--offset SEC] [--float] [--noise-out FILE]\n"
"                      [-o OUT] [AUDIO|-]\n"
"\n"
"Add NOISE to AUDIO so that the ratio of their mean powers over the whole\n"
"file is SNR dB; the noise is read from SEC seconds on and looped.  Writes a\n"
"16-bit WAV at AUDIO's rate (scaled down as a whole if it would clip).\n"
"\n"
"  -n, --noise NOISE   the noise recording (any format; resampled)\n"
"  -s, --snr DB        signal-to-noise ratio in dB (-30 to 60)\n"
"      --offset SEC    where in the noise to start (default 0)\n"
"      --float         write 32-bit float samples, never scaled down\n"
"      --noise-out FILE  also write the noise as it was added (same format)\n"
"  -o, --output OUT    write to OUT (atomically) instead of stdout\n"
"  -h, --help          show this help\n"
"      --version       show the version\n";

int main(int argc, char **argv)
{
	enum { OPT_OFFSET = CLI_OPT_LONG, OPT_FLOAT, OPT_NOISE_OUT };
	static const struct option options[] = {
		{ "noise", required_argument, 0, 'n' },
		{ "snr", required_argument, 0, 's' },
		{ "offset", required_argument, 0, OPT_OFFSET },
		{ "float", no_argument, 0, OPT_FLOAT },
		{ "noise-out", required_argument, 0, OPT_NOISE_OUT },
		{ "output", required_argument, 0, 'o' },
		CLI_OPTIONS_END,
	};
	const char *noise_path = NULL, *out_path = "-", *noise_out = NULL;
	double snr = 0, offset = 0;
	bool have_snr = false, float_out = false;
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "n:s:o:h", options, NULL)) != -1;) {
		switch (c) {
		case 'n': noise_path = optarg; break;
		case 's': snr = cli_number("--snr", optarg, -30, 60); have_snr = true; break;
		case OPT_OFFSET: offset = cli_number("--offset", optarg, 0, 1e6); break;
		case OPT_FLOAT: float_out = true; break;
		case OPT_NOISE_OUT: noise_out = optarg; break;
		case 'o': out_path = optarg; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	if (!noise_path || !have_snr)
		die_usage("give the noise (-n) and the SNR (-s) (see --help)");
	const char *in_path = cli_one_input(argc, argv);
	struct audio speech, noise, added;
	audio_read(&speech, in_path, 0);
	audio_read(&noise, noise_path, speech.rate);
	if (mixnoise_scaled(&speech, &noise, snr, offset, &added))
		mixnoise_add(&speech, &added, !float_out);
	void (*write)(const struct audio *, const char *) = float_out ? audio_write_wav_float : audio_write_wav;
	if (noise_out)
		write(&added, noise_out);
	write(&speech, out_path);
	audio_free(&speech);
	audio_free(&noise);
	audio_free(&added);
	return 0;
}
