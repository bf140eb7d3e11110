/* g2p.c - Japanese text and phone strings to phone sequences (see g2p.h).
 *
 * A line of text is cut into runs: Japanese (kanji and kana), numbers,
 * Latin letters, symbols said as words, and pauses (punctuation and
 * blanks).  The whole line goes through MeCab once, with token boundaries
 * forced at the edges of the Japanese runs, so that context still decides
 * the readings (Ｋは: は is the particle ワ); for each MeCab token of a
 * Japanese run we take IPADIC's pronunciation (feature 8, 王 オー), else its
 * reading (feature 7), else the surface when it is kana.  A run of kanji
 * numerals (三百六十五) is read by our own number rules, which MeCab gets
 * wrong (サンヒャク).  Numbers in digits, letters and symbols get the readings
 * of yomi.h; the katakana of the whole text then goes through kana.h.
 */
#include "text/g2p.h"

#include <mecab.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "text/kana.h"
#include "util/clock.h"
#include "util/die.h"
#include "util/utf8.h"
#include "text/yomi.h"

/* ---- MeCab, once per process -------------------------------------------- */

static struct {
	mecab_model_t *model;
	mecab_t *tagger;
	mecab_lattice_t *lattice;
	double startup;
} mc;

double g2p_mecab_startup_seconds(void) { return mc.startup; }

/* The IPADIC in UTF-8: $IFACE_MECAB_DICDIR, else Debian's ipadic-utf8, else
 * MeCab's own default (mecabrc). */
static void mecab_start(void)
{
	static const char debian_dic[] = "/var/lib/mecab/dic/ipadic-utf8";
	if (mc.tagger)
		return;
	double t0 = wall_seconds();
	const char *dir = getenv("IFACE_MECAB_DICDIR");
	char arg[4200] = "";
	if (!dir || !*dir) {
		FILE *f = fopen("/var/lib/mecab/dic/ipadic-utf8/sys.dic", "rb");
		dir = f ? debian_dic : NULL;
		if (f)
			fclose(f);
	}
	if (dir)
		snprintf(arg, sizeof arg, "-d %s", dir);
	mc.model = mecab_model_new2(arg);
	if (!mc.model)
		die("cannot start MeCab%s%s: %s (Debian: apt-get install mecab-ipadic-utf8)",
		    dir ? " with the dictionary " : "", dir ? dir : "", mecab_strerror(NULL));
	const mecab_dictionary_info_t *info = mecab_model_dictionary_info(mc.model);
	if (info && info->charset && strcasecmp(info->charset, "utf-8") && strcasecmp(info->charset, "utf8"))
		die("the MeCab dictionary %s is in %s, not UTF-8 (Debian: mecab-ipadic-utf8)",
		    info->filename, info->charset);
	mc.tagger = mecab_model_new_tagger(mc.model);
	mc.lattice = mecab_model_new_lattice(mc.model);
	if (!mc.tagger || !mc.lattice)
		die("cannot start MeCab: %s", mecab_strerror(NULL));
	mc.startup = wall_seconds() - t0;
}

/* ---- characters and runs ------------------------------------------------- */

enum cls { C_JP, C_DIGIT, C_LATIN, C_SYMBOL, C_PAUSE, C_BAD };

static bool is_kanji(uint32_t cp)
{
	return (cp >= 0x3400 && cp <= 0x4dbf) || (cp >= 0x4e00 && cp <= 0x9fff) ||
	       (cp >= 0xf900 && cp <= 0xfaff) || (cp >= 0x20000 && cp <= 0x3ffff) ||
	       cp == 0x3005 || cp == 0x3006 || cp == 0x3007 || cp == 0x303b;   /* 々 〆 〇 〻 */
}

bool g2p_is_pause(uint32_t cp)
{
	static const char ascii[] = " \t\r\n\f\v!\"'(),-./:;?[]{}~`_|";
	/* 、。，．・：；？！「」『』（）〔〕［］｛｝〈〉《》【】〖〗〘〙〝〞〟‘’“”…‥―—–‐〜～ and half-width ｡｢｣､･ */
	static const uint32_t other[] = {
		0x3000, 0x00a0, 0x3001, 0x3002, 0x30fb, 0x300c, 0x300d, 0x300e, 0x300f,
		0x3008, 0x3009, 0x300a, 0x300b, 0x3010, 0x3011, 0x3014, 0x3015, 0x3016,
		0x3017, 0x3018, 0x3019, 0x301d, 0x301e, 0x301f, 0x2018, 0x2019, 0x201c,
		0x201d, 0x2026, 0x2025, 0x2015, 0x2014, 0x2013, 0x2010, 0x301c, 0xff61,
		0xff62, 0xff63, 0xff64, 0xff65,
	};
	if (cp >= 0xff01 && cp <= 0xff5e)
		cp -= 0xfee0;                   /* full-width ASCII forms */
	if (cp < 0x80)
		return cp && strchr(ascii, (int)cp);
	for (size_t i = 0; i < sizeof other / sizeof other[0]; i++)
		if (other[i] == cp)
			return true;
	return false;
}

static enum cls classify(uint32_t cp)
{
	if (kana_is_kana(cp) || is_kanji(cp)) return C_JP;
	if (yomi_digit(cp) >= 0) return C_DIGIT;
	if (yomi_letter(cp)) return C_LATIN;
	if (yomi_symbol(cp)) return C_SYMBOL;
	if (g2p_is_pause(cp)) return C_PAUSE;
	return C_BAD;
}

struct run { enum cls cls; size_t start, end; };   /* byte offsets in the line */

/* Where messages point: "source:line:col".  text is the line as
 * normalised (normalise_line); col[k] is the column, in the line as written,
 * of the character at byte k of text. */
struct where { const char *source; long line; const char *text; size_t len; size_t *col; };

static size_t column_of(const struct where *w, size_t offset)
{
	return w->col[offset < w->len ? offset : w->len];
}

void g2p_die_at(const char *source, long line, size_t col, const char *fmt, const char *arg)
{
	char place[4200];
	snprintf(place, sizeof place, "%s:%ld:%zu", source, line, col);
	die_input(place, 0, fmt, arg);
}

static noreturn void die_at(const struct where *w, size_t offset, const char *fmt, const char *arg)
{
	g2p_die_at(w->source, w->line, column_of(w, offset), fmt, arg);
}

static void bad_character(const struct where *w, size_t offset, uint32_t cp)
{
	char shown[16];
	if (cp < 0x20 || cp == 0x7f || (cp >= 0x80 && cp < 0xa0) || (cp >= 0x2000 && cp <= 0x200f) ||
	    (cp >= 0x2028 && cp <= 0x202f) || cp == 0xfeff)
		snprintf(shown, sizeof shown, "U+%04X", (unsigned)cp);
	else
		shown[utf8_encode(cp, shown)] = '\0';
	die_at(w, offset, "unknown character '%s'", shown);
}

/* Cut a line into runs; dies at a character we cannot read. */
static size_t cut_runs(const struct where *w, struct run **runs, size_t *cap)
{
	size_t n = 0;
	for (size_t i = 0; i < w->len;) {
		uint32_t cp;
		size_t step = utf8_decode(w->text + i, w->len - i, &cp);
		enum cls c = classify(cp);
		if (c == C_BAD)
			bad_character(w, i, cp);
		size_t end = i + step;
		if (c == C_DIGIT) {
			end = i + yomi_number_length(w->text + i, w->len - i);
		} else if (c != C_SYMBOL) {
			while (end < w->len) {
				uint32_t next;
				size_t s = utf8_decode(w->text + end, w->len - end, &next);
				if (!s || classify(next) != c)
					break;
				end += s;
			}
		}
		GROW(*runs, *cap, n + 1);
		(*runs)[n++] = (struct run){ c, i, end };
		i = end;
	}
	return n;
}

/* ---- readings ---------------------------------------------------------- */

static bool all_kana(const char *s, size_t len)
{
	if (len == 0)
		return false;
	for (size_t i = 0; i < len;) {
		uint32_t cp;
		size_t step = utf8_decode(s + i, len - i, &cp);
		if (!step || !kana_is_kana(cp))
			return false;
		i += step;
	}
	return true;
}

/* Field k of a MeCab feature string: *len bytes at the result, or NULL. */
static const char *feature_field(const char *feature, int k, size_t *len)
{
	const char *p = feature;
	for (int i = 0; i < k; i++) {
		p = strchr(p, ',');
		if (!p)
			return NULL;
		p++;
	}
	*len = strcspn(p, ",");
	return p;
}

static bool is_kanji_numeral_token(const mecab_node_t *node)
{
	return !strncmp(node->feature, "名詞,数,", strlen("名詞,数,")) &&
	       !all_kana(node->surface, node->length);
}

/* Write the reading of one MeCab token of a Japanese run. */
static void token_reading(FILE *kana, const mecab_node_t *node, const struct where *w)
{
	size_t len;
	const char *f;
	for (int k = 8; k >= 7; k--)
		if ((f = feature_field(node->feature, k, &len)) && all_kana(f, len)) {
			if (all_kana(node->surface, node->length))
				fwrite(f, 1, len, kana);
			else
				kana_put_sino(kana, f, len);
			return;
		}
	if (all_kana(node->surface, node->length)) {
		fwrite(node->surface, 1, node->length, kana);
		return;
	}
	char word[256];
	snprintf(word, sizeof word, "%.*s", (int)node->length, node->surface);
	die_at(w, (size_t)(node->surface - w->text),
	       "no reading for '%s' in the MeCab dictionary (write it in kana)", word);
}

/* MeCab's tokens of a line, parsed a piece at a time.  A piece is the text
 * between two pauses (readings do not depend on context across punctuation
 * or blanks), cut at PIECE_MAX bytes, because once token boundaries are
 * forced MeCab's search grows with the square of the sentence (a 14 kB line
 * took seconds); a piece of one run forces none. */
enum { PIECE_MAX = 1024 };

struct piece { size_t start, end, run0, run1; };   /* bytes; runs [run0, run1) */

struct tokens {
	const struct where *w;
	const struct run *runs;
	struct piece *pieces;
	size_t npieces, cap;
	long current;                   /* the piece parsed now, -1 before the first */
	const mecab_node_t *node;       /* its next token not yet passed */
};

static size_t offset_of(const struct tokens *t, const mecab_node_t *node)
{
	return (size_t)(node->surface - t->w->text);
}

static void add_piece(struct tokens *t, size_t start, size_t end, size_t run0, size_t run1)
{
	GROW(t->pieces, t->cap, t->npieces + 1);
	t->pieces[t->npieces++] = (struct piece){ start, end, run0, run1 };
}

/* Cut the runs of a line into pieces. */
static void cut_pieces(struct tokens *t, const struct run *runs, size_t n)
{
	const char *text = t->w->text;
	t->runs = runs;
	t->npieces = 0;
	t->current = -1;
	t->node = NULL;
	for (size_t r = 0; r < n;) {
		if (runs[r].cls == C_PAUSE) {
			r++;
			continue;
		}
		size_t start = runs[r].start, run0 = r;
		while (r < n && runs[r].cls != C_PAUSE) {
			if (runs[r].end - start > PIECE_MAX && r > run0) {
				add_piece(t, start, runs[r].start, run0, r);    /* at a run boundary */
				start = runs[r].start;
				run0 = r;
			}
			while (runs[r].end - start > PIECE_MAX) {          /* a very long run */
				size_t cut = start + PIECE_MAX;
				while ((text[cut] & 0xc0) == 0x80)
					cut--;
				add_piece(t, start, cut, run0, r + 1);
				start = cut;
				run0 = r;
			}
			r++;
		}
		add_piece(t, start, runs[r - 1].end, run0, r);
	}
}

static void parse_piece(struct tokens *t, const struct piece *p)
{
	mecab_start();
	mecab_lattice_set_sentence2(mc.lattice, t->w->text + p->start, p->end - p->start);
	for (size_t r = p->run0 + 1; r < p->run1; r++)   /* forced boundaries between runs */
		if (t->runs[r].start > p->start && t->runs[r].start < p->end)
			mecab_lattice_set_boundary_constraint(mc.lattice, t->runs[r].start - p->start,
			                                      MECAB_TOKEN_BOUNDARY);
	if (!mecab_parse_lattice(mc.tagger, mc.lattice))
		die("MeCab failed on %s:%ld: %s", t->w->source, t->w->line, mecab_lattice_strerror(mc.lattice));
	t->node = mecab_lattice_get_bos_node(mc.lattice)->next;
}

/* The first token that starts at or after byte pos and before limit (NULL
 * when none), parsing the pieces it needs, in order. */
static const mecab_node_t *token_at(struct tokens *t, size_t pos, size_t limit)
{
	while (pos < limit) {
		if (t->current < 0 || t->pieces[t->current].end <= pos) {
			long k = t->current + 1;
			while ((size_t)k < t->npieces && t->pieces[k].end <= pos)
				k++;
			if ((size_t)k >= t->npieces)
				return NULL;
			t->current = k;
			parse_piece(t, &t->pieces[k]);
		}
		while (t->node && t->node->stat != MECAB_EOS_NODE && offset_of(t, t->node) < pos)
			t->node = t->node->next;
		if (t->node && t->node->stat != MECAB_EOS_NODE)
			return offset_of(t, t->node) < limit ? t->node : NULL;
		pos = t->pieces[t->current].end;        /* this piece is done: the next one */
	}
	return NULL;
}

/* The token after node when it starts before limit in the same piece. */
static const mecab_node_t *next_in(const struct tokens *t, const mecab_node_t *node, size_t limit)
{
	const mecab_node_t *next = node->next;
	return next && next->stat != MECAB_EOS_NODE && offset_of(t, next) < limit ? next : NULL;
}

/* The number (digits or kanji numerals, s: len bytes) read together with the
 * token that follows it when that token is a counter we know (三本
 * サンボン): returns the reading, or NULL. */
static char *counted(const char *s, size_t len, const mecab_node_t *next)
{
	char digits[17];
	if (!next || next->surface != s + len || !yomi_integer_digits(s, len, digits))
		return NULL;
	return yomi_counted(digits, next->surface, next->length);
}

/* The readings of the tokens of a Japanese run from byte from on. */
static void read_japanese(FILE *kana, struct tokens *t, const struct run *run, size_t from,
                          const struct where *w)
{
	for (const mecab_node_t *node; (node = token_at(t, from, run->end));) {
		from = offset_of(t, node) + node->length;
		if (is_kanji_numeral_token(node)) {
			const mecab_node_t *last = node, *next;
			while ((next = next_in(t, last, run->end)) && is_kanji_numeral_token(next) &&
			       next->surface == last->surface + last->length)
				last = next;
			size_t len = (size_t)(last->surface + last->length - node->surface);
			next = next_in(t, last, run->end);
			char *r = counted(node->surface, len, next);
			if (r)
				last = next;
			else
				r = yomi_kanji_number(node->surface, len);
			if (r) {
				fputs(r, kana);
				free(r);
				from = offset_of(t, last) + last->length;
				continue;
			}
		}
		token_reading(kana, node, w);
	}
}

/* Half-width katakana widened and sound marks composed (ｶﾞ -> ガ, は゜ ->
 * ぱ), so that MeCab sees the words as they are usually written.  Fills
 * w->text, w->len and w->col from the line as written (len bytes at s). */
static void normalise_line(struct where *w, const char *s, size_t len, char **buf, size_t **col)
{
	size_t n = 0, col_no = 1, last = (size_t)-1;
	*buf = xrealloc(*buf, len + 1);
	*col = xrealloc(*col, (len + 1) * sizeof **col);
	for (size_t i = 0; i < len; col_no++) {
		uint32_t cp, v;
		size_t step = utf8_decode(s + i, len - i, &cp);
		if (!step)
			g2p_die_at(w->source, w->line, col_no, "invalid UTF-8%s", "");
		i += step;
		cp = kana_widen(cp);
		if (kana_sound_mark(cp) && last != (size_t)-1) {
			uint32_t base;
			utf8_decode(*buf + last, n - last, &base);
			if ((v = kana_compose(base, cp))) {
				n = last;       /* a composed kana is never longer than its two parts */
				cp = v;
			}
		}
		last = n;
		size_t k = utf8_encode(cp, *buf + n);
		for (size_t b = 0; b < k; b++)
			(*col)[n + b] = col_no;
		n += k;
	}
	(*col)[n] = col_no;
	(*buf)[n] = '\0';
	w->text = *buf;
	w->len = n;
	w->col = *col;
}

static void read_line(FILE *kana, const struct where *w, struct run **runs, size_t *cap,
                      struct tokens *t)
{
	size_t n = cut_runs(w, runs, cap), from = 0;
	t->w = w;
	cut_pieces(t, *runs, n);
	for (size_t r = 0; r < n; r++) {
		const struct run *run = &(*runs)[r];
		const char *s = w->text + run->start;
		size_t len = run->end - run->start;
		switch (run->cls) {
		case C_JP:
			read_japanese(kana, t, run, from > run->start ? from : run->start, w);
			break;
		case C_DIGIT: {
			/* 3本: the counter is the first token of the next run */
			const struct run *after = r + 1 < n ? &(*runs)[r + 1] : NULL;
			const mecab_node_t *next = after && after->cls == C_JP
				? token_at(t, after->start, after->end) : NULL;
			char *reading = counted(s, len, next);
			if (reading)
				from = offset_of(t, next) + next->length;
			else
				reading = yomi_number(s, len);
			fputs(reading, kana);
			free(reading);
			break;
		}
		case C_LATIN:
		case C_SYMBOL:
			for (size_t i = 0; i < len;) {
				uint32_t cp;
				i += utf8_decode(s + i, len - i, &cp);
				fputs(run->cls == C_LATIN ? yomi_letter(cp) : yomi_symbol(cp), kana);
			}
			break;
		case C_PAUSE:
		case C_BAD:
			fputc('|', kana);
			break;
		}
	}
}

void g2p_text(struct pron *out, const char *utf8, const char *source_name, long first_line)
{
	char *buf = NULL, *norm = NULL;
	size_t size = 0, cap = 0, start = out->count, *col = NULL;
	struct run *runs = NULL;
	struct tokens tokens = { 0 };
	FILE *kana = open_memstream(&buf, &size);
	if (!kana)
		die_errno("open_memstream");
	struct where w = { source_name, first_line, NULL, 0, NULL };
	for (const char *line = utf8;; w.line++) {
		const char *nl = strchr(line, '\n');
		normalise_line(&w, line, nl ? (size_t)(nl - line) : strlen(line), &norm, &col);
		read_line(kana, &w, &runs, &cap, &tokens);
		if (!nl)
			break;
		fputc('|', kana);
		line = nl + 1;
	}
	fclose(kana);
	if (kana_to_pron(out, buf, size) != size)
		die("%s: the kana rules cannot read their own readings: %s", source_name, buf);
	if (out->count > start)
		pron_trim(out);
	free(buf);
	free(norm);
	free(col);
	free(runs);
	free(tokens.pieces);
}

/* ---- phone strings ------------------------------------------------------ */

static void phones_token(struct pron *out, char *tok, size_t col, bool first, bool last,
                         const char *source, enum phone_set set)
{
	if (!strcmp(tok, "sp")) {
		pron_add(out, "|");
		return;
	}
	if ((first && !strcmp(tok, "silB")) || (last && !strcmp(tok, "silE")))
		return;
	if (!strcmp(tok, "-") && set == PHONESET_JULIUS) {
		char *prev = out->count ? out->units[out->count - 1].phone : NULL;
		if (!prev || !strchr("aiueo", prev[0]) || prev[1])
			die_input(source, 0, "'-' (long vowel) at column %zu does not follow a short vowel", col);
		strcat(prev, ":");
		return;
	}
	if (set == PHONESET_ARPABET) {
		for (char *c = tok; *c; c++)
			*c = (char)(*c >= 'a' && *c <= 'z' ? *c - 32 : *c);
		size_t n = strlen(tok);
		if (n > 1 && tok[n - 1] >= '0' && tok[n - 1] <= '2')
			tok[n - 1] = '\0';   /* stress */
	}
	if (!phone_valid(tok, set))
		die_input(source, 0, "unknown phone '%s' at column %zu (the %s phones are: %s)", tok, col,
		          set == PHONESET_JULIUS ? "Julius" : "ARPAbet", phone_set_list(set));
	pron_add(out, tok);
}

void g2p_phones_in(struct pron *out, const char *spec, const char *source_name, enum phone_set set)
{
	size_t start = out->count, len = strlen(spec), col = 1, tokcol = 1, n = 0;
	char tok[64];
	bool first = true, toolong = false;
	for (size_t i = 0; i <= len;) {
		uint32_t cp = 0;
		size_t step = i < len ? utf8_decode(spec + i, len - i, &cp) : 1;
		if (i < len && !step)
			die_input(source_name, 0, "invalid UTF-8 at column %zu", col);
		bool blank = i == len || cp == ' ' || cp == '\t' || cp == '\n' || cp == '\r' || cp == 0x3000;
		bool pause = cp == '|' || cp == ',';
		if (blank || pause) {
			if (n) {
				tok[n] = '\0';
				if (toolong)
					die_input(source_name, 0, "unknown phone '%.20s...' at column %zu", tok, tokcol);
				/* is it the last token? only blanks and pauses follow */
				bool last = spec[i + strspn(spec + i, " \t\r\n|,")] == '\0';
				phones_token(out, tok, tokcol, first, last, source_name, set);
				first = false;
				n = 0;
				toolong = false;
			}
			if (pause)
				pron_add(out, "|");
		} else {
			if (n == 0)
				tokcol = col;
			if (n + step < sizeof tok)
				memcpy(tok + n, spec + i, step), n += step;
			else
				toolong = true;
		}
		i += step;
		col++;
	}
	if (out->count > start)
		pron_trim(out);
}

void g2p_phones(struct pron *out, const char *spec, const char *source_name)
{
	g2p_phones_in(out, spec, source_name, PHONESET_JULIUS);
}
