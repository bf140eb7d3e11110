/* fields.c - the checks of stream fields (see fields.h). */
#include "streams/fields.h"

#include "util/die.h"

void stream_check_text(const char *file, long line, const char *what, const char *text)
{
	for (const unsigned char *p = (const unsigned char *)text; *p; p++)
		if ((*p < 0x20 && *p != '\t') || *p == 0x7f)
			die_input(file, line, "%s holds a control character (byte 0x%02X)", what, *p);
}

void stream_check_time(const char *file, long line, const char *what, double t)
{
	if (t > STREAM_SECONDS_MAX)
		die_input(file, line, "%s %.6g s is beyond the limit of a stream (%.0f s, a day)", what, t, STREAM_SECONDS_MAX);
}
