/* iface-export - phoneme or key streams out to animation tools' formats
 * (Praat, HTK, Julius, Moho/OpenToonz, MMD, glTF).  See man/iface-export.1. */
#include <stddef.h>

#include "export/export.h"
#include "util/cli.h"
#include "util/die.h"

static const char usage[] =
"usage: iface-export --format FORMAT [-c CHARACTER] [--audio AUDIO] [--fps N]\n"
"                    [--extended-shapes GHX] [--min-frames N]\n"
"                    [-o OUT] [STREAM|-]\n"
"\n"
"Write a key stream (iface-keys 1) or a phoneme stream (iface-phonemes 1,\n"
".lab, Audacity or HTK labels) in a format another tool reads; the stream's\n"
"header tells which it is.\n"
"\n"
"From keys:\n"
"  json      the keys as JSON (schema in the man page)\n"
"  moho      Moho/OpenToonz/Papagayo switch data (MohoSwitch1): Preston Blair\n"
"            mouths AI E O U etc L WQ MBP FV rest\n"
"  rhubarb-tsv, rhubarb-json, rhubarb-xml\n"
"            the mouth cues Rhubarb Lip Sync writes (mouths A-F, G H X)\n"
"  vmd       MikuMikuDance morph motion: morphs あ い う え お at 30 fps\n"
"  glb       binary glTF 2.0: the character (-c) with one morph target per\n"
"            shape and a LINEAR morph-weight animation\n"
"From phonemes:\n"
"  textgrid  Praat TextGrid (long text format): words and phones tiers\n"
"  json      phones (and words when the stream has them) as JSON\n"
"  htk       HTK label file (times in 100 ns units, scores)\n"
"  lab       Julius segmentation-kit .lab (seconds)\n"
"  phonemes  the phoneme stream itself (e.g. from a .lab or HTK file)\n"
"\n"
"  -f, --format FORMAT   the output format (above)\n"
"  -c, --character DIR   character folder (glb: required; vmd: model name)\n"
"  -a, --audio AUDIO     the animation lasts as long as this audio (glb, json;\n"
"                        default: until the last key)\n"
"      --fps N           frames per second: moho's frames, rhubarb's\n"
"                        --min-frames (default 24)\n"
"      --extended-shapes S  rhubarb: the extended mouths to use, any of GHX\n"
"                        (default GHX; \"\" for the basic A-F alone)\n"
"      --min-frames N    rhubarb: cues on frames, each at least N long\n"
"  -o, --output OUT      write to OUT (atomically) instead of stdout\n"
"  -h, --help            show this help\n"
"      --version         show the version\n";

int main(int argc, char **argv)
{
	enum { OPT_FPS = 256, OPT_EXTENDED, OPT_MIN_FRAMES, OPT_VERSION };
	static const struct option options[] = {
		{ "format", required_argument, 0, 'f' },
		{ "character", required_argument, 0, 'c' },
		{ "audio", required_argument, 0, 'a' },
		{ "fps", required_argument, 0, OPT_FPS },
		{ "extended-shapes", required_argument, 0, OPT_EXTENDED },
		{ "min-frames", required_argument, 0, OPT_MIN_FRAMES },
		{ "output", required_argument, 0, 'o' },
		{ "help", no_argument, 0, 'h' },
		{ "version", no_argument, 0, OPT_VERSION },
		{ 0, 0, 0, 0 },
	};
	struct export_options o = { .output = "-" };
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "f:c:a:o:h", options, NULL)) != -1;) {
		switch (c) {
		case 'f': o.format = optarg; break;
		case 'c': o.character = optarg; break;
		case 'a': o.audio = optarg; break;
		case OPT_FPS: o.fps = cli_number("--fps", optarg, 1, 1000); break;
		case OPT_EXTENDED: o.extended_shapes = optarg; break;
		case OPT_MIN_FRAMES: o.min_frames = (int)cli_integer("--min-frames", optarg, 1, 1000); break;
		case 'o': o.output = optarg; break;
		case 'h': cli_help(usage);
		case OPT_VERSION: cli_version();
		default: cli_bad_option(argv);
		}
	}
	o.input = cli_one_input(argc, argv);
	if (!o.format)
		die_usage("which format? --format is required (see --help)");
	export_run(&o);
	return 0;
}
