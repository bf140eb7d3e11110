/* fields.h - what every stream reader (phonemes.h, keys.h) checks in the
 * fields it reads, with the limits man/iface-formats.5 documents: times
 * within a day, and names and texts without control characters (a lone CR
 * in a phone name would come out as a stream that no reader takes back).
 */
#ifndef IFACE_FIELDS_H
#define IFACE_FIELDS_H

#include <stdbool.h>

/* The largest time (seconds) a stream may hold: a day.  Far beyond any
 * take, and small enough that frame numbers at any frame rate, HTK's
 * 100 ns units and VMD's 32-bit frame counts hold it exactly. */
#define STREAM_SECONDS_MAX 86400.0

/* Dies "file:line: WHAT 'T' ... control character" when text holds a
 * byte below 0x20 other than a tab, or 0x7F. */
void stream_check_text(const char *file, long line, const char *what, const char *text);
/* Dies "file:line: WHAT T is beyond the limit" when t > STREAM_SECONDS_MAX. */
void stream_check_time(const char *file, long line, const char *what, double t);

#endif
