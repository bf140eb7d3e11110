/* iface-stylize - the cartoon look of a key stream: Cut, Power, Decay
 * (paper §4.2-4.3).  See man/iface-stylize.1. */
#include <math.h>
#include <stdlib.h>

#include "anim/stylize.h"
#include "audio/audio.h"
#include "render/character_load.h"
#include "streams/keys.h"
#include "util/cli.h"
#include "util/die.h"
#include "util/output.h"

static const char usage[] =
"usage: iface-stylize [--cut PCT] [--power PCT] [--decay PCT] [--wav AUDIO]\n"
"                     [-c CHARACTER] [-o OUT] [KEYS|-]\n"
"\n"
"Stylize a key stream (iface-keys 1) for a cartoon character, in the order\n"
"Cut, Power, Decay.  Defaults come from the character's character.conf,\n"
"else the paper's Cut 10%, Power 30%, Decay 30%.\n"
"\n"
"  --cut PCT           remove PCT% of the inner keys, fastest mouth first\n"
"  --power PCT         scale weights toward the voice's loudness (needs --wav)\n"
"  --decay PCT         make each key lag toward the previous pose\n"
"  -w, --wav AUDIO     the recording the keys were made from (for Power)\n"
"  -c, --character DIR character folder: mouth-speed metric and defaults\n"
"  -o, --output OUT    write to OUT (atomically) instead of stdout\n"
"  -h, --help          show this help\n"
"      --version       show the version\n";

int main(int argc, char **argv)
{
	enum { OPT_CUT = CLI_OPT_LONG, OPT_POWER, OPT_DECAY };
	static const struct option options[] = {
		{ "cut", required_argument, 0, OPT_CUT },
		{ "power", required_argument, 0, OPT_POWER },
		{ "decay", required_argument, 0, OPT_DECAY },
		{ "wav", required_argument, 0, 'w' },
		{ "character", required_argument, 0, 'c' },
		{ "output", required_argument, 0, 'o' },
		CLI_OPTIONS_END,
	};
	double cut = NAN, power = NAN, decay = NAN;
	const char *wav = NULL, *char_dir = NULL, *out_path = "-";
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "w:c:o:h", options, NULL)) != -1;) {
		switch (c) {
		case OPT_CUT: cut = cli_percent("--cut", optarg); break;
		case OPT_POWER: power = cli_percent("--power", optarg); break;
		case OPT_DECAY: decay = cli_percent("--decay", optarg); break;
		case 'w': wav = optarg; break;
		case 'c': char_dir = optarg; break;
		case 'o': out_path = optarg; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	const char *in_path = cli_one_input(argc, argv);
	bool power_given = !isnan(power);

	/* the character first: started before its input exists (iface run starts
	 * every stage at once), the load is over when the keys arrive */
	struct character ch;
	if (char_dir)
		character_load_mouth(&ch, char_dir);
	struct key_seq keys;
	keys_read(&keys, in_path);

	struct stylize_params p;
	double gram[MAX_SHAPES * MAX_SHAPES];
	stylize_params_for(&p, char_dir ? &ch : NULL, &keys, (double[STYLIZE_NPARAMS]){ cut, power, decay }, gram);

	struct audio audio;
	if (wav) {
		audio_read(&audio, wav, 0);
		p.audio = &audio;
	} else if (p.power > 0) {
		if (power_given)
			die_usage("--power needs the recording: give it with --wav AUDIO");
		warn("no --wav: Power is not applied (give the recording, or --power 0 to silence this)");
		p.power = 0;
	}

	stylize(&keys, &p);
	stylize_add_meta(&keys, &p, char_dir ? &ch : NULL);

	struct output out;
	output_open(&out, out_path);
	keys_write(out.mem, &keys);
	output_commit(&out);

	if (wav)
		audio_free(&audio);
	if (char_dir)
		character_free(&ch);
	keys_free(&keys);
	return 0;
}
