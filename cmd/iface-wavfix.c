/* iface-wavfix - write the real lengths into the header of a WAV that was
 * streamed from a recorder (iface run's recording from standard input).
 * See man/iface-wavfix.1 and audio/wavheader.h. */
#include <stdio.h>

#include "audio/wavheader.h"
#include "util/cli.h"
#include "util/die.h"

static const char usage[] =
"usage: iface-wavfix [-v] FILE...\n"
"\n"
"Write the real data and RIFF lengths into the header of each WAV FILE whose\n"
"header claims more data than the file holds (a WAV streamed from a recorder\n"
"to a pipe), in place.  Other files are left as they are.\n"
"\n"
"  -v, --verbose       name each file that was fixed on stderr\n"
"  -h, --help          show this help\n"
"      --version       show the version\n";

int main(int argc, char **argv)
{
	static const struct option options[] = {
		{ "verbose", no_argument, 0, 'v' },
		CLI_OPTIONS_END,
	};
	bool verbose = false;
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "vh", options, NULL)) != -1;) {
		switch (c) {
		case 'v': verbose = true; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	if (optind >= argc)
		die_usage("no file given (see --help)");
	for (int i = optind; i < argc; i++)
		if (wav_fix_length(argv[i]) && verbose)
			fprintf(stderr, "%s: %s: lengths written into the header\n", progname(), argv[i]);
	return 0;
}
