/* die.c - error messages and exit codes shared by every program (see die.h). */
#include "util/die.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *prog_name = "iface";

/* Leave with status: quick_exit, not exit.  Other threads may be running
 * (the renderer's workers, the loaders' helpers), and exit's destructors
 * of the shared libraries pull their state from under them (OpenImageIO
 * crashed a worker that was loading a texture when the disk filled); what
 * must still happen registers with at_quick_exit (video.c's removal of
 * its temporary files).  stdout was flushed by vreport. */
static noreturn void leave(int status)
{
	quick_exit(status);
}

void set_progname(const char *argv0)
{
	const char *slash = strrchr(argv0, '/');
	prog_name = slash ? slash + 1 : argv0;
}

const char *progname(void) { return prog_name; }

static void vreport(const char *prefix, const char *fmt, va_list ap, const char *suffix)
{
	fflush(stdout);
	fprintf(stderr, "%s: %s", prog_name, prefix);
	vfprintf(stderr, fmt, ap);
	if (suffix)
		fprintf(stderr, ": %s", suffix);
	fputc('\n', stderr);
}

void die_input(const char *file, long line, const char *fmt, ...)
{
	char prefix[4096];
	va_list ap;
	if (line > 0)
		snprintf(prefix, sizeof prefix, "%s:%ld: ", file, line);
	else
		snprintf(prefix, sizeof prefix, "%s: ", file);
	va_start(ap, fmt);
	vreport(prefix, fmt, ap, NULL);
	va_end(ap);
	leave(EXIT_BAD_INPUT);
}

void die_usage(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vreport("", fmt, ap, NULL);
	va_end(ap);
	leave(EXIT_BAD_INPUT);
}

void die_errno(const char *fmt, ...)
{
	const char *err = strerror(errno);
	va_list ap;
	va_start(ap, fmt);
	vreport("", fmt, ap, err);
	va_end(ap);
	leave(EXIT_FAILED);
}

void die(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vreport("", fmt, ap, NULL);
	va_end(ap);
	leave(EXIT_FAILED);
}

void warn(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vreport("warning: ", fmt, ap, NULL);
	va_end(ap);
}

void *xmalloc(size_t n)
{
	void *p = malloc(n ? n : 1);
	if (!p)
		die("out of memory (%zu bytes)", n);
	return p;
}

void *xcalloc(size_t count, size_t size)
{
	void *p = calloc(count ? count : 1, size ? size : 1);
	if (!p)
		die("out of memory (%zu x %zu bytes)", count, size);
	return p;
}

void *xrealloc(void *p, size_t n)
{
	p = realloc(p, n ? n : 1);
	if (!p)
		die("out of memory (%zu bytes)", n);
	return p;
}

char *xstrdup(const char *s)
{
	size_t n = strlen(s) + 1;
	return memcpy(xmalloc(n), s, n);
}

void grow_array(void **array, size_t *cap, size_t need, size_t elem)
{
	if (need <= *cap)
		return;
	size_t n = *cap ? *cap : 16;
	while (n < need)
		n *= 2;
	*array = xrealloc(*array, n * elem);
	*cap = n;
}
