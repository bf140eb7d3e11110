/* glb.h - a character and its lip-sync animation as one binary glTF 2.0 file
 * (.glb) that Blender, three.js and any glTF viewer load and play.
 *
 * What is in it: one scene, one node, one mesh with one triangle primitive
 * built from the character's neutral mesh (POSITION, NORMAL: the OBJ's
 * normals or smooth ones computed from the faces, TEXCOORD_0 when the OBJ
 * has texture coordinates, v flipped to glTF's top-left origin), one morph
 * target per key-stream shape (POSITION displacements shape - neutral,
 * stored sparse - only the vertices that move - when that is smaller) named
 * in mesh.extras.targetNames, and one animation "lipsync" whose sampler
 * drives the node's morph weights with LINEAR interpolation.  The samples
 * are the keys themselves (keys interpolate linearly, so nothing is lost),
 * plus a sample at 0 when the first key is later and one at the duration,
 * so that the animation lasts exactly the duration (the audio's, or the
 * last key's).  Keys after the duration are cut off.  Keys at the same time
 * (a jump) keep the last one there and put the first 0.1 ms earlier, since
 * glTF sample times must increase: the curve is the one keys_at draws.
 */
#ifndef IFACE_GLB_H
#define IFACE_GLB_H

#include <stdio.h>

#include "render/character.h"
#include "streams/keys.h"

/* Dies (exit 2) if the character lacks a shape the key stream names. */
void glb_write(FILE *out, const struct character *ch, const struct key_seq *keys, double duration);

#endif
