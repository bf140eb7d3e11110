/* cmudict.c - the CMU pronouncing dictionary and English text (see
 * cmudict.h).  The file is mapped, not read: it is sorted (byte order of its
 * lines, as CMUdict and pocketsphinx ship it), so a word is found by binary
 * search on the mapped lines and start-up costs nothing; a word the search
 * misses is looked for once more line by line, so that an unsorted
 * dictionary still works (slowly). */
#include "text/cmudict.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/clock.h"
#include "util/die.h"
#include "util/mapfile.h"
#include "util/utf8.h"
#include "text/yomi.h"

struct cmudict {
	struct mapfile file;    /* the dictionary, mapped: a lookup touches a few pages */
	char *path;             /* for messages */
	const char *data;
	size_t size;
	double load_seconds;
	int sorted;             /* -1 not known yet, else whether the search can trust a miss */
};

struct cmudict *cmudict_load(const char *path)
{
	double t0 = wall_seconds();
	if (!path || !*path)
		path = getenv("IFACE_CMUDICT");
	if (!path || !*path)
		path = CMUDICT_DEFAULT;
	struct cmudict *d = xcalloc(1, sizeof *d);
	if (!mapfile_open_sparse(&d->file, path))
		die_input(path, 0, "cannot open the CMU pronouncing dictionary: %s%s", strerror(errno),
		          errno == ENOENT ? " (Debian: apt-get install pocketsphinx-en-us)" : "");
	if (d->file.size == 0)
		die_input(path, 0, "not a pronouncing dictionary (empty or not a file)");
	d->path = xstrdup(path);
	d->data = (const char *)d->file.data;
	d->size = d->file.size;
	d->sorted = -1;
	d->load_seconds = wall_seconds() - t0;
	return d;
}

void cmudict_free(struct cmudict *d)
{
	if (!d)
		return;
	mapfile_close(&d->file);
	free(d->path);
	free(d);
}

double cmudict_load_seconds(const struct cmudict *d) { return d->load_seconds; }

static int fold(int c) { return c >= 'A' && c <= 'Z' ? c + 32 : c; }

/* The end of the line that starts at s. */
static size_t line_end(const struct cmudict *d, size_t s)
{
	const char *nl = memchr(d->data + s, '\n', d->size - s);
	return nl ? (size_t)(nl - d->data) : d->size;
}

/* The length of the word of the line at s (up to a blank). */
static size_t word_length(const struct cmudict *d, size_t s)
{
	size_t i = s;
	while (i < d->size && !strchr(" \t\r\n", d->data[i]))
		i++;
	return i - s;
}

/* A variant's line ("word(2) ..."): left out of the search, and of the
 * order (pocketsphinx's file has "one(2)" before "one's"). */
static bool is_variant(const struct cmudict *d, size_t s)
{
	size_t n = word_length(d, s);
	return n > 2 && d->data[s + n - 1] == ')' && memchr(d->data + s, '(', n);
}

/* The next line at or after s that is not a variant (or limit). */
static size_t skip_variants(const struct cmudict *d, size_t s, size_t limit)
{
	while (s < limit && is_variant(d, s))
		s = line_end(d, s) + 1;
	return s < limit ? s : limit;
}

/* Compare the word of the line at s with key, case folded. */
static int compare(const struct cmudict *d, size_t s, const char *key, size_t klen)
{
	size_t wlen = word_length(d, s);
	for (size_t i = 0;; i++) {
		int a = i < wlen ? fold((unsigned char)d->data[s + i]) : 0;
		int b = i < klen ? fold((unsigned char)key[i]) : 0;
		if (a != b || a == 0)
			return a - b;
	}
}

/* The phones of the line at s (its word matched), stress digits and all. */
static const char *phones_of(const struct cmudict *d, size_t s, size_t klen, size_t *plen)
{
	size_t end = line_end(d, s), p = s + klen;
	while (p < end && (d->data[p] == ' ' || d->data[p] == '\t'))
		p++;
	while (end > p && (d->data[end - 1] == '\r' || d->data[end - 1] == ' '))
		end--;
	*plen = end - p;
	return end > p ? d->data + p : NULL;
}

/* Whether the words (variants left out) are in the order the search
 * assumes: found out once, at the first miss (one pass over the file). */
static bool is_sorted(struct cmudict *d)
{
	if (d->sorted >= 0)
		return d->sorted;
	d->sorted = 1;
	size_t prev = skip_variants(d, 0, d->size);
	for (size_t s = prev; s < d->size; prev = s) {
		s = skip_variants(d, line_end(d, s) + 1, d->size);
		if (s < d->size && compare(d, prev, d->data + s, word_length(d, s)) > 0) {
			d->sorted = 0;
			break;
		}
	}
	return d->sorted;
}

const char *cmudict_lookup(const struct cmudict *d, const char *word, size_t len, size_t *plen)
{
	if (len == 0 || memchr(word, ' ', len))
		return NULL;
	size_t lo = 0, hi = d->size;
	while (lo < hi) {   /* the first word (not a variant) >= the key */
		size_t mid = lo + (hi - lo) / 2, s = mid;
		while (s > lo && d->data[s - 1] != '\n')
			s--;
		size_t t = skip_variants(d, s, hi);
		if (t >= hi)
			hi = s;     /* only variants in [s, hi) */
		else if (compare(d, t, word, len) < 0)
			lo = line_end(d, t) + 1;
		else
			hi = t;
	}
	lo = skip_variants(d, lo, d->size);
	if (lo < d->size && compare(d, lo, word, len) == 0)
		return phones_of(d, lo, len, plen);
	if (is_sorted((struct cmudict *)d))
		return NULL;
	for (size_t s = 0; s < d->size; s = line_end(d, s) + 1)   /* not sorted: line by line */
		if (!is_variant(d, s) && compare(d, s, word, len) == 0)
			return phones_of(d, s, len, plen);
	return NULL;
}

/* ---- text ---------------------------------------------------------------- */

/* The phones of word w's entry p[0..n), each checked: a phone that is not
 * ARPAbet would only fail later, as a model the aligner lacks. */
static void add_phones(const struct cmudict *d, struct pron *out, const char *w, size_t wlen, const char *p,
                       size_t n)
{
	char one[16];
	for (size_t i = 0; i < n;) {
		size_t k = 0, start = i;
		while (i < n && p[i] != ' ' && p[i] != '\t') {
			if (k < sizeof one - 1 && !(p[i] >= '0' && p[i] <= '9'))
				one[k++] = p[i];   /* stress digits dropped */
			i++;
		}
		one[k] = '\0';
		if (k && (i - start >= sizeof one || !phone_valid(one, PHONESET_ARPABET)))
			die_input(d->path, 0, "the entry of '%.*s' holds '%.*s', which is not an ARPAbet phone", (int)wlen, w,
			          (int)(i - start < 40 ? i - start : 40), p + start);
		if (k)
			pron_add(out, one);
		i++;
	}
}

static bool add_word(const struct cmudict *d, struct pron *out, const char *w, size_t n)
{
	size_t plen;
	const char *p = cmudict_lookup(d, w, n, &plen);
	if (p)
		add_phones(d, out, w, n, p, plen);
	return p != NULL;
}

/* English number words for an integer below a billion, each looked up. */
static void say_integer(const struct cmudict *d, struct pron *out, unsigned long v)
{
	static const char *const ones[20] = { "zero", "one", "two", "three", "four", "five",
		"six", "seven", "eight", "nine", "ten", "eleven", "twelve", "thirteen",
		"fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen" };
	static const char *const tens[10] = { "", "", "twenty", "thirty", "forty", "fifty",
		"sixty", "seventy", "eighty", "ninety" };
	static const struct { unsigned long value; const char *name; } big[] = {
		{ 1000000, "million" }, { 1000, "thousand" }, { 100, "hundred" } };
	for (size_t b = 0; b < 3; b++)
		if (v >= big[b].value) {
			say_integer(d, out, v / big[b].value);
			add_word(d, out, big[b].name, strlen(big[b].name));
			v %= big[b].value;
			if (v == 0)
				return;
		}
	if (v >= 20) {
		add_word(d, out, tens[v / 10], strlen(tens[v / 10]));
		if (v % 10 == 0)
			return;
		v %= 10;
	}
	add_word(d, out, ones[v], strlen(ones[v]));
}

/* A number token (ASCII digits, ",ddd" groups, ".d" fraction). */
static void say_number(const struct cmudict *d, struct pron *out, const char *s, size_t n)
{
	unsigned long v = 0;
	size_t i = 0, digits = 0;
	for (; i < n && s[i] != '.'; i++)
		if (s[i] >= '0' && s[i] <= '9') {
			v = v * 10 + (unsigned long)(s[i] - '0');
			if (++digits > 9)
				break;
		}
	if (digits > 9 || (digits > 1 && s[0] == '0')) {
		for (i = 0; i < n && s[i] != '.'; i++)      /* digit by digit */
			if (s[i] >= '0' && s[i] <= '9')
				say_integer(d, out, (unsigned long)(s[i] - '0'));
	} else {
		say_integer(d, out, v);
	}
	for (; i < n; i++)
		if (s[i] == '.')
			add_word(d, out, "point", 5);
		else
			say_integer(d, out, (unsigned long)(s[i] - '0'));
}

static bool is_alnum(char c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

/* One line, already folded to ASCII where it could be (col[k]: the column
 * of byte k as written). */
static void read_english(const struct cmudict *d, struct pron *out, const char *s, size_t n,
                         const size_t *col, const char *source, long line)
{
	for (size_t i = 0; i < n;) {
		unsigned char c = (unsigned char)s[i];
		if (!is_alnum((char)c)) {
			uint32_t cp;
			size_t step = utf8_decode(s + i, n - i, &cp);
			if (!g2p_is_pause(cp)) {
				char shown[8];
				shown[utf8_encode(cp, shown)] = '\0';
				g2p_die_at(source, line, col[i], "unknown character '%s'", shown);
			}
			pron_add(out, "|");
			i += step ? step : 1;
			continue;
		}
		if (c >= '0' && c <= '9') {
			size_t len = yomi_number_length(s + i, n - i);
			say_number(d, out, s + i, len);
			i += len;
			continue;
		}
		/* a word: letters and digits, with ' - . between them */
		size_t end = i;
		while (end < n && (is_alnum(s[end]) ||
		                   ((s[end] == '\'' || s[end] == '-' || s[end] == '.') &&
		                    end + 1 < n && is_alnum(s[end + 1]))))
			end++;
		if (end < n && s[end] == '.' && add_word(d, out, s + i, end + 1 - i)) {
			i = end + 1;                            /* "mr." */
			continue;
		}
		if (add_word(d, out, s + i, end - i)) {
			i = end;
			continue;
		}
		/* part by part at hyphens and periods ("well-made", "a.m") */
		for (size_t p = i; p < end;) {
			size_t q = p;
			while (q < end && s[q] != '-' && s[q] != '.')
				q++;
			if (!add_word(d, out, s + p, q - p)) {
				char word[256];
				snprintf(word, sizeof word, "%.*s", (int)(q - p), s + p);
				g2p_die_at(source, line, col[p],
				           "'%s' is not in the CMU pronouncing dictionary "
				           "(spell it as it sounds, or give phones with -p)", word);
			}
			p = q < end ? q + 1 : q;
		}
		i = end;
	}
}

void cmudict_text(const struct cmudict *d, struct pron *out, const char *utf8,
                  const char *source_name, long first_line)
{
	size_t start = out->count, cap = 0, ccap = 0;
	char *buf = NULL;
	size_t *col = NULL;
	long line = first_line;
	for (const char *s = utf8;; line++) {
		const char *nl = strchr(s, '\n');
		size_t len = nl ? (size_t)(nl - s) : strlen(s), n = 0, c = 1;
		GROW(buf, cap, len + 1);
		GROW(col, ccap, len + 1);
		/* fold full-width ASCII and the typographic apostrophe */
		for (size_t i = 0; i < len; c++) {
			uint32_t cp;
			size_t step = utf8_decode(s + i, len - i, &cp);
			if (!step)
				g2p_die_at(source_name, line, c, "invalid UTF-8%s", "");
			if (cp >= 0xff01 && cp <= 0xff5e)
				cp -= 0xfee0;
			if (cp == 0x2019)
				cp = '\'';
			size_t k = utf8_encode(cp, buf + n);
			for (size_t b = 0; b < k; b++)
				col[n + b] = c;
			n += k;
			i += step;
		}
		col[n] = c;
		read_english(d, out, buf, n, col, source_name, line);
		if (!nl)
			break;
		pron_add(out, "|");
		s = nl + 1;
	}
	if (out->count > start)
		pron_trim(out);
	free(buf);
	free(col);
}
