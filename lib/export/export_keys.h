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

/* The Preston Blair mouths (AI E O U etc L WQ MBP FV rest, the set of
 * Papagayo, Moho and OpenToonz) by mouth.h's classes (a hold key is rest):
 * lips closed -> MBP,
 * lip on teeth -> FV, rounded -> WQ, tongue -> L, rest -> rest, consonant
 * -> etc; shape A -> AI, I -> E, U -> U, E -> E, O -> O (a shape of
 * another name keeps its own name). */
/* "MohoSwitch1", then "FRAME MOUTH" at each change of mouth; frames count
 * from 1 at fps frames per second (a key at t seconds is frame
 * round(t * fps) + 1; of keys on the same frame the last one wins). */
void keys_write_moho(FILE *out, const struct key_seq *keys, double fps);

#endif
