/* keys.c - reading, writing and interpolating key streams (see keys.h). */
#include "streams/keys.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "streams/fields.h"
#include "streams/meta.h"
#include "util/die.h"
#include "util/textin.h"

void keys_init(struct key_seq *seq, int nshapes, char shapes[][SHAPE_NAME_MAX])
{
	memset(seq, 0, sizeof *seq);
	seq->nshapes = nshapes;
	for (int i = 0; i < nshapes; i++)
		memcpy(seq->shapes[i], shapes[i], SHAPE_NAME_MAX);
}

struct key *keys_add(struct key_seq *seq, double time, const double *w, const char *phone)
{
	GROW(seq->keys, seq->cap, seq->count + 1);
	struct key *k = &seq->keys[seq->count++];
	memset(k, 0, sizeof *k);
	k->time = time;
	memcpy(k->w, w, sizeof(double) * (size_t)seq->nshapes);
	snprintf(k->phone, sizeof k->phone, "%s", phone);
	return k;
}

void keys_add_meta(struct key_seq *seq, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	meta_vadd(&seq->meta, &seq->meta_count, &seq->meta_cap, fmt, ap);
	va_end(ap);
}

void keys_copy_meta(struct key_seq *to, char **meta, size_t count)
{
	for (size_t i = 0; i < count; i++)
		keys_add_meta(to, "%s", meta[i]);
}

void keys_free(struct key_seq *seq)
{
	meta_free(seq->meta, seq->meta_count);
	free(seq->keys);
	free(seq->source);
	memset(seq, 0, sizeof *seq);
}

static void read_shapes(struct key_seq *seq, struct textin *in, char *line)
{
	char *f[MAX_SHAPES + 3];
	int n = split_fields(line + 1, f, MAX_SHAPES + 1);
	if (n < 1 || strcmp(f[0], "shapes"))
		die_input(in->name, in->line, "expected '# shapes NAME...' after the header");
	if (n < 2)
		die_input(in->name, in->line, "'# shapes' names no shape");
	if (n > MAX_SHAPES + 1)
		die_input(in->name, in->line, "more than %d shapes", MAX_SHAPES);
	seq->nshapes = n - 1;
	for (int i = 0; i < seq->nshapes; i++) {
		if (strlen(f[i + 1]) >= SHAPE_NAME_MAX)
			die_input(in->name, in->line, "shape name '%s' is too long", f[i + 1]);
		stream_check_text(in->name, in->line, "the shape name", f[i + 1]);
		for (int j = 0; j < i; j++)
			if (!strcmp(seq->shapes[j], f[i + 1]))
				die_input(in->name, in->line, "shape '%s' is named twice", f[i + 1]);
		strcpy(seq->shapes[i], f[i + 1]);
	}
}

void keys_read(struct key_seq *seq, const char *path)
{
	struct textin in;
	textin_open(&in, path);
	memset(seq, 0, sizeof *seq);
	seq->source = xstrdup(in.name);
	enum { WANT_HEADER, WANT_SHAPES, BODY } state = WANT_HEADER;
	char *line;
	while ((line = textin_next(&in))) {
		if (state == WANT_HEADER) {
			if (is_blank(line))
				continue;
			char *t = line[0] == '#' ? trim(line + 1) : line;
			if (line[0] != '#' || strncmp(t, "iface-keys", 10))
				die_input(in.name, in.line, "not a key stream: the first line must be '# iface-keys 1'");
			if (strcmp(t, "iface-keys 1"))
				die_input(in.name, in.line, "unsupported stream version '%s' (this program reads iface-keys 1)", t);
			state = WANT_SHAPES;
			continue;
		}
		if (state == WANT_SHAPES) {
			if (is_blank(line))
				continue;
			if (line[0] != '#')
				die_input(in.name, in.line, "expected '# shapes NAME...' after the header");
			read_shapes(seq, &in, line);
			state = BODY;
			continue;
		}
		if (line[0] == '#') {
			if (is_meta_comment(line)) {
				stream_check_text(in.name, in.line, "the provenance line", line);
				keys_add_meta(seq, "%s", trim(line + 1));
			}
			continue;
		}
		if (is_blank(line))
			continue;
		char *f[MAX_SHAPES + 4];
		int want = seq->nshapes + 2;
		int n = split_fields(line, f, want + 1);
		bool hold = n == want + 1 && !strcmp(f[want], KEYS_HOLD_WORD);
		if (n == want + 1 && !hold)
			die_input(in.name, in.line, "after the phone, only the word '%s' may follow, not '%.20s'", KEYS_HOLD_WORD, f[want]);
		if (n != want && !hold)
			die_input(in.name, in.line, "expected %d fields (time, %d weights, phone) and an optional '%s', got %s%d",
			          want, seq->nshapes, KEYS_HOLD_WORD, n > want + 1 ? "more than " : "", n > want + 1 ? want + 1 : n);
		double t, w[MAX_SHAPES];
		if (!parse_double(f[0], &t))
			die_input(in.name, in.line, "time '%s' is not a number", f[0]);
		if (t < 0)
			die_input(in.name, in.line, "negative time %s", f[0]);
		stream_check_time(in.name, in.line, "time", t);
		if (seq->count && t < seq->keys[seq->count - 1].time)
			die_input(in.name, in.line, "time %s is before the previous key's %.3f (times must not decrease)",
			          f[0], seq->keys[seq->count - 1].time);
		for (int i = 0; i < seq->nshapes; i++) {
			if (!parse_double(f[i + 1], &w[i]))
				die_input(in.name, in.line, "weight of %s '%s' is not a number", seq->shapes[i], f[i + 1]);
			if (w[i] < 0 || w[i] > 1)
				die_input(in.name, in.line, "weight of %s %s is outside [0,1]", seq->shapes[i], f[i + 1]);
		}
		if (strlen(f[want - 1]) >= PHONE_NAME_MAX)
			die_input(in.name, in.line, "phone name '%.20s...' is too long", f[want - 1]);
		stream_check_text(in.name, in.line, "the phone name", f[want - 1]);
		struct key *k = keys_add(seq, t, w, f[want - 1]);
		k->line = in.line;
		k->hold = hold;
	}
	if (state == WANT_HEADER)
		die_input(in.name, 0, "empty input: not a key stream");
	if (state == WANT_SHAPES)
		die_input(in.name, in.line, "the stream ends before its '# shapes' line");
	if (!seq->count)
		die_input(in.name, in.line, "key stream has no keys");
	textin_close(&in);
}

void keys_write(FILE *out, const struct key_seq *seq)
{
	fputs("# iface-keys 1\n# shapes", out);
	for (int i = 0; i < seq->nshapes; i++)
		fprintf(out, " %s", seq->shapes[i]);
	fputc('\n', out);
	for (size_t i = 0; i < seq->meta_count; i++)
		fprintf(out, "# %s\n", seq->meta[i]);
	for (size_t k = 0; k < seq->count; k++) {
		const struct key *key = &seq->keys[k];
		fprintf(out, "%.3f", key->time);
		for (int i = 0; i < seq->nshapes; i++) {
			double w = key->w[i];
			fprintf(out, " %.3f", w < 0.0005 ? 0.0 : w);   /* never "-0.000" */
		}
		fprintf(out, " %s%s\n", key->phone, key->hold ? " " KEYS_HOLD_WORD : "");
	}
}

void keys_at(const struct key_seq *seq, double t, double *w)
{
	size_t n = seq->count;
	if (!n) {
		memset(w, 0, sizeof(double) * (size_t)seq->nshapes);
		return;
	}
	if (t <= seq->keys[0].time || n == 1) {
		memcpy(w, seq->keys[0].w, sizeof(double) * (size_t)seq->nshapes);
		return;
	}
	if (t >= seq->keys[n - 1].time) {
		memcpy(w, seq->keys[n - 1].w, sizeof(double) * (size_t)seq->nshapes);
		return;
	}
	/* binary search for the last key with time <= t */
	size_t lo = 0, hi = n - 1;
	while (hi - lo > 1) {
		size_t mid = (lo + hi) / 2;
		if (seq->keys[mid].time <= t)
			lo = mid;
		else
			hi = mid;
	}
	const struct key *a = &seq->keys[lo], *b = &seq->keys[hi];
	double span = b->time - a->time;
	double u = span > 0 ? (t - a->time) / span : 1.0;
	for (int i = 0; i < seq->nshapes; i++)
		w[i] = a->w[i] + u * (b->w[i] - a->w[i]);
}

int keys_shape_index(const struct key_seq *seq, const char *name)
{
	for (int i = 0; i < seq->nshapes; i++)
		if (!strcmp(seq->shapes[i], name))
			return i;
	return -1;
}
