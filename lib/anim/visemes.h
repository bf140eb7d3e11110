/* visemes.h - phonemes to mouth-shape keys by a viseme table (paper §4.1,
 * Table 4).  The table is a data file (characters/visemes.table by default;
 * format in man/iface-formats.5):
 *
 *   shapes A I U E O
 *   a          100 0 0 0 0      weights in percent, one per shape
 *   g,k,ng     13 0 0 31 0      several phones share a row
 *   h,q        nokey            the phone makes no key
 *   -          previous 80      80% of the previous key's mouth shape
 *   a:         long a           key as 'a', then as '-' half-way through
 *   silB,sp    silence          closed, held: two hold keys (keys.h)
 */
#ifndef IFACE_VISEMES_H
#define IFACE_VISEMES_H

#include "streams/keys.h"
#include "streams/phonemes.h"

enum viseme_kind { VISEME_WEIGHTS, VISEME_NOKEY, VISEME_PREVIOUS, VISEME_LONG, VISEME_SILENCE };

struct viseme_row {
	char phone[PHONE_NAME_MAX];
	enum viseme_kind kind;
	double w[MAX_SHAPES];        /* VISEME_WEIGHTS: in [0,1] */
	double fraction;             /* VISEME_PREVIOUS: in [0,1] */
	int base;                    /* VISEME_LONG: row index of the vowel */
	long line;
};

struct viseme_table {
	char *path;
	int nshapes;
	char shapes[MAX_SHAPES][SHAPE_NAME_MAX];
	struct viseme_row *rows;
	size_t count, cap;
};

/* Read a table; path NULL reads the installed default. */
void viseme_table_read(struct viseme_table *t, const char *path);
void viseme_table_free(struct viseme_table *t);
const struct viseme_row *viseme_lookup(const struct viseme_table *t, const char *phone);

/* Where a silence's mouth closes and opens (man/iface-visemes.1 argues the
 * defaults): the mouth starts to open a lead before the first sound after a
 * silence and is closed a release after the last sound before it. */
#define VISEMES_DEFAULT_LEAD_MS 40
#define VISEMES_DEFAULT_RELEASE_MS 80
/* The minimum hold, in frames (visemes_min_frames; the measurement that
 * chose it is in doc/benchmarks.md, scripts/bench-mouth). */
#define VISEMES_DEFAULT_MIN_FRAMES 2

struct visemes_options {
	double lead, release;        /* seconds */
};

/* One key per phone at its start (rules above); for each run of silences,
 * a hold key a release after its start (at its start when no sound comes
 * before; none when no sound follows and the run is shorter than the
 * release) and one a lead before its end (none when no sound follows, or
 * when the silence is shorter than lead and release: then the one key sits
 * a lead before its end, or at its start if it is shorter than the lead);
 * a closing key "end" at the end of the last phone, a release after it if
 * that phone is a sound.  An unknown phone dies naming it and its input
 * line. */
void visemes_from_phonemes(const struct viseme_table *t, const struct phone_seq *phones,
                           const struct visemes_options *o, struct key_seq *keys);

/* The minimum hold (man/iface-visemes.1): every key moves to the nearest
 * frame of fps (at most half a frame), and two keys that are neither hold
 * keys nor the first or last key end up at least min_frames apart: of two
 * closer ones the less open is dropped (then the one of the shorter phone,
 * then the earlier).  A key on the frame of a hold, first or last key is
 * dropped (it would never be seen), and of several of those on one frame
 * one stays.  min_frames 0 leaves the keys as they are. */
void visemes_min_frames(struct key_seq *keys, double fps, int min_frames);

#endif
