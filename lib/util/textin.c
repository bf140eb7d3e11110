/* textin.c - line reader with file:line positions and strict parsing helpers. */
#include "util/textin.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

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

int split_fields_uncommented(char *line, char **fields, int max)
{
	char *hash = strchr(line, '#');
	if (hash)
		*hash = '\0';
	return split_fields(line, fields, max);
}

/* Plain decimals ("-0.0812", "3", ".5") of at most 15 digits, the numbers
 * of nearly every OBJ file: the digits make an exact integer below 2^53 and
 * the divisor an exact power of ten, so one division rounds correctly and
 * the result is strtod's, bit for bit, at a fraction of its cost.  Anything
 * else returns false and goes to strtod. */
static bool parse_plain_decimal(const char *p, double *out)
{
	static const double pow10[16] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9,
	                                  1e10, 1e11, 1e12, 1e13, 1e14, 1e15 };
	bool negative = *p == '-';
	if (*p == '-' || *p == '+')
		p++;
	unsigned long long mantissa = 0;
	int digits = 0, fraction = -1;
	for (;; p++) {
		if (*p >= '0' && *p <= '9') {
			if (++digits > 15)
				return false;
			mantissa = mantissa * 10 + (unsigned)(*p - '0');
			if (fraction >= 0)
				fraction++;
		} else if (*p == '.' && fraction < 0)
			fraction = 0;
		else
			break;
	}
	if (*p || !digits)
		return false;
	double v = (double)mantissa;
	if (fraction > 0)
		v /= pow10[fraction];
	*out = negative ? -v : v;
	return true;
}

bool parse_double(const char *token, double *out)
{
	if (parse_plain_decimal(token, out))
		return true;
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
	/* the common case, up to 18 digits (no overflow), without strtol */
	const char *p = token + (*token == '-');
	long fast = 0;
	int digits = 0;
	while (*p >= '0' && *p <= '9' && digits < 18)
		fast = fast * 10 + (*p++ - '0'), digits++;
	if (!*p && digits) {
		*out = *token == '-' ? -fast : fast;
		return true;
	}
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
