/* vmd.h - MikuMikuDance motion files (.vmd, "Vocaloid Motion Data 0002")
 * holding morph keyframes only, so that a key stream drives an MMD model's
 * mouth morphs あ い う え お.
 *
 * Layout (little-endian): magic char[30], model name char[20] (Shift-JIS),
 * bone keyframe count u32 = 0, morph keyframe count u32, then per morph
 * keyframe name char[15] (Shift-JIS, zero-padded), frame u32, weight f32;
 * then camera, light and self-shadow keyframe counts u32 = 0.
 */
#ifndef IFACE_VMD_H
#define IFACE_VMD_H

#include <stdio.h>

#include "streams/keys.h"

#define VMD_FPS 30

/* The MMD morph name of a key stream shape: A I U E O -> あ い う え お, any
 * other name unchanged. */
const char *vmd_morph_name(const char *shape);

/* One keyframe per shape at each frame round(t * 30) that a key falls on,
 * with that key's weights (of keys on the same frame, the last one); MMD
 * interpolates linearly between them as the key stream does.  Names
 * through vmd_morph_name.  model names the model (cut at a character
 * boundary to 20 bytes).  Dies if a name cannot be written in Shift-JIS or
 * is longer than 15 bytes there. */
void vmd_write(FILE *out, const struct key_seq *keys, const char *model);

#endif
