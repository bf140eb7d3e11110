/* clock.h - the two clocks that timings read, named for what they measure:
 * wall-clock seconds (what a user waits: start-up, latency) and the
 * process's CPU seconds (user + system of all its threads: what a
 * computation costs, steady when other programs load the machine).
 * Only differences of two readings mean anything.
 */
#ifndef IFACE_CLOCK_H
#define IFACE_CLOCK_H

/* Seconds on the monotonic clock (CLOCK_MONOTONIC). */
double wall_seconds(void);
/* CPU seconds the process has used, every thread (CLOCK_PROCESS_CPUTIME_ID). */
double cpu_seconds(void);

#endif
