/* confedit.h - changing settings of a "key value" file (conf.h) in place,
 * as a program that saves what a user tuned must: every other line, comment
 * and order kept, the old file kept as a backup, the new one written under
 * a temporary name, flushed to disk and renamed over the old, so that a
 * reader sees the old file or the new one, never a part.  Errors are
 * returned (a server must not exit over a read-only folder), not fatal.
 */
#ifndef IFACE_CONFEDIT_H
#define IFACE_CONFEDIT_H

#include <stdbool.h>
#include <stddef.h>

/* Set keys[i] to values[i] (i < n) in the file at path: the first line
 * whose key it is gets the new value, keys that are not there are added at
 * the end.  The previous file goes to backup first (written the same way;
 * NULL: no backup).  false with why on failure, the file untouched. */
bool conf_update(const char *path, const char *backup, const char *const *keys, const char *const *values,
                 size_t n, char *why, size_t why_size);

#endif
