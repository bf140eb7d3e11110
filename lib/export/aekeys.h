/* aekeys.h - key streams as After Effects keyframe data, the text After
 * Effects puts on the clipboard when keyframes are copied ("Adobe After
 * Effects 8.0 Keyframe Data") and reads back on paste: one Slider Control
 * per shape, keyed with the shape's weight in percent (0-100).
 *
 * Layout (tab-separated, CRLF line ends, as After Effects writes it):
 *   Adobe After Effects 8.0 Keyframe Data
 *   (blank)
 *   <TAB>Units Per Second<TAB>FPS
 *   <TAB>Source Width<TAB>1920, Source Height 1080, Source and Comp Pixel
 *   Aspect Ratio 1
 *   then per shape, in the stream's order:
 *   (blank)
 *   Effects<TAB>NAME #N<TAB>Slider #2     (N: the effect's index, from 1)
 *   <TAB>Frame<TAB>
 *   <TAB>FRAME<TAB>VALUE<TAB>             one keyframe per line
 *   and at the end: (blank), (blank), End of Keyframe Data.
 * NAME is the shape's name or the one --param SHAPE=NAME gives.  The
 * keyframes are on the frames round(t * fps) of curve.h's samples (one a
 * frame), each with the weight at its frame's time (keys_at), so a layer
 * with one slider per shape, in the stream's order, takes the whole paste.
 */
#ifndef IFACE_AEKEYS_H
#define IFACE_AEKEYS_H

#include <stdio.h>

#include "export/params.h"
#include "streams/keys.h"

#define AEKEYS_FPS 30
#define AEKEYS_WIDTH 1920
#define AEKEYS_HEIGHT 1080

void aekeys_write(FILE *out, const struct key_seq *keys, const struct param_map *params, double duration, double fps);

#endif
