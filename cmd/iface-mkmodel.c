/* iface-mkmodel - compile an acoustic model (and its logical list), or free
 * mode's mora n-gram, into the memory-mapped image that iface-align loads
 * without parsing, or check that images still match their sources
 * (lib/asr/hmmimage.h, lib/asr/grammarimage.h).  See man/iface-mkmodel.1;
 * `make models` runs it on the installed models. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "asr/acmodel.h"
#include "asr/grammarimage.h"
#include "asr/hmmimage.h"
#include "util/cli.h"
#include "util/die.h"
#include "util/imagefile.h"
#include "util/mapfile.h"

static const char usage[] =
"usage: iface-mkmodel [--hmmlist LIST] [-o OUT] MODEL\n"
"       iface-mkmodel [-o OUT] MORA-BIGRAM\n"
"       iface-mkmodel --check IMAGE...\n"
"\n"
"Compile MODEL (Julius .binhmm or HTK MMF) and its logical-to-physical list\n"
"into a model image that iface-align maps at start-up instead of parsing\n"
"them; iface-align uses it in place of MODEL when it lies beside it (MODEL's\n"
"name with the extension .ifhmm).  A MORA-BIGRAM file (# iface-mora-bigram 1,\n"
"the n-gram of iface-align's free mode) is compiled into a grammar image\n"
"(.ifgram), which free mode uses the same way.\n"
"\n"
"      --hmmlist LIST  the logical list (default: logicalTri beside a\n"
"                      triphone model, as iface-align)\n"
"  -o, --output OUT    the image (default: the source with the extension\n"
"                      .ifhmm or .ifgram), written atomically\n"
"      --check         read each IMAGE and hash its sources: exit 0 when all\n"
"                      are intact and compiled from the files beside them\n"
"  -h, --help          show this help\n"
"      --version       show the version\n";

int main(int argc, char **argv)
{
	enum { OPT_HMMLIST = CLI_OPT_LONG, OPT_CHECK };
	static const struct option options[] = {
		{ "hmmlist", required_argument, 0, OPT_HMMLIST },
		{ "output", required_argument, 0, 'o' },
		{ "check", no_argument, 0, OPT_CHECK },
		CLI_OPTIONS_END,
	};
	const char *list = NULL, *out = NULL;
	bool check = false;
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "o:h", options, NULL)) != -1;) {
		switch (c) {
		case OPT_HMMLIST: list = optarg; break;
		case 'o': out = optarg; break;
		case OPT_CHECK: check = true; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	if (check) {
		if (optind == argc)
			die_usage("--check needs an IMAGE (see --help)");
		if (list || out)
			die_usage("--check takes no --hmmlist or -o");
		int bad = 0;
		for (int i = optind; i < argc; i++) {
			char msg[1024];
			bool grammar = grammarimage_sniff(argv[i]);
			if (!(grammar ? grammarimage_check(argv[i], msg, sizeof msg) : hmmimage_check(argv[i], msg, sizeof msg))) {
				warn("%s", msg);
				bad = 1;
			}
		}
		return bad ? 2 : 0;
	}
	if (argc - optind != 1)
		die_usage("give one MODEL (see --help)");
	const char *model = argv[optind];
	if (hmmimage_sniff(model) || grammarimage_sniff(model))
		die_usage("%s is a %s image already", model, hmmimage_sniff(model) ? "model" : "grammar");
	if (file_has_magic(model, MORA_BIGRAM_MAGIC, sizeof MORA_BIGRAM_MAGIC - 1)) {
		if (list)
			die_usage("--hmmlist is for an acoustic model, not the n-gram %s", model);
		char *to = out ? NULL : image_path_beside(model, GRAMMARIMAGE_SUFFIX);
		grammarimage_compile(model, out ? out : to);
		free(to);
		return 0;
	}
	char *dest = out ? NULL : hmmimage_path_for(model);
	struct hmm_set set;
	char *used = acmodel_load_source(&set, model, list);
	hmmimage_write(&set, model, used, out ? out : dest);
	hmm_free(&set);
	free(used);
	free(dest);
	return 0;
}
