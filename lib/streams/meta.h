/* meta.h - provenance lines ("# key=value ...") that streams carry from
 * stage to stage (phoneme and key streams share this). */
#ifndef IFACE_META_H
#define IFACE_META_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>

/* Append a formatted line to the array *lines of *count (capacity *cap). */
void meta_vadd(char ***lines, size_t *count, size_t *cap, const char *fmt, va_list ap);
void meta_free(char **lines, size_t count);
/* True for a comment line "# key=value ..." (provenance, kept by readers). */
bool is_meta_comment(const char *line);

#endif
