/* visemes.c - viseme tables and the phoneme-to-key conversion (visemes.h). */
#include "anim/visemes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/datadir.h"
#include "util/die.h"
#include "util/textin.h"

#define DEFAULT_TABLE "characters/visemes.table"

static struct viseme_row *new_row(struct viseme_table *t, struct textin *in, const char *phone)
{
	if (strlen(phone) >= PHONE_NAME_MAX || !*phone)
		die_input(in->name, in->line, "bad phone name '%s'", phone);
	if (viseme_lookup(t, phone))
		die_input(in->name, in->line, "phone '%s' has two rows (first on line %ld)", phone, viseme_lookup(t, phone)->line);
	GROW(t->rows, t->cap, t->count + 1);
	struct viseme_row *r = &t->rows[t->count++];
	memset(r, 0, sizeof *r);
	strcpy(r->phone, phone);
	r->line = in->line;
	return r;
}

static void parse_row(struct viseme_table *t, struct textin *in, char **f, int n, struct viseme_row *r)
{
	if (n == 2 && !strcmp(f[1], "nokey")) {
		r->kind = VISEME_NOKEY;
		return;
	}
	if (n == 2 && !strcmp(f[1], "silence")) {
		r->kind = VISEME_SILENCE;     /* closed: every weight 0 */
		return;
	}
	double v;
	if (n == 3 && !strcmp(f[1], "previous")) {
		if (!parse_double(f[2], &v) || v < 0 || v > 100)
			die_input(in->name, in->line, "'previous' needs a percentage in [0,100], got '%s'", f[2]);
		r->kind = VISEME_PREVIOUS;
		r->fraction = v / 100;
		return;
	}
	if (n == 3 && !strcmp(f[1], "long")) {
		const struct viseme_row *base = viseme_lookup(t, f[2]);
		if (!base || base->kind != VISEME_WEIGHTS)
			die_input(in->name, in->line, "'long %s': '%s' needs a row of weights above this line", f[2], f[2]);
		r->kind = VISEME_LONG;
		r->base = (int)(base - t->rows);
		return;
	}
	if (n != t->nshapes + 1)
		die_input(in->name, in->line, "expected %d weights (one per shape), 'nokey', 'silence', 'previous PCT' or 'long PHONE'", t->nshapes);
	r->kind = VISEME_WEIGHTS;
	for (int i = 0; i < t->nshapes; i++) {
		if (!parse_double(f[i + 1], &v) || v < 0 || v > 100)
			die_input(in->name, in->line, "weight '%s' is not a percentage in [0,100]", f[i + 1]);
		r->w[i] = v / 100;
	}
}

void viseme_table_read(struct viseme_table *t, const char *path)
{
	memset(t, 0, sizeof *t);
	char *found = path ? xstrdup(path) : data_path_or_die(DEFAULT_TABLE);
	struct textin in;
	textin_open(&in, found);
	t->path = found;
	char *line, *f[MAX_SHAPES + 3];
	while ((line = textin_next(&in))) {
		char *hash = strchr(line, '#');
		if (hash)
			*hash = '\0';
		int n = split_fields(line, f, MAX_SHAPES + 2);
		if (n <= 0)
			continue;
		if (!t->nshapes) {
			if (strcmp(f[0], "shapes") || n < 2)
				die_input(in.name, in.line, "a viseme table starts with 'shapes NAME...'");
			if (n > MAX_SHAPES + 1)
				die_input(in.name, in.line, "more than %d shapes", MAX_SHAPES);
			t->nshapes = n - 1;
			for (int i = 0; i < t->nshapes; i++) {
				if (strlen(f[i + 1]) >= SHAPE_NAME_MAX)
					die_input(in.name, in.line, "shape name '%s' is too long", f[i + 1]);
				strcpy(t->shapes[i], f[i + 1]);
			}
			continue;
		}
		if (n > MAX_SHAPES + 1)
			die_input(in.name, in.line, "too many fields");
		/* the first field lists the phones of the row, separated by commas */
		char *save, *phone = strtok_r(f[0], ",", &save);
		if (!phone)
			die_input(in.name, in.line, "a row names no phone");
		for (; phone; phone = strtok_r(NULL, ",", &save))
			parse_row(t, &in, f, n, new_row(t, &in, phone));
	}
	if (!t->nshapes)
		die_input(in.name, 0, "empty viseme table");
	if (!t->count)
		die_input(in.name, 0, "viseme table has no rows");
	textin_close(&in);
}

void viseme_table_free(struct viseme_table *t)
{
	free(t->rows);
	free(t->path);
	memset(t, 0, sizeof *t);
}

const struct viseme_row *viseme_lookup(const struct viseme_table *t, const char *phone)
{
	for (size_t i = 0; i < t->count; i++)
		if (!strcmp(t->rows[i].phone, phone))
			return &t->rows[i];
	return NULL;
}

/* The '-' rule: a fraction of the previous key's shape. */
static void key_previous(struct key_seq *keys, double time, double fraction, const char *phone)
{
	double w[MAX_SHAPES] = { 0 };
	if (keys->count)
		for (int i = 0; i < keys->nshapes; i++)
			w[i] = fraction * keys->keys[keys->count - 1].w[i];
	keys_add(keys, time, w, phone);
}

static bool is_silence(const struct viseme_table *t, const struct phone *ph)
{
	const struct viseme_row *r = viseme_lookup(t, ph->name);
	return r && r->kind == VISEME_SILENCE;
}

/* The hold keys of the silence phones[first..last] (a run of silences):
 * closed a release after the sound before it, opening a lead before the
 * sound after it; a silence too short for both keeps the lead whole. */
static void hold_silence(const struct phone_seq *phones, size_t first, size_t last,
                         const struct visemes_options *o, struct key_seq *keys)
{
	double zero[MAX_SHAPES] = { 0 };
	double t0 = phones->phones[first].start, t1 = phones->phones[last].end;
	bool sound_before = first > 0, sound_after = last + 1 < phones->count;
	double opens = sound_after ? fmax(t0, t1 - o->lead) : t1;
	double closed = sound_before ? fmin(t0 + o->release, opens) : t0;
	if (sound_after || closed < t1)      /* else the closing key "end" is there */
		keys_add(keys, closed, zero, phones->phones[first].name)->hold = true;
	if (sound_after && opens > closed)
		keys_add(keys, opens, zero, phones->phones[last].name)->hold = true;
}

void visemes_from_phonemes(const struct viseme_table *t, const struct phone_seq *phones,
                           const struct visemes_options *o, struct key_seq *keys)
{
	keys_init(keys, t->nshapes, (char (*)[SHAPE_NAME_MAX])t->shapes);
	const struct viseme_row *dash = viseme_lookup(t, "-");
	double long_fraction = dash && dash->kind == VISEME_PREVIOUS ? dash->fraction : 0.8;
	double zero[MAX_SHAPES] = { 0 };
	const struct phone *first = &phones->phones[0];
	if (first->start > 0 && !is_silence(t, first))
		/* the time before the first phone is a pause, as between labels */
		keys_add(keys, fmax(0, first->start - o->lead), zero, "sp")->hold = true;
	for (size_t p = 0; p < phones->count; p++) {
		const struct phone *ph = &phones->phones[p];
		const struct viseme_row *r = viseme_lookup(t, ph->name);
		if (!r)
			die_input(phones->source, ph->line, "unknown phone '%s' (not in the viseme table %s)", ph->name, t->path);
		switch (r->kind) {
		case VISEME_NOKEY:
			break;
		case VISEME_SILENCE: {
			size_t last = p;
			while (last + 1 < phones->count && is_silence(t, &phones->phones[last + 1]))
				last++;
			hold_silence(phones, p, last, o, keys);
			p = last;
			break;
		}
		case VISEME_WEIGHTS:
			keys_add(keys, ph->start, r->w, ph->name);
			break;
		case VISEME_PREVIOUS:
			key_previous(keys, ph->start, r->fraction, ph->name);
			break;
		case VISEME_LONG:
			keys_add(keys, ph->start, t->rows[r->base].w, ph->name);
			key_previous(keys, 0.5 * (ph->start + ph->end), long_fraction, "-");
			break;
		}
	}
	/* the closing key: at the end of a closing silence, else a release
	 * after the last sound */
	const struct phone *end = &phones->phones[phones->count - 1];
	keys_add(keys, end->end + (is_silence(t, end) ? 0 : o->release), zero, "end");
}
