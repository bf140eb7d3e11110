/* reason.c - a failure's one-line reason into the caller's buffer
 * (reason.h). */
#include "util/reason.h"

#include <stdarg.h>
#include <stdio.h>

bool reason(char *why, size_t size, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(why, size, fmt, ap);
	va_end(ap);
	return false;
}
