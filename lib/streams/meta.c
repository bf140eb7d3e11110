/* meta.c - provenance lines of streams (see meta.h). */
#include "streams/meta.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

void meta_vadd(char ***lines, size_t *count, size_t *cap, const char *fmt, va_list ap)
{
	char buf[1024];
	vsnprintf(buf, sizeof buf, fmt, ap);
	GROW(*lines, *cap, *count + 1);
	(*lines)[(*count)++] = xstrdup(buf);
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
