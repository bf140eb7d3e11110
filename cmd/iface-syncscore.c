/* iface-syncscore - lip-sync accuracy of phoneme streams against reference
 * ones: vowel-onset correct-% in [-125 ms, +45 ms], mean absolute error and
 * share within 20 ms (doc/design.md "Measuring").  See man/iface-syncscore.1. */
#include <stdio.h>

#include "anim/syncscore.h"
#include "util/cli.h"
#include "util/die.h"
#include "util/output.h"

static const char usage[] =
"usage: iface-syncscore [-d] [-e] [-o OUT] REF EST [REF EST]...\n"
"\n"
"Compare the vowel onsets of each estimated phoneme stream EST with its\n"
"reference REF (any format iface-visemes reads) and print, over all pairs:\n"
"vowels, matched, correct-% (error in [-125, +45] ms), MAE in ms, the\n"
"share within 20 ms, and the paper's accuracy (N-S-D-I)/N over the vowels\n"
"(a vowel right only in the window) with its substitutions, deletions and\n"
"insertions.\n"
"\n"
"  -d, --detail        also one line per reference vowel: ref est error phone\n"
"  -e, --errors        also one line per edit of the paper's accuracy: op ref est\n"
"                      error ref-vowel est-vowel ref-before est-before\n"
"                      (op C right, S substituted, D deleted, I inserted)\n"
"  -o, --output OUT    write to OUT (atomically) instead of stdout\n"
"  -h, --help          show this help\n"
"      --version       show the version\n";

int main(int argc, char **argv)
{
	static const struct option options[] = {
		{ "detail", no_argument, 0, 'd' },
		{ "errors", no_argument, 0, 'e' },
		{ "output", required_argument, 0, 'o' },
		CLI_OPTIONS_END,
	};
	const char *out_path = "-";
	int detail = 0, errors = 0;
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "deo:h", options, NULL)) != -1;) {
		switch (c) {
		case 'd': detail = 1; break;
		case 'e': errors = 1; break;
		case 'o': out_path = optarg; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	int n = argc - optind;
	if (n < 2 || n % 2)
		die_usage("give reference and estimate files in pairs (see --help)");
	struct output out;
	output_open(&out, out_path);
	struct sync_stats st = { 0 };
	for (int i = optind; i < argc; i += 2) {
		struct phone_seq ref, est;
		phonemes_read(&ref, argv[i]);
		phonemes_read(&est, argv[i + 1]);
		sync_score(&ref, &est, &st, detail ? out.mem : NULL, errors ? out.mem : NULL);
		phonemes_free(&ref);
		phonemes_free(&est);
	}
	fprintf(out.mem, "vowels %zu matched %zu correct %.1f%% mae %.1f ms within20 %.1f%% accuracy %.1f%% sub %zu del %zu ins %zu\n",
	        st.vowels, st.matched, sync_correct_pct(&st), sync_mae_ms(&st), sync_tight_pct(&st),
	        sync_accuracy_pct(&st), st.subs, st.dels, st.ins);
	output_commit(&out);
	return 0;
}
