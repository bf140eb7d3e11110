/* events.h - how a worker (worker.h) tells the server how its job goes:
 * lines on its standard error, which is a pipe to the server.
 *   @ready                      prepared: renderers and encoder started
 *   @take SECONDS FRAMES        the take is aligned: the video follows
 *   @error CODE MESSAGE         refused (CODE from booth.h), exit status 2
 *   @exit STATUS                the worker's last line (on_exit)
 * Any other line is a message of the programs' kind ("iface-boothd: ...":
 * die() and warn()); the last one before a failed @exit says why.
 */
#ifndef IFACE_BOOTH_EVENTS_H
#define IFACE_BOOTH_EVENTS_H

#include <stdbool.h>
#include <stddef.h>

/* Worker side: one event line, written at once. */
void booth_event(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* "@error CODE MESSAGE", then exit 2. */
_Noreturn void booth_refuse(const char *code, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Write "@exit STATUS" when the process exits (call once, first). */
void booth_events_on_exit(void);

/* Server side: what the worker said so far. */
struct booth_events {
	int fd;
	char buf[2048];             /* what was read and is not a whole line yet */
	size_t len;
	bool ready, took, exited;
	double seconds;             /* @take */
	long frames;
	int status;                 /* @exit, -1 before (or when it died of a signal) */
	char code[32];              /* @error, else "" */
	char message[512];          /* the @error message or the last other line */
};

void booth_events_open(struct booth_events *e, int fd);
/* Read lines until what (a bool of e: &e->ready, &e->took, &e->exited) is
 * true, the worker exits or timeout seconds pass; returns *what. */
bool booth_events_wait(struct booth_events *e, const bool *what, double timeout);
void booth_events_close(struct booth_events *e);

#endif
