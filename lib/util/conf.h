/* conf.h - small "key value..." configuration files (character.conf).
 * One setting per line, the key, blanks, then the value; '#' starts a comment
 * line.  Typed getters report a bad value as "file:line: key: why".
 */
#ifndef IFACE_CONF_H
#define IFACE_CONF_H

#include <stdbool.h>
#include <stddef.h>

struct conf_entry { char *key, *value; long line; bool used; };

struct conf {
	char *path;
	struct conf_entry *entries;
	size_t count, cap;
};

/* Read path; a missing file is an empty configuration when optional. */
void conf_read(struct conf *c, const char *path, bool optional);
void conf_free(struct conf *c);
/* The value of key, or NULL. */
const char *conf_get(struct conf *c, const char *key);
double conf_get_double(struct conf *c, const char *key, double fallback, double min, double max);
/* Read exactly n numbers into out; returns false (out untouched) if absent. */
bool conf_get_doubles(struct conf *c, const char *key, double *out, int n);

/* The value of key in the file at path without judging the rest of it
 * (for a server that must not exit over a file someone else edits): the
 * first line whose first word is key, its value trimmed, into out.  false
 * when the file or the key is not there. */
bool conf_peek(const char *path, const char *key, char *out, size_t size);

#endif
