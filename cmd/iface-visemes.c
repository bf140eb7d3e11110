/* iface-visemes - phoneme stream in, mouth-shape key stream out (paper §4.1,
 * Table 4).  See man/iface-visemes.1. */
#include "anim/visemes.h"
#include "streams/keys.h"
#include "streams/phonemes.h"
#include "util/cli.h"
#include "util/output.h"

static const char usage[] =
"usage: iface-visemes [-m TABLE] [-o OUT] [PHONEMES|-]\n"
"\n"
"Turn a phoneme stream (iface-phonemes 1, Julius/WaveSurfer .lab, Audacity\n"
"labels or HTK labels) into a key stream (iface-keys 1) of the five vowel\n"
"mouth shapes A I U E O, one key per phoneme at its start (paper Table 4).\n"
"\n"
"  -m, --table TABLE   viseme table to use (default: the installed\n"
"                      characters/visemes.table)\n"
"  -o, --output OUT    write to OUT (atomically) instead of stdout\n"
"  -h, --help          show this help\n"
"      --version       show the version\n";

int main(int argc, char **argv)
{
	static const struct option options[] = {
		{ "table", required_argument, 0, 'm' },
		{ "output", required_argument, 0, 'o' },
		{ "help", no_argument, 0, 'h' },
		{ "version", no_argument, 0, 'V' },
		{ 0, 0, 0, 0 },
	};
	const char *table_path = NULL, *out_path = "-";
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "m:o:h", options, NULL)) != -1;) {
		switch (c) {
		case 'm': table_path = optarg; break;
		case 'o': out_path = optarg; break;
		case 'h': cli_help(usage);
		case 'V': cli_version();
		default: cli_bad_option(argv);
		}
	}
	const char *in_path = cli_one_input(argc, argv);

	struct viseme_table table;
	struct phone_seq phones;
	struct key_seq keys;
	viseme_table_read(&table, table_path);
	phonemes_read(&phones, in_path);
	visemes_from_phonemes(&table, &phones, &keys);
	keys_copy_meta(&keys, phones.meta, phones.meta_count);

	struct output out;
	output_open(&out, out_path);
	keys_write(out.mem, &keys);
	output_commit(&out);

	keys_free(&keys);
	phonemes_free(&phones);
	viseme_table_free(&table);
	return 0;
}
