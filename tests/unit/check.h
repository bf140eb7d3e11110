/* check.h - the smallest unit-test harness: CHECK prints "ok NAME" or
 * "not ok NAME" (with the failed condition) for tests/run to count. */
#ifndef IFACE_CHECK_H
#define IFACE_CHECK_H

#include <stdio.h>

static int check_failures;

#define CHECK(name, cond) do { \
	if (cond) printf("ok %s\n", name); \
	else { printf("not ok %s (%s:%d: %s)\n", name, __FILE__, __LINE__, #cond); check_failures++; } \
} while (0)

#define CHECK_DONE() (fflush(stdout), 0)

#endif
