/* jsonparse.c - a recursive-descent JSON reader (see jsonparse.h). */
#include "util/jsonparse.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

struct parser {
	const char *s, *end, *start;
	char *err;
	size_t errlen;
	bool failed;
	int depth;
};

static void fail(struct parser *p, const char *what)
{
	if (!p->failed)
		snprintf(p->err, p->errlen, "JSON: %s at byte %ld", what, (long)(p->s - p->start));
	p->failed = true;
}

static void skip_space(struct parser *p)
{
	while (p->s < p->end && (*p->s == ' ' || *p->s == '\t' || *p->s == '\n' || *p->s == '\r'))
		p->s++;
}

static void put_utf8(char **out, unsigned c)
{
	char *o = *out;
	if (c < 0x80)
		*o++ = (char)c;
	else if (c < 0x800) {
		*o++ = (char)(0xC0 | c >> 6);
		*o++ = (char)(0x80 | (c & 0x3F));
	} else if (c < 0x10000) {
		*o++ = (char)(0xE0 | c >> 12);
		*o++ = (char)(0x80 | (c >> 6 & 0x3F));
		*o++ = (char)(0x80 | (c & 0x3F));
	} else {
		*o++ = (char)(0xF0 | c >> 18);
		*o++ = (char)(0x80 | (c >> 12 & 0x3F));
		*o++ = (char)(0x80 | (c >> 6 & 0x3F));
		*o++ = (char)(0x80 | (c & 0x3F));
	}
	*out = o;
}

static unsigned hex4(struct parser *p)
{
	unsigned v = 0;
	for (int i = 0; i < 4; i++) {
		char c = p->s < p->end ? *p->s++ : 0;
		v <<= 4;
		if (c >= '0' && c <= '9') v |= (unsigned)(c - '0');
		else if (c >= 'a' && c <= 'f') v |= (unsigned)(c - 'a' + 10);
		else if (c >= 'A' && c <= 'F') v |= (unsigned)(c - 'A' + 10);
		else { fail(p, "bad \\u escape"); return 0; }
	}
	return v;
}

static char *parse_string(struct parser *p)
{
	p->s++;   /* the opening quote */
	const char *q = p->s;
	while (q < p->end && *q != '"')
		q += *q == '\\' ? 2 : 1;
	if (q >= p->end) {
		fail(p, "unterminated string");
		return xstrdup("");
	}
	/* \u escapes never grow: 6 bytes of escape make at most 4 of UTF-8 */
	char *out = xmalloc((size_t)(q - p->s) + 1), *o = out;
	while (p->s < q) {
		char c = *p->s++;
		if (c != '\\') {
			*o++ = c;
			continue;
		}
		c = *p->s++;
		switch (c) {
		case '"': case '\\': case '/': *o++ = c; break;
		case 'b': *o++ = '\b'; break;
		case 'f': *o++ = '\f'; break;
		case 'n': *o++ = '\n'; break;
		case 'r': *o++ = '\r'; break;
		case 't': *o++ = '\t'; break;
		case 'u': {
			unsigned u = hex4(p);
			if (u >= 0xD800 && u < 0xDC00 && p->s + 1 < q && p->s[0] == '\\' && p->s[1] == 'u') {
				p->s += 2;
				unsigned lo = hex4(p);
				if (lo < 0xDC00 || lo > 0xDFFF)
					fail(p, "a \\u surrogate pair without its low half");
				u = 0x10000 + ((u - 0xD800) << 10) + (lo - 0xDC00);
			} else if (u >= 0xD800 && u <= 0xDFFF)
				fail(p, "a lone \\u surrogate (not a character)");
			if (!p->failed)
				put_utf8(&o, u);
			break;
		}
		default: fail(p, "bad escape"); break;
		}
	}
	p->s = q + 1;
	*o = '\0';
	return out;
}

static void parse_value(struct parser *p, struct jp_value *v);

static void add_item(struct jp_value *v, size_t *cap, struct jp_value *item, char *key)
{
	if (v->count == *cap) {
		*cap = *cap ? 2 * *cap : 4;
		v->items = xrealloc(v->items, *cap * sizeof *v->items);
		if (v->type == JP_OBJECT)
			v->keys = xrealloc(v->keys, *cap * sizeof *v->keys);
	}
	v->items[v->count] = *item;
	if (v->type == JP_OBJECT)
		v->keys[v->count] = key;
	v->count++;
}

static void parse_container(struct parser *p, struct jp_value *v, char close)
{
	size_t cap = 0;
	p->s++;
	if (++p->depth > 200) {
		fail(p, "nested too deeply");
		return;
	}
	skip_space(p);
	if (p->s < p->end && *p->s == close) {
		p->s++;
		p->depth--;
		return;
	}
	while (!p->failed) {
		char *key = NULL;
		skip_space(p);
		if (close == '}') {
			if (p->s >= p->end || *p->s != '"') {
				fail(p, "expected a member name");
				break;
			}
			key = parse_string(p);
			skip_space(p);
			if (p->s >= p->end || *p->s != ':') {
				free(key);
				fail(p, "expected ':'");
				break;
			}
			p->s++;
		}
		struct jp_value item;
		parse_value(p, &item);
		add_item(v, &cap, &item, key);
		skip_space(p);
		if (p->s < p->end && *p->s == ',') {
			p->s++;
			continue;
		}
		if (p->s < p->end && *p->s == close) {
			p->s++;
			break;
		}
		fail(p, close == '}' ? "expected ',' or '}'" : "expected ',' or ']'");
	}
	p->depth--;
}

static void parse_value(struct parser *p, struct jp_value *v)
{
	memset(v, 0, sizeof *v);
	skip_space(p);
	if (p->failed || p->s >= p->end) {
		fail(p, "unexpected end");
		return;
	}
	char c = *p->s;
	if (c == '{') {
		v->type = JP_OBJECT;
		parse_container(p, v, '}');
	} else if (c == '[') {
		v->type = JP_ARRAY;
		parse_container(p, v, ']');
	} else if (c == '"') {
		v->type = JP_STRING;
		v->string = parse_string(p);
	} else if (c == '-' || (c >= '0' && c <= '9')) {
		/* the number's characters, however many (%.2f of 1e77 writes 78
		 * digits), copied for strtod */
		size_t n = 0;
		while (p->s + n < p->end && p->s[n] && strchr("+-0123456789.eE", p->s[n]))
			n++;
		char small[64], *buf = n < sizeof small ? small : xmalloc(n + 1);
		memcpy(buf, p->s, n);
		buf[n] = '\0';
		p->s += n;
		char *e;
		v->type = JP_NUMBER;
		v->number = strtod(buf, &e);
		bool bad = *e;
		if (buf != small)
			free(buf);
		if (bad)
			fail(p, "bad number");
		else if (!isfinite(v->number))
			fail(p, "a number too large for a double");
	} else if (p->end - p->s >= 4 && !memcmp(p->s, "true", 4)) {
		v->type = JP_TRUE;
		p->s += 4;
	} else if (p->end - p->s >= 5 && !memcmp(p->s, "false", 5)) {
		v->type = JP_FALSE;
		p->s += 5;
	} else if (p->end - p->s >= 4 && !memcmp(p->s, "null", 4)) {
		v->type = JP_NULL;
		p->s += 4;
	} else
		fail(p, "unexpected character");
}

static void free_members(struct jp_value *v)
{
	for (size_t i = 0; i < v->count; i++) {
		free_members(&v->items[i]);
		if (v->keys)
			free(v->keys[i]);
	}
	free(v->items);
	free(v->keys);
	free(v->string);
}

struct jp_value *jp_parse(const char *text, size_t len, char *err, size_t errlen)
{
	struct parser p = { text, text + len, text, err, errlen, false, 0 };
	struct jp_value *v = xmalloc(sizeof *v);
	parse_value(&p, v);
	/* a .glb pads its JSON chunk with blanks, some writers with NULs */
	while (p.s < p.end && (*p.s == ' ' || *p.s == '\0' || *p.s == '\n' || *p.s == '\r' || *p.s == '\t'))
		p.s++;
	if (!p.failed && p.s != p.end)
		fail(&p, "text after the document");
	if (p.failed) {
		jp_free(v);
		return NULL;
	}
	return v;
}

void jp_free(struct jp_value *v)
{
	if (!v)
		return;
	free_members(v);
	free(v);
}

const struct jp_value *jp_get(const struct jp_value *v, const char *key)
{
	if (!v || v->type != JP_OBJECT)
		return NULL;
	for (size_t i = 0; i < v->count; i++)
		if (!strcmp(v->keys[i], key))
			return &v->items[i];
	return NULL;
}

const struct jp_value *jp_at(const struct jp_value *v, size_t i)
{
	return v && v->type == JP_ARRAY && i < v->count ? &v->items[i] : NULL;
}

double jp_number(const struct jp_value *v, double fallback)
{
	return v && v->type == JP_NUMBER ? v->number : fallback;
}

bool jp_whole(const struct jp_value *v, double max, size_t *out)
{
	if (!v || v->type != JP_NUMBER || !(v->number >= 0 && v->number <= max) || v->number != floor(v->number))
		return false;
	*out = (size_t)v->number;
	return true;
}

const char *jp_string(const struct jp_value *v)
{
	return v && v->type == JP_STRING ? v->string : NULL;
}
