/* phone_formats.c - alignment writers for other tools (see phone_formats.h). */
#include "streams/phone_formats.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

bool phone_format_parse(const char *name, enum phone_out_format *fmt)
{
	static const struct { const char *name; enum phone_out_format fmt; } names[] = {
		{ "native", PHONE_OUT_NATIVE }, { "phonemes", PHONE_OUT_NATIVE }, { "lab", PHONE_OUT_LAB },
		{ "textgrid", PHONE_OUT_TEXTGRID }, { "json", PHONE_OUT_JSON }, { "htk", PHONE_OUT_HTK },
	};
	for (size_t i = 0; i < sizeof names / sizeof *names; i++)
		if (strcmp(name, names[i].name) == 0) {
			*fmt = names[i].fmt;
			return true;
		}
	return false;
}

/* A string as a JSON / TextGrid literal (both escape '"'; JSON also '\'). */
static void quoted(FILE *out, const char *s, bool json)
{
	fputc('"', out);
	for (; *s; s++) {
		if (*s == '"') fputs(json ? "\\\"" : "\"\"", out);
		else if (json && *s == '\\') fputs("\\\\", out);
		else if (json && (unsigned char)*s < 0x20) fprintf(out, "\\u%04x", *s);
		else fputc(*s, out);
	}
	fputc('"', out);
}

static long htk_units(double seconds) { return lround(seconds * 1e7); }

/* One TextGrid interval tier over [xmin, xmax]: each interval starts where
 * the one before ends (Praat wants exact joins; the stream allows 0.5 ms),
 * and time the labels leave uncovered is an empty interval. */
struct interval { double start, end; const char *text; };

static void textgrid_tier(FILE *out, int item, const char *name, const struct interval *in, size_t n,
                          double xmin, double xmax)
{
	struct interval *all = xmalloc(sizeof *all * (2 * n + 1));
	size_t count = 0;
	double t = xmin;
	for (size_t i = 0; i < n; i++) {
		if (in[i].start > t + 0.0005)
			all[count++] = (struct interval){ t, in[i].start, "" };
		all[count++] = (struct interval){ t > in[i].start - 0.0005 ? t : in[i].start, in[i].end, in[i].text };
		t = in[i].end;
	}
	if (xmax > t + 0.0005)
		all[count++] = (struct interval){ t, xmax, "" };
	fprintf(out, "    item [%d]:\n        class = \"IntervalTier\"\n        name = \"%s\"\n", item, name);
	fprintf(out, "        xmin = %.4f\n        xmax = %.4f\n        intervals: size = %zu\n", xmin, xmax, count);
	for (size_t i = 0; i < count; i++) {
		fprintf(out, "        intervals [%zu]:\n            xmin = %.4f\n            xmax = %.4f\n            text = ",
		        i + 1, all[i].start, all[i].end);
		quoted(out, all[i].text, false);
		fputc('\n', out);
	}
	free(all);
}

void phone_format_write(FILE *out, const struct phone_seq *seq, enum phone_out_format fmt)
{
	const struct phone *p = seq->phones;
	size_t n = seq->count;
	double xmin = n ? p[0].start : 0, xmax = n ? p[n - 1].end : 0;
	switch (fmt) {
	case PHONE_OUT_NATIVE:
		phonemes_write(out, seq);
		break;
	case PHONE_OUT_LAB:
		for (size_t i = 0; i < n; i++)
			fprintf(out, "%.4f %.4f %s\n", p[i].start, p[i].end, p[i].name);
		break;
	case PHONE_OUT_HTK:
		for (size_t i = 0; i < n; i++) {
			fprintf(out, "%ld %ld %s", htk_units(p[i].start), htk_units(p[i].end), p[i].name);
			if (p[i].has_score) fprintf(out, " %.3f", p[i].score);
			fputc('\n', out);
		}
		break;
	case PHONE_OUT_TEXTGRID: {
		fprintf(out, "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n");
		fprintf(out, "xmin = %.4f\nxmax = %.4f\ntiers? <exists>\nsize = %d\nitem []:\n", xmin, xmax,
		        seq->word_count ? 2 : 1);
		size_t most = n > seq->word_count ? n : seq->word_count;
		struct interval *items = xmalloc(sizeof *items * (most + 1));
		int item = 1;
		if (seq->word_count) {
			for (size_t i = 0; i < seq->word_count; i++)
				items[i] = (struct interval){ seq->words[i].start, seq->words[i].end, seq->words[i].text };
			textgrid_tier(out, item++, "words", items, seq->word_count, xmin, xmax);
		}
		for (size_t i = 0; i < n; i++)
			items[i] = (struct interval){ p[i].start, p[i].end, p[i].name };
		textgrid_tier(out, item, "phones", items, n, xmin, xmax);
		free(items);
		break;
	}
	case PHONE_OUT_JSON:
		fprintf(out, "{\"meta\":{");
		/* meta lines hold "key=value" words separated by blanks */
		for (size_t i = 0, any = 0; i < seq->meta_count; i++)
			for (const char *m = seq->meta[i]; *m;) {
				m += strspn(m, " \t");
				size_t len = strcspn(m, " \t");
				if (!len) break;
				char word[512], *eq;
				snprintf(word, sizeof word, "%.*s", (int)len, m);
				m += len;
				if (!(eq = strchr(word, '='))) continue;
				*eq = 0;
				if (any++) fputc(',', out);
				quoted(out, word, true);
				fputc(':', out);
				quoted(out, eq + 1, true);
			}
		fprintf(out, "},");
		if (seq->word_count) {
			fprintf(out, "\"words\":[");
			for (size_t i = 0; i < seq->word_count; i++) {
				const struct word *w = &seq->words[i];
				fprintf(out, "%s\n{\"start\":%.3f,\"end\":%.3f,\"text\":", i ? "," : "", w->start, w->end);
				quoted(out, w->text, true);
				fputc('}', out);
			}
			fprintf(out, "\n],");
		}
		fprintf(out, "\"phones\":[");
		for (size_t i = 0; i < n; i++) {
			fprintf(out, "%s\n{\"start\":%.3f,\"end\":%.3f,\"phone\":", i ? "," : "", p[i].start, p[i].end);
			quoted(out, p[i].name, true);
			if (p[i].has_score) fprintf(out, ",\"score\":%.2f", p[i].score);
			fputc('}', out);
		}
		fprintf(out, "\n]}\n");
		break;
	}
}

void phone_formats_write(FILE *out, const struct phone_seq *seq, const char *format)
{
	enum phone_out_format fmt;
	if (!phone_format_parse(format, &fmt))
		die_usage("unknown phoneme format '%s' (known: phonemes lab htk textgrid json)", format);
	phone_format_write(out, seq, fmt);
}
