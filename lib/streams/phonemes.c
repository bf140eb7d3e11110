/* phonemes.c - reading and writing phoneme streams (see phonemes.h). */
#include "streams/phonemes.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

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
	double start, end;
	if (!parse_double(f[0], &start) || !parse_double(f[1], &end))
		die_input(in->name, in->line, "word times '%s %s' are not numbers", f[0], f[1]);
	if (start < 0 || end < start)
		die_input(in->name, in->line, "word '%s' from %.3f to %.3f: times must be >= 0 and in order", text, start, end);
	if (seq->word_count && start < seq->words[seq->word_count - 1].end - 0.0005)
		die_input(in->name, in->line, "word '%s' starts at %.3f, before the previous word ends (%.3f)", text, start,
		          seq->words[seq->word_count - 1].end);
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

void phonemes_read(struct phone_seq *seq, const char *path)
{
	struct textin in;
	textin_open(&in, path);
	phonemes_init(seq);
	seq->source = xstrdup(in.name);

	struct raw_line *raw = NULL;
	size_t nraw = 0, rawcap = 0;
	bool native = false, first = true, tabs = false, all_integers = true;
	char *line;
	while ((line = textin_next(&in))) {
		if (first && !is_blank(line)) {
			first = false;
			if (line[0] == '#') {
				char *t = trim(line + 1);
				if (!strncmp(t, "iface-phonemes", 14)) {
					if (strcmp(t, "iface-phonemes 1"))
						die_input(in.name, in.line, "unsupported stream version '%s' (this program reads iface-phonemes 1)", t);
					native = true;
					continue;
				}
				if (!strncmp(t, "iface-", 6))
					die_input(in.name, in.line, "'# %s' is not a phoneme stream header (expected '# iface-phonemes 1' or a label file)", t);
			}
		}
		if (line[0] == '#') {
			if (native && !strncmp(line, "# word ", 7))
				read_word(seq, &in, line);
			else if (native && is_meta_comment(line))
				phonemes_add_meta(seq, "%s", trim(line + 1));
			continue;
		}
		if (is_blank(line))
			continue;
		if (line[0] == '\\')          /* Audacity spectral-selection line */
			continue;
		if (strchr(line, '\t'))
			tabs = true;
		char *f[5];
		int n = split_fields(line, f, 4);
		if (n < 3)
			die_input(in.name, in.line, "expected 'start end phone', got %d field%s", n, n == 1 ? "" : "s");
		/* A 4th field is a score: in the native stream, and in HTK label
		 * files ("start end name [score]"); Audacity labels may hold blanks. */
		double score4;
		bool label_score = !native && !tabs && n == 4 && parse_double(f[3], &score4);
		if (n > (native ? 4 : 3) && !(tabs && !native) && !label_score)
			die_input(in.name, in.line, "too many fields (expected 'start end phone [score]')");
		struct raw_line r = { .line = in.line };
		if (!parse_double(f[0], &r.start))
			die_input(in.name, in.line, "start time '%s' is not a number", f[0]);
		if (!parse_double(f[1], &r.end))
			die_input(in.name, in.line, "end time '%s' is not a number", f[1]);
		r.integers = is_integer_token(f[0]) && is_integer_token(f[1]);
		if (!r.integers)
			all_integers = false;
		if (strlen(f[2]) >= PHONE_NAME_MAX)
			die_input(in.name, in.line, "phone name '%.20s...' is too long", f[2]);
		r.name = xstrdup(f[2]);
		if (label_score) {
			r.score = score4;
			r.has_score = true;
		} else if (native && n == 4) {
			if (!parse_double(f[3], &r.score))
				die_input(in.name, in.line, "score '%s' is not a number", f[3]);
			r.has_score = true;
		}
		GROW(raw, rawcap, nraw + 1);
		raw[nraw++] = r;
	}
	if (!nraw)
		die_input(in.name, in.line > 0 ? in.line : 0, "empty phoneme stream (no phones)");

	/* HTK label files count time in 100 ns units. */
	double scale = !native && all_integers && raw[nraw - 1].end >= 10000 ? 1e-7 : 1.0;

	double prev_end = 0;
	for (size_t i = 0; i < nraw; i++) {
		struct raw_line *r = &raw[i];
		double start = r->start * scale, end = r->end * scale;
		if (start < 0)
			die_input(in.name, r->line, "negative start time %.3f", start);
		if (end < start)
			die_input(in.name, r->line, "end time %.3f is before start time %.3f", end, start);
		if (i > 0 && start < prev_end - 0.0005)
			die_input(in.name, r->line, "start time %.3f is before the previous phone's end %.3f (times must not decrease)", start, prev_end);
		if (native && i > 0 && fabs(start - prev_end) > 0.0005)
			die_input(in.name, r->line, "gap or overlap: phone starts at %.3f but the previous one ends at %.3f", start, prev_end);
		if (!native && start > prev_end + 0.0005)
			phonemes_add(seq, prev_end, start, "sp");   /* label tracks may leave gaps: a pause */
		phonemes_add(seq, start, end, r->name);
		struct phone *p = &seq->phones[seq->count - 1];
		p->score = r->score;
		p->has_score = r->has_score;
		p->line = r->line;
		prev_end = end;
		free(r->name);
	}
	free(raw);
	if (seq->word_count && seq->words[seq->word_count - 1].end > prev_end + 0.0005)
		die_input(in.name, seq->words[seq->word_count - 1].line, "word '%s' ends at %.3f, after the last phone (%.3f)",
		          seq->words[seq->word_count - 1].text, seq->words[seq->word_count - 1].end, prev_end);
	textin_close(&in);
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
