/* export.h - iface-export's work: read a phoneme stream or a key stream
 * (told apart by the header), and write it in a format another tool reads.
 * The formats and their writers:
 *
 *   from keys      json (export_keys.h), moho (export_keys.h),
 *                  rhubarb-tsv rhubarb-json rhubarb-xml (rhubarb.h),
 *                  motion3 (motion3.h, Live2D Cubism), spine (spine.h,
 *                  needs a skeleton), aftereffects (aekeys.h),
 *                  vmd (vmd.h), glb (glb.h, needs a character)
 *   from phonemes  textgrid, json, htk, lab, phonemes (phone_formats.h)
 *
 * Everything is built in memory and written at the end (output.h), so a
 * failure never leaves a partial file.
 */
#ifndef IFACE_EXPORT_H
#define IFACE_EXPORT_H

#include <stdbool.h>

#include "export/params.h"

struct export_options {
	const char *format;      /* one of the names above */
	const char *input;       /* path, "-" for standard input */
	const char *output;      /* path, "-" for standard output */
	const char *character;   /* character folder, or NULL */
	const char *audio;       /* audio whose duration the animation lasts, or NULL */
	double fps;              /* frames per second; 0: the format's default */
	const char *extended_shapes;  /* rhubarb-*: extended mouths, NULL: Rhubarb's default */
	int min_frames;          /* rhubarb-*, spine: shortest cue in frames of fps, 0: none */
	struct param_map params; /* motion3, spine, aftereffects: --param SHAPE=NAME */
	const char *skeleton;    /* spine: the skeleton's JSON */
	const char *slot;        /* spine: the mouth slot, NULL: guess */
	const char *animation;   /* spine: the animation's name, NULL: the default */
};

/* True when the stream at path begins with "# iface-keys".  Standard input
 * is read whole and put back (stdin then reads from memory). */
bool export_input_is_keys(const char *path);
/* Do the whole export; dies with a one-line message on any problem. */
void export_run(const struct export_options *o);

#endif
