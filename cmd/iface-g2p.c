/* iface-g2p - show the phones the aligner expects for a transcript: text in,
 * phones out, one line per input line.  See man/iface-g2p.1. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "die.h"
#include "g2p.h"
#include "output.h"
#include "textin.h"

static const char usage[] =
"usage: iface-g2p [-p] [--text TEXT] [-o OUT] [--timing] [TEXTFILE|-]\n"
"\n"
"Turn a transcript into the phones iface-align will align: Japanese text\n"
"(kanji through MeCab with IPADIC's pronunciations, kana by our rules,\n"
"digits, Latin letters) into the phones of the Julius Japanese models, one\n"
"output line per input line, phones separated by spaces, \"|\" for an\n"
"optional pause (punctuation and blanks).\n"
"\n"
"  -p, --phones        the input is phone strings (as iface-align -p takes\n"
"                      them): check them and print them normalised\n"
"      --text TEXT     read TEXT instead of a file\n"
"  -o, --output OUT    write to OUT (atomically) instead of stdout\n"
"      --timing        report MeCab's start-up time on stderr\n"
"  -h, --help          show this help\n"
"      --version       show the version\n";

int main(int argc, char **argv)
{
	enum { OPT_TEXT = 256, OPT_TIMING, OPT_VERSION };
	static const struct option options[] = {
		{ "phones", no_argument, 0, 'p' },
		{ "text", required_argument, 0, OPT_TEXT },
		{ "output", required_argument, 0, 'o' },
		{ "timing", no_argument, 0, OPT_TIMING },
		{ "help", no_argument, 0, 'h' },
		{ "version", no_argument, 0, OPT_VERSION },
		{ 0, 0, 0, 0 },
	};
	const char *out_path = "-", *text = NULL;
	int phones = 0, timing = 0;
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "po:h", options, NULL)) != -1;) {
		switch (c) {
		case 'p': phones = 1; break;
		case OPT_TEXT: text = optarg; break;
		case 'o': out_path = optarg; break;
		case OPT_TIMING: timing = 1; break;
		case 'h': cli_help(usage);
		case OPT_VERSION: cli_version();
		default: cli_bad_option(argv);
		}
	}
	const char *in_path = cli_one_input(argc, argv);
	if (text && optind < argc)
		die_usage("--text and an input file both given (see --help)");

	struct textin in = { 0 };
	struct output out;
	output_open(&out, out_path);
	if (!text)
		textin_open(&in, in_path);
	for (long line = 1;; line++) {
		const char *s = text;
		if (!text && !(s = textin_next(&in)))
			break;
		const char *name = text ? "--text" : in.name;
		struct pron p = { 0 };
		char where[4200];
		snprintf(where, sizeof where, "%s:%ld", name, line);
		if (phones)
			g2p_phones(&p, s, where);
		else
			g2p_text(&p, s, name, line);
		pron_print(&p, out.mem);
		fputc('\n', out.mem);
		pron_free(&p);
		if (text)
			break;
	}
	if (!text)
		textin_close(&in);
	output_commit(&out);
	if (timing)
		fprintf(stderr, "%s: MeCab start-up %.2f ms\n", progname(), g2p_mecab_startup_seconds() * 1e3);
	return 0;
}
