/* export_keys.h - key streams (iface-keys 1) as text formats that animation
 * tools import: JSON, and Moho/OpenToonz/Papagayo switch data ("MohoSwitch1").
 * The schemas and the mouth-shape mapping are documented in
 * man/iface-export.1.
 */
#ifndef IFACE_EXPORT_KEYS_H
#define IFACE_EXPORT_KEYS_H

#include <stdio.h>

#include "streams/keys.h"

/* JSON: {"format":"iface-keys","version":1,"shapes":[...],"meta":[...],
 * "duration":D,"keys":[{"time":T,"phone":P,"weights":{"A":w,...}},...]};
 * a hold key (a silence held closed) has "hold":true after its weights. */
void keys_write_json(FILE *out, const struct key_seq *keys, double duration);

/* The Preston Blair mouth (AI E O U etc L WQ MBP FV rest, the set of
 * Papagayo, Moho and OpenToonz) shown for key k, first rule that applies:
 *   a hold key (a silence held closed) -> rest;
 *   phone m my b by p py -> MBP,  f v -> FV,  w -> WQ,  r ry -> L;
 *   every weight below MOHO_REST_BELOW (a closed mouth) -> rest;
 *   a consonant (phone not starting with a vowel letter or "-") whose
 *   largest weight is below MOHO_ETC_BELOW -> etc;
 *   otherwise the shape of the largest weight: A -> AI, I -> E, U -> U,
 *   E -> E, O -> O (a shape of another name keeps its own name). */
#define MOHO_REST_BELOW 0.15
#define MOHO_ETC_BELOW 0.5
const char *moho_mouth(const struct key_seq *keys, const struct key *k);

/* "MohoSwitch1", then "FRAME MOUTH" at each change of mouth; frames count
 * from 1 at fps frames per second (a key at t seconds is frame
 * round(t * fps) + 1; of keys on the same frame the last one wins). */
void keys_write_moho(FILE *out, const struct key_seq *keys, double fps);

#endif
