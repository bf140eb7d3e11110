/* textin.c - line reader with file:line positions and strict parsing helpers. */
#include "textin.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "die.h"

void textin_open(struct textin *in, const char *path)
{
	memset(in, 0, sizeof *in);
	if (!path || !strcmp(path, "-")) {
		in->file = stdin;
		in->name = xstrdup("stdin");
		in->is_stdin = true;
		return;
	}
	in->name = xstrdup(path);
	in->file = fopen(path, "r");
	if (!in->file)
		die_input(path, 0, "cannot open: %s", strerror(errno));
}

size_t utf8_valid_prefix(const char *str, size_t len)
{
	const unsigned char *s = (const unsigned char *)str;
	size_t i = 0;
	while (i < len) {
		unsigned c = s[i];
		size_t n;
		unsigned min;
		if (c < 0x80) { i++; continue; }
		else if ((c & 0xe0) == 0xc0) { n = 1; min = 0x80; c &= 0x1f; }
		else if ((c & 0xf0) == 0xe0) { n = 2; min = 0x800; c &= 0x0f; }
		else if ((c & 0xf8) == 0xf0) { n = 3; min = 0x10000; c &= 0x07; }
		else return i;
		if (i + n >= len)
			return i;
		unsigned cp = c;
		for (size_t k = 1; k <= n; k++) {
			if ((s[i + k] & 0xc0) != 0x80)
				return i;
			cp = (cp << 6) | (s[i + k] & 0x3f);
		}
		if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
			return i;
		i += n + 1;
	}
	return i;
}

char *textin_next(struct textin *in)
{
	ssize_t len = getline(&in->buf, &in->cap, in->file);
	if (len < 0) {
		if (ferror(in->file))
			die_input(in->name, in->line, "read error: %s", strerror(errno));
		return NULL;
	}
	in->line++;
	if (memchr(in->buf, '\0', (size_t)len))
		die_input(in->name, in->line, "binary data (a NUL byte) in a text stream");
	if (len > 0 && in->buf[len - 1] == '\n')
		in->buf[--len] = '\0';
	if (len > 0 && in->buf[len - 1] == '\r')
		in->buf[--len] = '\0';
	size_t ok = utf8_valid_prefix(in->buf, (size_t)len);
	if (ok != (size_t)len)
		die_input(in->name, in->line, "invalid UTF-8 at column %zu", ok + 1);
	return in->buf;
}

void textin_close(struct textin *in)
{
	if (in->file && !in->is_stdin)
		fclose(in->file);
	free(in->buf);
	free(in->name);
	memset(in, 0, sizeof *in);
}

int split_fields(char *line, char **fields, int max)
{
	int n = 0;
	char *p = line;
	for (;;) {
		while (*p == ' ' || *p == '\t')
			p++;
		if (!*p)
			return n;
		if (n == max)
			return max + 1;
		fields[n++] = p;
		while (*p && *p != ' ' && *p != '\t')
			p++;
		if (*p)
			*p++ = '\0';
	}
}

bool parse_double(const char *token, double *out)
{
	char *end;
	if (!*token || isspace((unsigned char)*token))
		return false;
	errno = 0;
	double v = strtod(token, &end);
	if (*end || errno == ERANGE || !isfinite(v))
		return false;
	*out = v;
	return true;
}

bool parse_long(const char *token, long *out)
{
	char *end;
	if (!*token || isspace((unsigned char)*token))
		return false;
	errno = 0;
	long v = strtol(token, &end, 10);
	if (*end || errno == ERANGE)
		return false;
	*out = v;
	return true;
}

bool is_blank(const char *line)
{
	for (; *line; line++)
		if (*line != ' ' && *line != '\t')
			return false;
	return true;
}

char *trim(char *s)
{
	while (*s == ' ' || *s == '\t')
		s++;
	size_t n = strlen(s);
	while (n && (s[n - 1] == ' ' || s[n - 1] == '\t'))
		s[--n] = '\0';
	return s;
}
