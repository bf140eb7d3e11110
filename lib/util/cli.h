/* cli.h - what every command line shares: --help and --version, numeric
 * option values checked with a clear message, and the "one input, one
 * output" convention ([FILE|-] in, -o FILE or stdout out).
 */
#ifndef IFACE_CLI_H
#define IFACE_CLI_H

#include <stdbool.h>
#include <stddef.h>

#include <getopt.h>

/* The version of iFACe: the Makefile's VERSION (the one place it
 * is written), compiled into cli.c alone. */
const char *cli_version_number(void);
/* Option IDs, the one scheme of cmd/: a long option that has a short form
 * returns its letter (the getopt_long option string lists it); a long-only
 * option returns an enumerator counted from CLI_OPT_LONG, beyond every
 * character, so that no long-only option is a hidden short one:
 *     enum { OPT_FPS = CLI_OPT_LONG, OPT_SIZE };
 * tests/structure/options.sh checks it. */
#define CLI_OPT_LONG 256
/* The long-only options every program shares (--version), above any
 * program's own enumerators. */
#define CLI_OPT_SHARED (CLI_OPT_LONG + 1000)
#define CLI_OPT_VERSION CLI_OPT_SHARED

/* --help and --version, which every program has, written once: the end of
 * its option table and the end of its switch (its getopt_long string lists
 * 'h'; each of the three cases exits):
 *     static const struct option options[] = {
 *         { "output", required_argument, 0, 'o' },
 *         CLI_OPTIONS_END,
 *     };
 *     switch (c) {
 *     case 'o': out_path = optarg; break;
 *     CLI_OPTIONS_CASES(usage, argv);
 *     }
 */
#define CLI_OPTIONS_END \
	{ "help", no_argument, 0, 'h' }, \
	{ "version", no_argument, 0, CLI_OPT_VERSION }, \
	{ 0, 0, 0, 0 }
#define CLI_OPTIONS_CASES(usage, argv) \
	case 'h': cli_help(usage); \
	case CLI_OPT_VERSION: cli_version(); \
	default: cli_bad_option(argv)

/* A macro's value as a string literal, for --help texts that name a
 * default: "(default " CLI_STR(RENDER_DEFAULT_FPS) ")". */
#define CLI_STR(x) CLI_STR_(x)
#define CLI_STR_(x) #x

/* Call first: sets the program name for messages. */
void cli_start(int argc, char **argv);
/* Print usage to stdout and exit 0 (--help). */
_Noreturn void cli_help(const char *usage);
/* Print "prog (iFACe) VERSION" and exit 0 (--version). */
_Noreturn void cli_version(void);
/* The error for an option getopt rejected: "prog: ... (see --help)", exit 2. */
_Noreturn void cli_bad_option(char **argv);
/* A number in [min, max], or die naming the option. */
double cli_number(const char *option, const char *arg, double min, double max);
/* A whole number in [min, max] ("2.5" is refused, "3" and "3.0" are 3), or
 * die naming the option. */
long cli_integer(const char *option, const char *arg, long min, long max);
/* A list of numbers separated by commas or spaces, each in [min, max], at
 * most max_count of them, into out; returns their count (at least 1) or
 * dies naming the option. */
size_t cli_number_list(const char *option, const char *arg, double min, double max, double *out, size_t max_count);
/* An image size "WIDTHxHEIGHT" (or "WIDTHXHEIGHT") with each side in
 * [min_w, max_w] and [min_h, max_h], into *w and *h, or die naming the
 * option. */
void cli_size(const char *option, const char *arg, int min_w, int min_h, int max_w, int max_h, int *w, int *h);
/* A percentage 0-100 ("30" or "30%"), returned as a fraction in [0,1]. */
double cli_percent(const char *option, const char *arg);
/* The single optional input operand after the options ("-" when absent);
 * dies if there are more. */
const char *cli_one_input(int argc, char **argv);
/* True when the input is standard input and nothing can be read from it
 * yet (the stage before us in a pipeline is still working): time a
 * program may spend preparing instead of waiting. */
bool cli_input_pending(const char *path);

#endif
