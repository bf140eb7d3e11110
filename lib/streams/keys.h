/* keys.h - the key stream "# iface-keys 1" (iface-visemes and iface-stylize
 * write it; iface-stylize, iface-render and iface-plot read it), documented
 * in man/iface-formats.5.
 *
 *   # iface-keys 1
 *   # shapes A I U E O
 *   # cut=10 power=30 decay=30        (optional provenance lines)
 *   0.000 0.000 0.000 0.000 0.000 0.000 silB
 *
 * One key per line: time in seconds, one weight in [0,1] per shape, the
 * phone the key came from, and the word "hold" on the keys that hold a
 * silence closed (iface-visemes writes one where the mouth has closed after
 * the last sound, one where it starts to open before the next; iface-stylize
 * leaves them as they are).  Times never decrease.  Between keys, weights are
 * interpolated linearly (keys_at): a reader that ignores "hold" still shows
 * the held mouth.
 */
#ifndef IFACE_KEYS_H
#define IFACE_KEYS_H

#include <stdbool.h>
#include <stdio.h>

#include "streams/phonemes.h"
#include "streams/shapes.h"

struct key {
	double time;
	double w[MAX_SHAPES];
	char phone[PHONE_NAME_MAX];
	bool hold;              /* a key that holds a silence closed ("hold") */
	long line;              /* input line (0: made up) */
};

/* The word after the phone that marks a hold key. */
#define KEYS_HOLD_WORD "hold"

struct key_seq {
	int nshapes;
	char shapes[MAX_SHAPES][SHAPE_NAME_MAX];
	struct key *keys;
	size_t count, cap;
	char **meta;
	size_t meta_count, meta_cap;
	char *source;
};

void keys_init(struct key_seq *seq, int nshapes, char shapes[][SHAPE_NAME_MAX]);
struct key *keys_add(struct key_seq *seq, double time, const double *w, const char *phone);
void keys_add_meta(struct key_seq *seq, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void keys_copy_meta(struct key_seq *to, char **meta, size_t count);
void keys_free(struct key_seq *seq);

/* Read a key stream; dies with file:line on anything malformed. */
void keys_read(struct key_seq *seq, const char *path);
void keys_write(FILE *out, const struct key_seq *seq);

/* The weights at time t: linear interpolation between the keys around t,
 * the first key's weights before it and the last key's after it. */
void keys_at(const struct key_seq *seq, double t, double *w);
/* Index of the shape called name, or -1. */
int keys_shape_index(const struct key_seq *seq, const char *name);

#endif
