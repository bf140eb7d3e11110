/* spine.h - a key stream as an animation of a Spine skeleton (Esoteric
 * Software's JSON skeleton format, 4.x), added to the skeleton's own JSON so
 * that Spine's editor imports it ("Import Data") and every Spine runtime
 * plays it.
 *
 * The mouth slot (the option, else the first slot whose name contains
 * "mouth", as Rhubarb for Spine guesses) switches attachments by Rhubarb's
 * mouths (rhubarb.h's cues): its attachments, in any skin, must be named
 * for them the way Rhubarb for Spine expects, PREFIX + letter + SUFFIX in
 * one case for A-F (mouth_a ... mouth_f, or A-Lips ...), and the extended
 * G, H, X are used where the slot has them.  The last key, at the duration,
 * closes the mouth, so that the animation lasts as long as the sound.
 * A key stream shape whose weight a slot shows (--param SHAPE=SLOT, or a
 * slot named after the shape: overlays faded in by weight) gets that
 * slot's alpha timeline, the samples of curve.h (linear; jumps
 * SPINE_JUMP wide).
 * The skeleton is written back whole, its members in their order and its
 * numbers exactly; an animation of the same name is replaced.
 */
#ifndef IFACE_SPINE_H
#define IFACE_SPINE_H

#include <stdio.h>

#include "export/params.h"
#include "streams/keys.h"

#define SPINE_JUMP 0.001
#define SPINE_ANIMATION "lipsync"

struct spine_options {
	const char *skeleton;          /* path of the skeleton's JSON */
	const char *slot;              /* the mouth slot, NULL: guess */
	const char *animation;         /* its name, NULL: SPINE_ANIMATION */
	const char *extended;          /* extended mouths allowed, NULL: all the slot has */
	int min_frames;                /* as rhubarb_options */
	double fps;
	const struct param_map *params;
	double duration;
};

/* Dies (exit 2) on a skeleton that is not Spine 4 JSON, no mouth slot, a
 * mouth slot without Rhubarb's attachments, a --param slot that the
 * skeleton lacks. */
void spine_write(FILE *out, const struct key_seq *keys, const struct spine_options *o);

#endif
