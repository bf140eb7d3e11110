/* mouth.h - which drawn mouth a key shows, for the exports that switch
 * between drawings instead of blending shapes (Moho switch data, Rhubarb
 * cues, Spine attachments).  One classification of a key, by the first rule
 * that applies; each format names the classes in its own mouth set
 * (man/iface-export.1 has the tables):
 *
 *   a hold key (a silence held closed, iface-formats(5)) -> MOUTH_REST
 *   phone m my b by p py           -> MOUTH_LIPS_CLOSED  (lips pressed)
 *   phone f v                      -> MOUTH_LIP_TEETH
 *   phone w                        -> MOUTH_ROUNDED      (w's rounded lips)
 *   phone r ry                     -> MOUTH_TONGUE       (tongue behind the teeth)
 *   every weight below MOUTH_REST_BELOW        -> MOUTH_REST (silences, N, pauses)
 *   a consonant (phone not starting with a vowel letter or "-") whose
 *   largest weight is below MOUTH_WEAK_BELOW   -> MOUTH_CONSONANT
 *   otherwise                      -> MOUTH_SHAPE, the shape of the largest
 *                                     weight (choice.shape, choice.weight)
 */
#ifndef IFACE_MOUTH_H
#define IFACE_MOUTH_H

#include "streams/keys.h"

#define MOUTH_REST_BELOW 0.15
#define MOUTH_WEAK_BELOW 0.5

enum mouth {
	MOUTH_LIPS_CLOSED,
	MOUTH_LIP_TEETH,
	MOUTH_ROUNDED,
	MOUTH_TONGUE,
	MOUTH_REST,
	MOUTH_CONSONANT,
	MOUTH_SHAPE,
};

struct mouth_choice {
	enum mouth mouth;
	int shape;          /* MOUTH_SHAPE: index of the largest weight */
	double weight;      /* MOUTH_SHAPE: that weight */
};

struct mouth_choice mouth_of_key(const struct key_seq *keys, const struct key *k);

/* A mouth that holds from one time on: what the switching formats write. */
struct mouth_switch {
	long tick;          /* start, in ticks of the caller's rate */
	const char *name;
};

/* The switch track of keys in one mouth set: a key at t seconds starts at
 * tick round(t * rate); of keys on one tick the last one wins; a mouth the
 * same as the one before is no change; the track starts at tick 0 with
 * rest_name when the first key is later; keys at or after end_tick (when
 * end_tick > 0) are cut off.  name_of gives the mouth's name in the set
 * (ctx is passed through).  Returns the switches (xmalloc'd), their count
 * in *n. */
typedef const char *mouth_name_fn(const struct key_seq *keys, const struct key *k, void *ctx);
struct mouth_switch *mouth_track(const struct key_seq *keys, double rate, long end_tick,
                                 const char *rest_name, mouth_name_fn *name_of, void *ctx, size_t *n);

#endif
