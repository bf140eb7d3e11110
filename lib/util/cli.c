/* cli.c - shared command-line helpers (see cli.h). */
#include "util/cli.h"

#include <math.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/textin.h"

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

#ifndef IFACE_VERSION
#error "IFACE_VERSION comes from the Makefile's VERSION (-DIFACE_VERSION=...)"
#endif
const char *cli_version_number(void) { return IFACE_VERSION; }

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

long cli_integer(const char *option, const char *arg, long min, long max)
{
	double v = cli_number(option, arg, (double)min, (double)max);
	if (v != floor(v))
		die_usage("%s: '%s' is not a whole number", option, arg);
	return (long)v;
}

size_t cli_number_list(const char *option, const char *arg, double min, double max, double *out, size_t max_count)
{
	char *copy = xstrdup(arg), *save = NULL;
	size_t n = 0;
	for (char *tok = strtok_r(copy, ", ", &save); tok; tok = strtok_r(NULL, ", ", &save)) {
		if (n == max_count)
			die_usage("%s: at most %zu values", option, max_count);
		out[n++] = cli_number(option, tok, min, max);
	}
	free(copy);
	if (n == 0)
		die_usage("%s: '%s' gives no value", option, arg);
	return n;
}

/* a run of decimal digits at *s (at most 9), its value; NULL if none */
static const char *digits(const char *s, int *value)
{
	int n = 0, v = 0;
	for (; *s >= '0' && *s <= '9' && n < 9; s++, n++)
		v = v * 10 + (*s - '0');
	*value = v;
	return n && !(*s >= '0' && *s <= '9') ? s : NULL;
}

void cli_size(const char *option, const char *arg, int min_w, int min_h, int max_w, int max_h, int *w, int *h)
{
	const char *s = digits(arg, w);
	if (s && (*s == 'x' || *s == 'X'))
		s = digits(s + 1, h);
	else
		s = NULL;
	if (!s || *s || *w < min_w || *h < min_h || *w > max_w || *h > max_h)
		die_usage("%s: '%s' is not WIDTHxHEIGHT between %dx%d and %dx%d", option, arg, min_w, min_h, max_w, max_h);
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
