/* mkchar.c - iface-mkchar: generate iFACe's characters by procedural
 * modelling (`make characters` writes characters/woman and characters/man;
 * `make bench` makes the stress variant in a temporary folder). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/cli.h"
#include "design.h"
#include "util/die.h"
#include "figure.h"
#include "writer.h"

static const char usage[] =
"usage: iface-mkchar [-q] [-n] NAME DIR\n"
"\n"
"Generate the character NAME (woman, man, or stress: the man at the\n"
"paper's 164,664 triangles) into the folder DIR: neutral.obj, the vowel\n"
"shapes a.obj i.obj u.obj e.obj o.obj, the expressions joy.obj anger.obj\n"
"sorrow.obj surprise.obj blink.obj (all with the same vertices in the same\n"
"order), NAME.mtl and character.conf.  The output is the same byte for byte\n"
"on every run.  Prints the triangle and vertex counts.\n"
"\n"
"  -n, --dry-run   build and check every pose, write nothing\n"
"  -q, --quiet     print nothing\n"
"  -h, --help      show this help\n"
"      --version   show the version\n";

int main(int argc, char **argv)
{
	static const struct option options[] = {
		{ "dry-run", no_argument, 0, 'n' },
		{ "quiet", no_argument, 0, 'q' },
		CLI_OPTIONS_END,
	};
	int quiet = 0, dry = 0;
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "nqh", options, NULL)) != -1;) {
		switch (c) {
		case 'n': dry = 1; break;
		case 'q': quiet = 1; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	if (argc - optind != 2)
		die_usage("expected a character name and a folder (see --help)");
	const struct spec *design = design_find(argv[optind]);
	if (!design)
		die_usage("no character called '%s' (there are: %s)", argv[optind], design_names());
	static struct figure md;
	figure_make(&md, design);
	if (!dry)
		writer_character(argv[optind + 1], &md);
	if (!quiet)
		printf("%s: %zu triangles, %zu vertices, %d poses -> %s\n", md.spec.name, md.mesh[0].nt,
		       md.mesh[0].nv, npose, dry ? "(dry run)" : argv[optind + 1]);
	figure_free(&md);
	return 0;
}
