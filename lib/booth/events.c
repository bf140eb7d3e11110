/* events.c - the worker's event lines and the server's reader (events.h). */
#include "booth/events.h"

#include <errno.h>
#include <poll.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "util/clock.h"
#include "util/die.h"

static void vevent(const char *fmt, va_list ap)
{
	char line[1024];
	int n = vsnprintf(line, sizeof line - 1, fmt, ap);
	if (n < 0)
		return;
	if ((size_t)n > sizeof line - 2)
		n = sizeof line - 2;
	for (int i = 0; i < n; i++)
		if (line[i] == '\n')
			line[i] = ' ';
	line[n++] = '\n';
	fflush(stderr);
	for (const char *p = line; n > 0;) {
		ssize_t w = write(STDERR_FILENO, p, (size_t)n);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return;
		p += w;
		n -= (int)w;
	}
}

void booth_event(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vevent(fmt, ap);
	va_end(ap);
}

void booth_refuse(const char *code, const char *fmt, ...)
{
	char msg[900];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	booth_event("@error %s %s", code, msg);
	exit(EXIT_BAD_INPUT);
}

static void at_exit(int status, void *arg)
{
	booth_event("@exit %d", status);
}

void booth_events_on_exit(void)
{
	on_exit(at_exit, NULL);
}

void booth_events_open(struct booth_events *e, int fd)
{
	memset(e, 0, sizeof *e);
	e->status = -1;
	e->fd = fd;
}

/* "iface-boothd: /tmp/.../take.wav: why" -> "take.wav: why" for the page */
static void keep_message(struct booth_events *e, const char *line)
{
	const char *p = line, *colon = strstr(p, ": ");
	if (colon && !memchr(p, ' ', (size_t)(colon - p)))
		p = colon + 2;
	if (*p == '/') {
		const char *end = strstr(p, ": ");
		const char *slash = end ? memrchr(p, '/', (size_t)(end - p)) : NULL;
		if (slash)
			p = slash + 1;
	}
	snprintf(e->message, sizeof e->message, "%s", p);
}

static void take_line(struct booth_events *e, char *line)
{
	if (!strcmp(line, "@ready"))
		e->ready = true;
	else if (sscanf(line, "@take %lf %ld", &e->seconds, &e->frames) == 2)
		e->took = true;
	else if (!strncmp(line, "@error ", 7)) {
		char *code = line + 7, *msg = strchr(code, ' ');
		if (msg)
			*msg++ = '\0';
		snprintf(e->code, sizeof e->code, "%s", code);
		snprintf(e->message, sizeof e->message, "%s", msg ? msg : code);
	} else if (sscanf(line, "@exit %d", &e->status) == 1)
		e->exited = true;
	else if (*line) {
		keep_message(e, line);
		fprintf(stderr, "%s\n", line);   /* the server's log */
	}
}

/* The whole lines in the buffer, taken off it. */
static void take_lines(struct booth_events *e)
{
	char *nl, *start = e->buf;
	while ((nl = memchr(start, '\n', e->len - (size_t)(start - e->buf)))) {
		*nl = '\0';
		take_line(e, start);
		start = nl + 1;
	}
	e->len -= (size_t)(start - e->buf);
	memmove(e->buf, start, e->len);
	if (e->len == sizeof e->buf) {   /* an endless line: keep its start */
		e->buf[e->len - 1] = '\0';
		take_line(e, e->buf);
		e->len = 0;
	}
}

bool booth_events_wait(struct booth_events *e, const bool *what, double timeout)
{
	double until = wall_seconds() + timeout;
	while (!*what && !e->exited && e->fd >= 0) {
		double left = until - wall_seconds();
		if (left <= 0)
			return false;
		struct pollfd p = { e->fd, POLLIN, 0 };
		int r = poll(&p, 1, (int)(left * 1000) + 1);
		if (r < 0 && errno == EINTR)
			continue;
		if (r <= 0)
			return false;
		ssize_t n = read(e->fd, e->buf + e->len, sizeof e->buf - e->len);
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0) {
			if (e->len) {           /* a last line without its newline */
				e->buf[e->len < sizeof e->buf ? e->len : e->len - 1] = '\0';
				take_line(e, e->buf);
				e->len = 0;
			}
			e->exited = true;     /* without @exit: killed by a signal */
			break;
		}
		e->len += (size_t)n;
		take_lines(e);
	}
	return *what;
}

void booth_events_close(struct booth_events *e)
{
	if (e->fd >= 0)
		close(e->fd);
	e->fd = -1;
}
