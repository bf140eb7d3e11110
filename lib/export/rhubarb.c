/* rhubarb.c - Rhubarb Lip Sync's TSV, JSON and XML mouth cues from a key
 * stream (see rhubarb.h). */
#include "export/rhubarb.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "export/mouth.h"
#include "util/die.h"
#include "util/json.h"

/* Rhubarb's mouth for a key, before the fall-back to the basic mouths. */
static char rhubarb_mouth(const struct key_seq *keys, const struct key *k)
{
	static const char of_class[] = {
		[MOUTH_LIPS_CLOSED] = 'A', [MOUTH_LIP_TEETH] = 'G', [MOUTH_ROUNDED] = 'F',
		[MOUTH_TONGUE] = 'H', [MOUTH_REST] = 'X', [MOUTH_CONSONANT] = 'B',
	};
	static const char vowels[] = "AIUEO", of_vowel[] = "DBFCE";
	struct mouth_choice c = mouth_of_key(keys, k);
	if (c.mouth != MOUTH_SHAPE)
		return of_class[c.mouth];
	char v = of_vowel[strchr(vowels, keys->shapes[c.shape][0]) - vowels];
	return v == 'D' && c.weight < MOUTH_WEAK_BELOW ? 'C' : v;
}

/* Rhubarb's fall-back from an extended mouth left out to a basic one. */
static const char *in_set(char mouth, const char *extended)
{
	static const char *const names[] = { "A", "B", "C", "D", "E", "F", "G", "H", "X" };
	static const char letters[] = "ABCDEFGHX";
	if (strchr("GHX", mouth) && !strchr(extended, mouth))
		mouth = mouth == 'H' ? 'C' : 'A';
	return names[strchr(letters, mouth) - letters];
}

static const char *name_of(const struct key_seq *keys, const struct key *k, void *ctx)
{
	return in_set(rhubarb_mouth(keys, k), ctx);
}

void rhubarb_check_extended(const char *extended, const char *option)
{
	for (const char *p = extended; *p; p++)
		if (!strchr("GHX", *p))
			die_usage("%s '%s': '%c' is not an extended mouth (any of G H X, or \"\" for the basic A-F alone)",
			          option, extended, *p);
}

static void check_shapes(const struct key_seq *keys)
{
	for (int i = 0; i < keys->nshapes; i++) {
		const char *s = keys->shapes[i];
		if (strlen(s) != 1 || !strchr("AIUEO", s[0]))
			die_input(keys->source, 0,
			          "shape '%s' has no Rhubarb mouth (Rhubarb's mouths come from the vowel shapes A I U E O)", s);
	}
}

struct cue { long start_cs; const char *name; };

/* The cues, in centiseconds, ending at end_cs (see rhubarb.h). */
static struct cue *cues_cs(const struct key_seq *keys, const struct rhubarb_options *o, long end_cs, size_t *count)
{
	double rate = o->min_frames > 0 ? o->fps : 100;
	struct cue *cues = xmalloc(sizeof *cues * (keys->count + 2));
	size_t m = 0;
	if (end_cs <= 0) {               /* nothing to show: Rhubarb's one empty cue */
		cues[m++] = (struct cue){ 0, in_set('X', o->extended) };
		*count = m;
		return cues;
	}
	long end_tick = (long)ceil(end_cs / 100.0 * rate - 1e-9);
	size_t n;
	struct mouth_switch *sw = mouth_track(keys, rate, end_tick, in_set('X', o->extended), name_of, (void *)o->extended, &n);
	long last_start = 0;
	for (size_t i = 0; i < n; i++) {
		long start = sw[i].tick, end = i + 1 < n ? sw[i + 1].tick : end_tick;
		if (m && o->min_frames > 0 && start < last_start + o->min_frames)
			start = last_start + o->min_frames;
		if (m && start >= end)
			continue;                  /* pushed past its end: dropped */
		if (m && !strcmp(cues[m - 1].name, sw[i].name))
			continue;
		long start_cs = lround(start * 100.0 / rate);
		if (m && start_cs >= end_cs)
			break;
		cues[m++] = (struct cue){ start_cs, sw[i].name };
		last_start = start;
	}
	free(sw);
	*count = m;
	return cues;
}

static long end_of(double duration)
{
	long end_cs = (long)floor(duration * 100 + 1e-6);
	return end_cs < 0 ? 0 : end_cs;
}

struct rhubarb_cue *rhubarb_cues(const struct key_seq *keys, const struct rhubarb_options *o, size_t *n)
{
	check_shapes(keys);
	struct cue *c = cues_cs(keys, o, end_of(o->duration), n);
	struct rhubarb_cue *out = xmalloc(sizeof *out * *n);
	for (size_t i = 0; i < *n; i++)
		out[i] = (struct rhubarb_cue){ c[i].start_cs / 100.0, c[i].name };
	free(c);
	return out;
}

static void xml_text(FILE *out, const char *s)
{
	for (; *s; s++)
		switch (*s) {
		case '&': fputs("&amp;", out); break;
		case '<': fputs("&lt;", out); break;
		case '>': fputs("&gt;", out); break;
		case '"': fputs("&quot;", out); break;
		case '\'': fputs("&apos;", out); break;
		default: fputc(*s, out);
		}
}

void rhubarb_write(FILE *out, const struct key_seq *keys, const struct rhubarb_options *o, const char *format)
{
	check_shapes(keys);
	long end_cs = end_of(o->duration);
	size_t n;
	struct cue *c = cues_cs(keys, o, end_cs, &n);
	const char *sound = o->sound_file ? o->sound_file : "";
	if (!strcmp(format, "tsv")) {
		for (size_t i = 0; i < n; i++)
			fprintf(out, "%.2f\t%s\n", c[i].start_cs / 100.0, c[i].name);
		fprintf(out, "%.2f\t%s\n", end_cs / 100.0, in_set('X', o->extended));
	} else if (!strcmp(format, "json")) {
		fputs("{\n  \"metadata\": {\n    \"soundFile\": ", out);
		json_string(out, sound);
		fprintf(out, ",\n    \"duration\": %.2f\n  },\n  \"mouthCues\": [\n", end_cs / 100.0);
		for (size_t i = 0; i < n; i++)
			fprintf(out, "%s    { \"start\": %.2f, \"end\": %.2f, \"value\": \"%s\" }", i ? ",\n" : "",
			        c[i].start_cs / 100.0, (i + 1 < n ? c[i + 1].start_cs : end_cs) / 100.0, c[i].name);
		fputs("\n  ]\n}\n", out);
	} else {
		fputs("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<rhubarbResult>\n  <metadata>\n    <soundFile>", out);
		xml_text(out, sound);
		fprintf(out, "</soundFile>\n    <duration>%.2f</duration>\n  </metadata>\n  <mouthCues>\n", end_cs / 100.0);
		for (size_t i = 0; i < n; i++)
			fprintf(out, "    <mouthCue start=\"%.2f\" end=\"%.2f\">%s</mouthCue>\n",
			        c[i].start_cs / 100.0, (i + 1 < n ? c[i + 1].start_cs : end_cs) / 100.0, c[i].name);
		fputs("  </mouthCues>\n</rhubarbResult>\n", out);
	}
	free(c);
}
