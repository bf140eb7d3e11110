/* phonemes.c - reading and writing phoneme streams (see phonemes.h). */
#include "streams/phonemes.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "streams/fields.h"
#include "streams/meta.h"
#include "util/die.h"
#include "util/textin.h"

void phonemes_init(struct phone_seq *seq) { memset(seq, 0, sizeof *seq); }

void phonemes_add(struct phone_seq *seq, double start, double end, const char *name)
{
	GROW(seq->phones, seq->cap, seq->count + 1);
	struct phone *p = &seq->phones[seq->count++];
	memset(p, 0, sizeof *p);
	p->start = start;
	p->end = end;
	snprintf(p->name, sizeof p->name, "%s", name);
}

void phonemes_add_meta(struct phone_seq *seq, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	meta_vadd(&seq->meta, &seq->meta_count, &seq->meta_cap, fmt, ap);
	va_end(ap);
}

void phonemes_add_word(struct phone_seq *seq, double start, double end, const char *text)
{
	GROW(seq->words, seq->word_cap, seq->word_count + 1);
	seq->words[seq->word_count++] = (struct word){ start, end, xstrdup(text), 0 };
}

/* "# word START END TEXT" (line is the whole comment line). */
static void read_word(struct phone_seq *seq, struct textin *in, char *line)
{
	char *f[2], *p = line + 7;
	for (int n = 0; n < 2; n++) {
		while (*p == ' ' || *p == '\t')
			p++;
		f[n] = p;
		while (*p && *p != ' ' && *p != '\t')
			p++;
		if (*p)
			*p++ = '\0';
	}
	char *text = trim(p);
	if (!*text)
		die_input(in->name, in->line, "expected '# word START END TEXT'");
	stream_check_text(in->name, in->line, "the word", text);
	double start, end;
	if (!parse_double(f[0], &start) || !parse_double(f[1], &end))
		die_input(in->name, in->line, "word times '%s %s' are not numbers", f[0], f[1]);
	if (start < 0 || end < start)
		die_input(in->name, in->line, "word '%s' from %.3f to %.3f: times must be >= 0 and in order", text, start, end);
	stream_check_time(in->name, in->line, "word end", end);
	if (seq->word_count && start < seq->words[seq->word_count - 1].end - 0.0005)
		die_input(in->name, in->line, "word '%s' starts at %.3f, before the previous word ends (%.3f)", text, start,
		          seq->words[seq->word_count - 1].end);
	/* within the 0.5 ms the stream allows, a word starts where the one
	 * before ends: written to the millisecond, they stay in order */
	if (seq->word_count && start < seq->words[seq->word_count - 1].end)
		start = seq->words[seq->word_count - 1].end;
	if (end < start)
		end = start;
	phonemes_add_word(seq, start, end, text);
	seq->words[seq->word_count - 1].line = in->line;
}

void phonemes_free(struct phone_seq *seq)
{
	for (size_t i = 0; i < seq->word_count; i++)
		free(seq->words[i].text);
	free(seq->words);
	meta_free(seq->meta, seq->meta_count);
	free(seq->phones);
	free(seq->source);
	memset(seq, 0, sizeof *seq);
}

static bool is_integer_token(const char *t)
{
	if (*t == '-' || *t == '+')
		t++;
	if (!*t)
		return false;
	for (; *t; t++)
		if (*t < '0' || *t > '9')
			return false;
	return true;
}

struct raw_line { double start, end; char *name; double score; bool has_score; long line; bool integers; };

/* The first pass's state: the lines as read, and what they say about the
 * file (a native stream, a tab-separated label track, integer times). */
struct phone_reader {
	struct textin in;
	bool native, first, tabs, all_integers;
	struct raw_line *raw;
	size_t nraw, rawcap;
};

/* The first non-blank line: a native header (true: the line is used up), an
 * unknown iFACe header (an error), or the first line of a label file. */
static bool read_header(struct phone_reader *rd, char *line)
{
	rd->first = false;
	if (line[0] != '#')
		return false;
	char *t = trim(line + 1);
	if (!strncmp(t, "iface-phonemes", 14)) {
		if (strcmp(t, "iface-phonemes 1"))
			die_input(rd->in.name, rd->in.line, "unsupported stream version '%s' (this program reads iface-phonemes 1)", t);
		rd->native = true;
		return true;
	}
	if (!strncmp(t, "iface-", 6))
		die_input(rd->in.name, rd->in.line, "'# %s' is not a phoneme stream header (expected '# iface-phonemes 1' or a label file)", t);
	return false;
}

/* One "start end phone [score]" line into rd->raw. */
static void read_phone_line(struct phone_reader *rd, char *line)
{
	const char *name = rd->in.name;
	long ln = rd->in.line;
	bool native = rd->native;
	if (strchr(line, '\t'))
		rd->tabs = true;
	char *f[5];
	int n = split_fields(line, f, 4);
	if (n < 3)
		die_input(name, ln, "expected 'start end phone', got %d field%s", n, n == 1 ? "" : "s");
	/* A 4th field is a score: in the native stream, and in HTK label
	 * files ("start end name [score]"); Audacity labels may hold blanks. */
	double score4;
	bool label_score = !native && !rd->tabs && n == 4 && parse_double(f[3], &score4);
	if (n > (native ? 4 : 3) && !(rd->tabs && !native) && !label_score)
		die_input(name, ln, "too many fields (expected 'start end phone [score]')");
	struct raw_line r = { .line = ln };
	if (!parse_double(f[0], &r.start))
		die_input(name, ln, "start time '%s' is not a number", f[0]);
	if (!parse_double(f[1], &r.end))
		die_input(name, ln, "end time '%s' is not a number", f[1]);
	r.integers = is_integer_token(f[0]) && is_integer_token(f[1]);
	if (!r.integers)
		rd->all_integers = false;
	if (strlen(f[2]) >= PHONE_NAME_MAX)
		die_input(name, ln, "phone name '%.20s...' is too long", f[2]);
	stream_check_text(name, ln, "the phone name", f[2]);
	r.name = xstrdup(f[2]);
	if (label_score) {
		r.score = score4;
		r.has_score = true;
	} else if (native && n == 4) {
		if (!parse_double(f[3], &r.score))
			die_input(name, ln, "score '%s' is not a number", f[3]);
		r.has_score = true;
	}
	GROW(rd->raw, rd->rawcap, rd->nraw + 1);
	rd->raw[rd->nraw++] = r;
}

/* The second pass: times in seconds (HTK label files count in 100 ns
 * units), checked in order, gaps of label files as pauses.  Returns the
 * last phone's end. */
static double add_phones(struct phone_seq *seq, struct phone_reader *rd)
{
	const char *name = rd->in.name;
	bool native = rd->native;
	double scale = !native && rd->all_integers && rd->raw[rd->nraw - 1].end >= 10000 ? 1e-7 : 1.0;
	double prev_end = 0;
	for (size_t i = 0; i < rd->nraw; i++) {
		struct raw_line *r = &rd->raw[i];
		double start = r->start * scale, end = r->end * scale;
		if (start < 0)
			die_input(name, r->line, "negative start time %.3f", start);
		if (end < start)
			die_input(name, r->line, "end time %.3f is before start time %.3f", end, start);
		stream_check_time(name, r->line, "end time", end);
		if (i > 0 && start < prev_end - 0.0005)
			die_input(name, r->line, "start time %.3f is before the previous phone's end %.3f (times must not decrease)", start, prev_end);
		if (native && i > 0 && fabs(start - prev_end) > 0.0005)
			die_input(name, r->line, "gap or overlap: phone starts at %.3f but the previous one ends at %.3f", start, prev_end);
		if (!native && start > prev_end + 0.0005)
			phonemes_add(seq, prev_end, start, "sp");   /* label tracks may leave gaps: a pause */
		else if (i > 0) {
			/* within the 0.5 ms allowed, a phone starts where the one
			 * before ends, so that the stream written back (to the
			 * millisecond) joins exactly too */
			start = prev_end;
			if (end < start)
				end = start;
		}
		phonemes_add(seq, start, end, r->name);
		struct phone *p = &seq->phones[seq->count - 1];
		p->score = r->score;
		p->has_score = r->has_score;
		p->line = r->line;
		prev_end = end;
		free(r->name);
	}
	return prev_end;
}

void phonemes_read(struct phone_seq *seq, const char *path)
{
	struct phone_reader rd = { .first = true, .all_integers = true };
	textin_open(&rd.in, path);
	phonemes_init(seq);
	seq->source = xstrdup(rd.in.name);

	char *line;
	while ((line = textin_next(&rd.in))) {
		if (rd.first && !is_blank(line) && read_header(&rd, line))
			continue;
		if (line[0] == '#') {
			if (rd.native && !strncmp(line, "# word ", 7))
				read_word(seq, &rd.in, line);
			else if (rd.native && is_meta_comment(line)) {
				stream_check_text(rd.in.name, rd.in.line, "the provenance line", line);
				phonemes_add_meta(seq, "%s", trim(line + 1));
			}
			continue;
		}
		if (is_blank(line))
			continue;
		if (line[0] == '\\')          /* Audacity spectral-selection line */
			continue;
		read_phone_line(&rd, line);
	}
	if (!rd.nraw)
		die_input(rd.in.name, rd.in.line > 0 ? rd.in.line : 0, "empty phoneme stream (no phones)");
	double last_end = add_phones(seq, &rd);
	free(rd.raw);
	struct word *last = seq->word_count ? &seq->words[seq->word_count - 1] : NULL;
	if (last && last->end > last_end + 0.0005)
		die_input(rd.in.name, last->line, "word '%s' ends at %.3f, after the last phone (%.3f)", last->text, last->end,
		          last_end);
	for (size_t i = 0; i < seq->word_count; i++) {   /* (within the 0.5 ms allowed) */
		if (seq->words[i].end > last_end)
			seq->words[i].end = last_end;
		if (seq->words[i].start > seq->words[i].end)
			seq->words[i].start = seq->words[i].end;
	}
	textin_close(&rd.in);
}

void phonemes_write(FILE *out, const struct phone_seq *seq)
{
	fputs("# iface-phonemes 1\n", out);
	for (size_t i = 0; i < seq->meta_count; i++)
		fprintf(out, "# %s\n", seq->meta[i]);
	size_t w = 0;
	for (size_t i = 0; i < seq->count; i++) {
		const struct phone *p = &seq->phones[i];
		for (; w < seq->word_count && seq->words[w].start < p->start + 0.0005; w++)
			fprintf(out, "# word %.3f %.3f %s\n", seq->words[w].start, seq->words[w].end, seq->words[w].text);
		if (p->has_score)
			fprintf(out, "%.3f %.3f %s %.3f\n", p->start, p->end, p->name, p->score);
		else
			fprintf(out, "%.3f %.3f %s\n", p->start, p->end, p->name);
	}
	for (; w < seq->word_count; w++)
		fprintf(out, "# word %.3f %.3f %s\n", seq->words[w].start, seq->words[w].end, seq->words[w].text);
}
