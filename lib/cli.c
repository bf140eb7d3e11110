/* cli.c - shared command-line helpers (see cli.h). */
#include "cli.h"

#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "die.h"
#include "textin.h"

void cli_start(int argc, char **argv)
{
	set_progname(argc > 0 ? argv[0] : "iface");
	opterr = 0;
}

void cli_help(const char *usage)
{
	fputs(usage, stdout);
	exit(0);
}

void cli_version(void)
{
	printf("%s (iFACe) %s\n", progname(), IFACE_VERSION);
	exit(0);
}

void cli_bad_option(char **argv)
{
	const char *arg = optind > 0 ? argv[optind - 1] : "";
	die_usage("option '%s' is unknown or needs a value (see --help)", arg);
}

double cli_number(const char *option, const char *arg, double min, double max)
{
	double v;
	if (!parse_double(arg, &v))
		die_usage("%s: '%s' is not a number", option, arg);
	if (v < min || v > max)
		die_usage("%s: %s is outside [%g, %g]", option, arg, min, max);
	return v;
}

double cli_percent(const char *option, const char *arg)
{
	char buf[64];
	snprintf(buf, sizeof buf, "%s", arg);
	size_t n = strlen(buf);
	if (n && buf[n - 1] == '%')
		buf[n - 1] = '\0';
	double v;
	if (!parse_double(buf, &v))
		die_usage("%s: '%s' is not a percentage", option, arg);
	if (v < 0 || v > 100)
		die_usage("%s: %s is outside 0-100", option, arg);
	return v / 100;
}

const char *cli_one_input(int argc, char **argv)
{
	if (optind < argc - 1)
		die_usage("more than one input file ('%s' and '%s'; see --help)", argv[optind], argv[optind + 1]);
	return optind < argc ? argv[optind] : "-";
}

bool cli_input_pending(const char *path)
{
	if (strcmp(path, "-") != 0)
		return false;
	struct pollfd p = { .fd = 0, .events = POLLIN };
	return poll(&p, 1, 0) == 0;
}
