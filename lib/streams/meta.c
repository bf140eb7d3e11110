/* meta.c - provenance lines of streams (see meta.h). */
#include "streams/meta.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

void meta_vadd(char ***lines, size_t *count, size_t *cap, const char *fmt, va_list ap)
{
	/* the whole line, however long: a cut one could end inside a UTF-8
	 * character, and the stream written with it would not read back */
	va_list again;
	va_copy(again, ap);
	int n = vsnprintf(NULL, 0, fmt, ap);
	if (n < 0)
		die("cannot format a provenance line");
	char *line = xmalloc((size_t)n + 1);
	vsnprintf(line, (size_t)n + 1, fmt, again);
	va_end(again);
	GROW(*lines, *cap, *count + 1);
	(*lines)[(*count)++] = line;
}

void meta_free(char **lines, size_t count)
{
	for (size_t i = 0; i < count; i++)
		free(lines[i]);
	free(lines);
}

bool is_meta_comment(const char *line)
{
	const char *p = line + 1;
	while (*p == ' ')
		p++;
	size_t word = strcspn(p, " \t");
	const char *eq = memchr(p, '=', word);
	return eq && eq > p;
}
