/* iface-g2p - show the phones the aligner expects for a transcript: text in,
 * phones out, one line per input line.  See man/iface-g2p.1. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "text/cmudict.h"
#include "util/cli.h"
#include "util/die.h"
#include "text/g2p.h"
#include "text/phonemap.h"
#include "util/output.h"
#include "util/textin.h"

static const char usage[] =
"usage: iface-g2p [-p] [--lang ja|en] [--english] [--dict FILE] [--text TEXT]\n"
"                 [-o OUT] [--timing] [TEXTFILE|-]\n"
"\n"
"Turn a transcript into the phones iface-align will align: Japanese text\n"
"(kanji through MeCab with IPADIC's pronunciations, kana by our rules,\n"
"digits, Latin letters) into the phones of the Julius Japanese models, or\n"
"English text through the CMU pronouncing dictionary into ARPAbet; one\n"
"output line per input line, phones separated by spaces, \"|\" for an\n"
"optional pause (punctuation and blanks).\n"
"\n"
"  -p, --phones        the input is phone strings (as iface-align -p takes\n"
"                      them): check them and print them normalised\n"
"  -l, --lang LANG     ja (default: Julius phones) or en (ARPAbet)\n"
"  -e, --english       Japanese mapped to ARPAbet, as the English model\n"
"                      aligns it when there is no Japanese model\n"
"      --dict FILE     CMU pronouncing dictionary for --lang en (default:\n"
"                      pocketsphinx-en-us's cmudict-en-us.dict)\n"
"      --text TEXT     read TEXT instead of a file\n"
"  -o, --output OUT    write to OUT (atomically) instead of stdout\n"
"      --timing        report MeCab's (or the dictionary's) start-up time\n"
"                      on stderr\n"
"  -h, --help          show this help\n"
"      --version       show the version\n";

int main(int argc, char **argv)
{
	enum { OPT_TEXT = CLI_OPT_LONG, OPT_DICT, OPT_TIMING };
	static const struct option options[] = {
		{ "phones", no_argument, 0, 'p' },
		{ "lang", required_argument, 0, 'l' },
		{ "english", no_argument, 0, 'e' },
		{ "dict", required_argument, 0, OPT_DICT },
		{ "text", required_argument, 0, OPT_TEXT },
		{ "output", required_argument, 0, 'o' },
		{ "timing", no_argument, 0, OPT_TIMING },
		CLI_OPTIONS_END,
	};
	const char *out_path = "-", *text = NULL, *dict_path = NULL;
	int phones = 0, timing = 0, english = 0, lang_en = 0;
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "pl:eo:h", options, NULL)) != -1;) {
		switch (c) {
		case 'p': phones = 1; break;
		case 'l':
			if (strcmp(optarg, "ja") && strcmp(optarg, "en"))
				die_usage("--lang: '%s' is not ja or en", optarg);
			lang_en = !strcmp(optarg, "en");
			break;
		case 'e': english = 1; break;
		case OPT_DICT: dict_path = optarg; break;
		case OPT_TEXT: text = optarg; break;
		case 'o': out_path = optarg; break;
		case OPT_TIMING: timing = 1; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	const char *in_path = cli_one_input(argc, argv);
	if (text && optind < argc)
		die_usage("--text and an input file both given (see --help)");
	if (english && lang_en)
		die_usage("--english maps Japanese; with --lang en the phones are ARPAbet already");

	struct cmudict *dict = lang_en && !phones ? cmudict_load(dict_path) : NULL;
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
		struct pron p = { 0 }, en = { 0 };
		char where[4200];
		snprintf(where, sizeof where, "%s:%ld", name, line);
		if (phones)
			g2p_phones_in(&p, s, where, lang_en ? PHONESET_ARPABET : PHONESET_JULIUS);
		else if (dict)
			cmudict_text(dict, &p, s, name, line);
		else
			g2p_text(&p, s, name, line);
		if (english)
			phonemap_ja_to_en(&p, &en, NULL);
		pron_print(english ? &en : &p, out.mem);
		fputc('\n', out.mem);
		pron_free(&p);
		pron_free(&en);
		if (text)
			break;
	}
	if (!text)
		textin_close(&in);
	output_commit(&out);
	if (timing && dict)
		fprintf(stderr, "%s: CMU dictionary start-up %.2f ms\n", progname(),
		        cmudict_load_seconds(dict) * 1e3);
	else if (timing)
		fprintf(stderr, "%s: MeCab start-up %.2f ms\n", progname(), g2p_mecab_startup_seconds() * 1e3);
	cmudict_free(dict);
	return 0;
}
