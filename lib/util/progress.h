/* progress.h - the "frame 120/300, 31 fps, ETA 0:06" line that long runs
 * keep up to date on stderr when it is a terminal. */
#ifndef IFACE_PROGRESS_H
#define IFACE_PROGRESS_H

#include <stdbool.h>

struct progress {
	long total, done;
	double start, last_print;
	double cpu_start;       /* CPU seconds of the process (all threads) at the start */
	bool show;
};

/* show: print at all (callers pass !quiet; a non-terminal stderr never shows it) */
void progress_start(struct progress *p, long total, bool show);
void progress_step(struct progress *p);
/* Clear the line; returns the seconds since progress_start. */
double progress_end(struct progress *p);
/* CPU seconds (user + system, all threads) used since progress_start. */
double progress_cpu_seconds(const struct progress *p);

#endif
