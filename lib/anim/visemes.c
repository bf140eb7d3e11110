/* visemes.c - viseme tables, the phoneme-to-key conversion with its held
 * silences, and the minimum hold on frames (visemes.h). */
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
		int n = split_fields_uncommented(line, f, MAX_SHAPES + 2);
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

/* The mouth opening of a key: what a viewer sees of it. */
static double opening(const struct key_seq *keys, size_t k)
{
	double sum = 0;
	for (int i = 0; i < keys->nshapes; i++)
		sum += keys->keys[k].w[i];
	return sum;
}

/* Of two keys too close together, the one to drop: the less open one (the
 * vowels are what a viewer reads), else the one whose phone was shorter,
 * else the earlier. */
static size_t weaker(const struct key_seq *keys, const double *span, size_t a, size_t b)
{
	double oa = opening(keys, a), ob = opening(keys, b);
	if (fabs(oa - ob) > 1e-9)
		return oa < ob ? a : b;
	if (fabs(span[a] - span[b]) > 1e-9)
		return span[a] < span[b] ? a : b;
	return a;
}

void visemes_min_frames(struct key_seq *keys, double fps, int min_frames)
{
	size_t K = keys->count;
	if (min_frames <= 0 || K == 0)
		return;
	long *frame = xmalloc(sizeof(long) * K);
	double *span = xmalloc(sizeof(double) * K);
	bool *drop = xmalloc(sizeof(bool) * K), *fixed = xmalloc(sizeof(bool) * K);
	size_t *kept = xmalloc(sizeof(size_t) * K), nkept = 0;
	for (size_t k = 0; k < K; k++) {
		frame[k] = lround(keys->keys[k].time * fps);
		span[k] = k + 1 < K ? keys->keys[k + 1].time - keys->keys[k].time : 0;
		drop[k] = false;
		/* the first and last keys and the holds are the silences' ramps:
		 * never dropped, and no shape of their own to show for long */
		fixed[k] = keys->keys[k].hold || k == 0 || k + 1 == K;
	}
	/* the keys of one frame: with a fixed key among them, the others would
	 * never be seen; of the fixed keys the first and the last stay (a
	 * silence's closing and opening keys, written apart below) */
	for (size_t g = 0, e; g < K; g = e) {
		size_t first = K, last = K;
		for (e = g; e < K && frame[e] == frame[g]; e++)
			if (fixed[e]) {
				if (first == K)
					first = e;
				last = e;
			}
		if (first < K)
			for (size_t j = g; j < e; j++)
				drop[j] = j != first && j != last;
	}
	/* the other keys at least min_frames apart, the weaker of two dropped */
	for (size_t k = 0; k < K; k++) {
		if (fixed[k] || drop[k])
			continue;
		while (nkept && frame[k] - frame[kept[nkept - 1]] < min_frames) {
			size_t loser = weaker(keys, span, kept[nkept - 1], k);
			drop[loser] = true;
			if (loser == k)
				break;
			nkept--;
		}
		if (!drop[k])
			kept[nkept++] = k;
	}
	size_t out = 0;
	for (size_t k = 0; k < K; k++)
		if (!drop[k]) {
			keys->keys[out] = keys->keys[k];
			keys->keys[out++].time = frame[k] / fps;
		}
	keys->count = out;
	/* Streams print times to the millisecond: a hold key where the mouth
	 * starts to open is written on or after its frame, one where it has
	 * closed on or before it, so that the frame itself is closed; a single
	 * hold key between two sounds becomes two, one on either side. */
	for (size_t k = 0; k < keys->count; k++) {
		struct key *key = &keys->keys[k];
		if (!key->hold)
			continue;
		/* the last key is the closing one: nothing opens before it */
		bool opens = k + 2 < keys->count && !keys->keys[k + 1].hold;
		bool closes = k > 0 && !keys->keys[k - 1].hold;
		double before = floor(key->time * 1000 + 1e-6) / 1000, after = ceil(key->time * 1000 - 1e-6) / 1000;
		if (opens && closes && after > before) {
			struct key copy = *key;
			copy.time = after;
			keys_add(keys, 0, copy.w, copy.phone);          /* room for it */
			memmove(&keys->keys[k + 2], &keys->keys[k + 1], sizeof *keys->keys * (keys->count - k - 2));
			keys->keys[k + 1] = copy;
			keys->keys[k].time = before;
			k++;
		} else if (opens != closes)
			key->time = opens ? after : before;
	}
	free(frame);
	free(span);
	free(drop);
	free(fixed);
	free(kept);
}
