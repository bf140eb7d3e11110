/* jsonparse.h - a small JSON reader (RFC 8259) for glTF (json.h is the
 * writer): the whole document as a tree of values; objects keep their
 * members in order.  Errors come back as a message with the byte offset. */
#ifndef IFACE_JSONPARSE_H
#define IFACE_JSONPARSE_H

#include <stdbool.h>
#include <stddef.h>

enum jp_type { JP_NULL, JP_FALSE, JP_TRUE, JP_NUMBER, JP_STRING, JP_ARRAY, JP_OBJECT };

struct jp_value {
	enum jp_type type;
	double number;
	char *string;            /* UTF-8, NUL-terminated (JP_STRING) */
	size_t count;            /* items of an array or members of an object */
	struct jp_value *items;
	char **keys;             /* member names (JP_OBJECT) */
};

/* Parse text[0..len); NULL with err filled on a syntax error.  Numbers
 * are finite (1e999 is an error, not infinity) and strings valid UTF-8. */
struct jp_value *jp_parse(const char *text, size_t len, char *err, size_t errlen);
void jp_free(struct jp_value *v);
/* Member key of an object, or NULL (also when v is NULL or not an object). */
const struct jp_value *jp_get(const struct jp_value *v, const char *key);
/* Item i of an array, or NULL. */
const struct jp_value *jp_at(const struct jp_value *v, size_t i);
/* The number, or fallback when v is not a number. */
double jp_number(const struct jp_value *v, double fallback);
/* v as an index, count, offset or size: true, with *out set, when v is a
 * whole number in [0, max] (max at most 2^53); false when it is absent,
 * not a number, negative, fractional or above max.  The one conversion of
 * a JSON number to size_t: a cast of -1 or 1e300 would be undefined. */
bool jp_whole(const struct jp_value *v, double max, size_t *out);
/* The string, or NULL. */
const char *jp_string(const struct jp_value *v);

#endif
