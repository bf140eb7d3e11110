/* clock.c - wall and CPU clocks (see clock.h). */
#include "util/clock.h"

#include <time.h>

static double read_clock(clockid_t id)
{
	struct timespec ts;
	clock_gettime(id, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

double wall_seconds(void) { return read_clock(CLOCK_MONOTONIC); }

double cpu_seconds(void) { return read_clock(CLOCK_PROCESS_CPUTIME_ID); }
