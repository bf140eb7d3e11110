/* iface-export - phoneme or key streams out to animation tools' formats
 * (Rhubarb Lip Sync's, Live2D Cubism, Spine, After Effects, Praat, HTK,
 * Julius, Moho/OpenToonz, MMD, glTF).  See man/iface-export.1. */
#include <stddef.h>

#include "export/export.h"
#include "util/cli.h"
#include "util/die.h"

static const char usage[] =
"usage: iface-export --format FORMAT [-c CHARACTER] [--audio AUDIO] [--fps N]\n"
"                    [--extended-shapes GHX] [--min-frames N] [--param SHAPE=NAME]...\n"
"                    [--skeleton SKELETON.json] [--slot NAME] [--animation NAME]\n"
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
"  motion3   Live2D Cubism motion (.motion3.json): ParamMouthOpenY and\n"
"            ParamMouthForm from the vowels, a curve per --param\n"
"  spine     the --skeleton's Spine JSON with a lip-sync animation: the mouth\n"
"            slot's attachments by Rhubarb's mouths, slot alpha by weight\n"
"  aftereffects  After Effects keyframe data: a Slider Control per shape\n"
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
"      --fps N           frames per second: moho's frames, rhubarb's and spine's\n"
"                        --min-frames (default 24; spine 30), motion3's Fps and\n"
"                        aftereffects' frames (default 30)\n"
"      --extended-shapes S  rhubarb, spine: the extended mouths to use, any of\n"
"                        GHX (default GHX; \"\" for the basic A-F alone)\n"
"      --min-frames N    rhubarb, spine: cues on frames, each at least N long\n"
"      --param SHAPE=NAME  motion3: a parameter id for the shape's weight;\n"
"                        spine: a slot whose alpha is the weight;\n"
"                        aftereffects: the slider's effect name (repeatable)\n"
"      --skeleton FILE   spine: the skeleton (Spine 4 JSON export)\n"
"      --slot NAME       spine: the mouth slot (default: the first named *mouth*)\n"
"      --animation NAME  spine: the animation's name (default lipsync)\n"
"  -o, --output OUT      write to OUT (atomically) instead of stdout\n"
"  -h, --help            show this help\n"
"      --version         show the version\n";

int main(int argc, char **argv)
{
	enum { OPT_FPS = CLI_OPT_LONG, OPT_EXTENDED, OPT_MIN_FRAMES, OPT_PARAM, OPT_SKELETON, OPT_SLOT, OPT_ANIMATION };
	static const struct option options[] = {
		{ "format", required_argument, 0, 'f' },
		{ "character", required_argument, 0, 'c' },
		{ "audio", required_argument, 0, 'a' },
		{ "fps", required_argument, 0, OPT_FPS },
		{ "extended-shapes", required_argument, 0, OPT_EXTENDED },
		{ "min-frames", required_argument, 0, OPT_MIN_FRAMES },
		{ "param", required_argument, 0, OPT_PARAM },
		{ "skeleton", required_argument, 0, OPT_SKELETON },
		{ "slot", required_argument, 0, OPT_SLOT },
		{ "animation", required_argument, 0, OPT_ANIMATION },
		{ "output", required_argument, 0, 'o' },
		CLI_OPTIONS_END,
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
		case OPT_PARAM: param_map_add(&o.params, optarg); break;
		case OPT_SKELETON: o.skeleton = optarg; break;
		case OPT_SLOT: o.slot = optarg; break;
		case OPT_ANIMATION: o.animation = optarg; break;
		case 'o': o.output = optarg; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	o.input = cli_one_input(argc, argv);
	if (!o.format)
		die_usage("which format? --format is required (see --help)");
	export_run(&o);
	return 0;
}
