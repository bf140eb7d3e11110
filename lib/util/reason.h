/* reason.h - for functions that report a failure to their caller instead
 * of ending the program (a server must not exit over one bad request):
 * they return false and leave one line saying why in the caller's buffer.
 */
#ifndef IFACE_REASON_H
#define IFACE_REASON_H

#include <stdbool.h>
#include <stddef.h>

/* printf fmt into why[0..size) and return false. */
bool reason(char *why, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

#endif
