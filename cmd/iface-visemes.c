/* iface-visemes - phoneme stream in, mouth-shape key stream out (paper §4.1,
 * Table 4), silences held closed.  See man/iface-visemes.1. */
#include <math.h>

#include "anim/visemes.h"
#include "render/character_load.h"
#include "render/render.h"
#include "streams/keys.h"
#include "streams/phonemes.h"
#include "util/cli.h"
#include "util/output.h"

static const char usage[] =
"usage: iface-visemes [-m TABLE] [-c CHARACTER] [--lead MS] [--release MS]\n"
"                     [--min-frames N] [--fps FPS] [-o OUT] [PHONEMES|-]\n"
"\n"
"Turn a phoneme stream (iface-phonemes 1, Julius/WaveSurfer .lab, Audacity\n"
"labels or HTK labels) into a key stream (iface-keys 1) of the five vowel\n"
"mouth shapes A I U E O, one key per phoneme at its start (paper Table 4).\n"
"Silences hold the mouth closed: it opens a lead before the first sound\n"
"after a silence and is closed a release after the last sound before it.\n"
"Keys sit on frames and at least --min-frames apart (no one-frame shapes).\n"
"\n"
"  -m, --table TABLE   viseme table to use (default: the character's, else\n"
"                      the installed characters/visemes.table)\n"
"  -c, --character DIR character folder or name: its character.conf's\n"
"                      lead, release and visemes\n"
"      --lead MS       the mouth starts to open MS before the first sound\n"
"                      after a silence (default " CLI_STR(VISEMES_DEFAULT_LEAD_MS) ")\n"
"      --release MS    the mouth is closed MS after the last sound before a\n"
"                      silence (default " CLI_STR(VISEMES_DEFAULT_RELEASE_MS) ")\n"
"      --min-frames N  every key on the nearest frame (moved at most half a\n"
"                      frame), mouth shapes at least N frames apart; 0 keeps\n"
"                      the phones' own times (default " CLI_STR(VISEMES_DEFAULT_MIN_FRAMES) ")\n"
"      --fps FPS       the frame rate the keys will be rendered at (default\n"
"                      " CLI_STR(RENDER_DEFAULT_FPS) ", iface-render's)\n"
"  -o, --output OUT    write to OUT (atomically) instead of stdout\n"
"  -h, --help          show this help\n"
"      --version       show the version\n";

int main(int argc, char **argv)
{
	enum { OPT_LEAD = CLI_OPT_LONG, OPT_RELEASE, OPT_MIN_FRAMES, OPT_FPS };
	static const struct option options[] = {
		{ "table", required_argument, 0, 'm' },
		{ "character", required_argument, 0, 'c' },
		{ "lead", required_argument, 0, OPT_LEAD },
		{ "release", required_argument, 0, OPT_RELEASE },
		{ "min-frames", required_argument, 0, OPT_MIN_FRAMES },
		{ "fps", required_argument, 0, OPT_FPS },
		{ "output", required_argument, 0, 'o' },
		CLI_OPTIONS_END,
	};
	const char *table_path = NULL, *char_dir = NULL, *out_path = "-";
	double lead = NAN, release = NAN, fps = RENDER_DEFAULT_FPS;
	int min_frames = VISEMES_DEFAULT_MIN_FRAMES;
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "m:c:o:h", options, NULL)) != -1;) {
		switch (c) {
		case 'm': table_path = optarg; break;
		case 'c': char_dir = optarg; break;
		case OPT_LEAD: lead = cli_number("--lead", optarg, 0, 1000); break;
		case OPT_RELEASE: release = cli_number("--release", optarg, 0, 1000); break;
		case OPT_MIN_FRAMES: min_frames = (int)cli_integer("--min-frames", optarg, 0, 10); break;
		case OPT_FPS: fps = cli_number("--fps", optarg, 1, 240); break;
		case 'o': out_path = optarg; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	const char *in_path = cli_one_input(argc, argv);

	struct character ch;
	if (char_dir) {
		character_load_settings(&ch, char_dir);
		if (!table_path)
			table_path = ch.viseme_table;
		if (isnan(lead)) lead = ch.lead;
		if (isnan(release)) release = ch.release;
	}
	struct visemes_options o = {
		.lead = (isnan(lead) ? VISEMES_DEFAULT_LEAD_MS : lead) / 1000,
		.release = (isnan(release) ? VISEMES_DEFAULT_RELEASE_MS : release) / 1000,
	};

	struct viseme_table table;
	struct phone_seq phones;
	struct key_seq keys;
	viseme_table_read(&table, table_path);
	phonemes_read(&phones, in_path);
	visemes_from_phonemes(&table, &phones, &o, &keys);
	visemes_min_frames(&keys, fps, min_frames);
	keys_copy_meta(&keys, phones.meta, phones.meta_count);
	keys_add_meta(&keys, "lead=%g release=%g min-frames=%d fps=%g", 1000 * o.lead, 1000 * o.release, min_frames, fps);

	struct output out;
	output_open(&out, out_path);
	keys_write(out.mem, &keys);
	output_commit(&out);

	keys_free(&keys);
	phonemes_free(&phones);
	viseme_table_free(&table);
	if (char_dir)
		character_free(&ch);
	return 0;
}
