/* iface-mkmodel - compile an acoustic model (and its logical list) into the
 * memory-mapped image that iface-align loads without parsing, or check
 * that images still match their sources (lib/asr/hmmimage.h).
 * See man/iface-mkmodel.1; `make models` runs it on the installed models. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "asr/acmodel.h"
#include "asr/hmmimage.h"
#include "util/cli.h"
#include "util/die.h"

static const char usage[] =
"usage: iface-mkmodel [--hmmlist LIST] [-o OUT] MODEL\n"
"       iface-mkmodel --check IMAGE...\n"
"\n"
"Compile MODEL (Julius .binhmm or HTK MMF) and its logical-to-physical list\n"
"into a model image (iface-hmm-image 1) that iface-align maps at start-up\n"
"instead of parsing them; iface-align uses it in place of MODEL when it lies\n"
"beside it (MODEL's name with the extension .ifhmm).\n"
"\n"
"      --hmmlist LIST  the logical list (default: logicalTri beside a\n"
"                      triphone model, as iface-align)\n"
"  -o, --output OUT    the image (default: MODEL with the extension .ifhmm),\n"
"                      written atomically\n"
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
			if (!hmmimage_check(argv[i], msg, sizeof msg)) {
				warn("%s", msg);
				bad = 1;
			}
		}
		return bad ? 2 : 0;
	}
	if (argc - optind != 1)
		die_usage("give one MODEL (see --help)");
	const char *model = argv[optind];
	if (hmmimage_sniff(model))
		die_usage("%s is a model image already", model);
	char *dest = out ? NULL : hmmimage_path_for(model);
	struct hmm_set set;
	char *used = acmodel_load_source(&set, model, list);
	hmmimage_write(&set, model, used, out ? out : dest);
	hmm_free(&set);
	free(used);
	free(dest);
	return 0;
}
