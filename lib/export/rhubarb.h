/* rhubarb.h - key streams as the files Rhubarb Lip Sync writes (TSV, JSON,
 * XML: its mouth cues), so that Rhubarb's integrations (Blender, Godot,
 * Unity, After Effects, Spine, Moho scripts) read iFACe's lip sync as they
 * read Rhubarb's own.
 *
 * Rhubarb's mouths: the basic A (lips closed: m b p), B (teeth together:
 * most consonants, "ee"), C (open: "e"), D (wide open: "a"), E (rounded:
 * "o"), F (puckered: "u", w), and the extended G (f v), H (l, tongue up)
 * and X (idle, pauses).  A mouth that the chosen extended set leaves out
 * falls back to its basic mouth as in Rhubarb: G -> A, H -> C, X -> A.
 * From mouth.h's classes (a hold key is rest): lips closed -> A, lip on teeth -> G, rounded ->
 * F, tongue -> H, rest -> X, consonant -> B; shape A -> D (C when its weight
 * is below MOUTH_WEAK_BELOW: a mouth half open), I -> B, U -> F, E -> C,
 * O -> E.  Other shapes have no Rhubarb mouth (an error).
 *
 * Cues: a key at t seconds starts its mouth at t rounded to 0.01 s
 * (Rhubarb's centiseconds), of keys on one centisecond the last wins, equal
 * mouths in a row are one cue, the first cue starts at 0.00 (X until the
 * first key), and the last ends at the duration (the audio's or the last
 * key's, truncated to 0.01 s as Rhubarb does).  With min_frames > 0 cues
 * start on frames of fps instead (round(t * fps)) and last at least
 * min_frames frames: a shorter cue pushes the start of the next one later,
 * and a cue left with no time is dropped; only the last cue, which ends
 * with the recording, may be shorter.
 */
#ifndef IFACE_RHUBARB_H
#define IFACE_RHUBARB_H

#include <stdio.h>

#include "streams/keys.h"

struct rhubarb_options {
	const char *extended;      /* extended mouths to use: any of "GHX" */
	int min_frames;            /* 0: cues on centiseconds, no minimum */
	double fps;                /* frames of min_frames */
	double duration;           /* seconds */
	const char *sound_file;    /* metadata.soundFile (absolute), or NULL */
};

#define RHUBARB_EXTENDED_DEFAULT "GHX"   /* Rhubarb's own default */

/* Dies (exit 2) with a message naming option when extended has a letter
 * other than G, H, X. */
void rhubarb_check_extended(const char *extended, const char *option);

/* The cues themselves (for formats that switch drawings by Rhubarb's
 * mouths, such as Spine's): start in seconds, the mouth's letter. */
struct rhubarb_cue { double start; const char *name; };
struct rhubarb_cue *rhubarb_cues(const struct key_seq *keys, const struct rhubarb_options *o, size_t *n);

/* format: "tsv" (one "START<TAB>MOUTH" line per cue, then the end with the
 * closed mouth), "json" or "xml" (metadata soundFile and duration, and
 * mouthCues with start, end and value), byte for byte as Rhubarb writes
 * them.  Dies if a key's shape has no Rhubarb mouth. */
void rhubarb_write(FILE *out, const struct key_seq *keys, const struct rhubarb_options *o, const char *format);

#endif
