/* character_load.h - reading a character folder (characters/NAME/): character.conf, a
 * neutral mesh and one target mesh per mouth shape with the same vertices in
 * the same order (neutral.obj, a.obj i.obj u.obj e.obj o.obj by default).
 * Used by iface-stylize (the mouth-speed metric G, stylize defaults),
 * iface-render (geometry, look) and iface-export (glb).
 *
 * A character can also be one glTF 2.0 / VRM file (.glb .gltf .vrm, see
 * gltf.h), given instead of the folder or as the folder's "neutral".
 *
 * character.conf keys read here (man/iface-render.1 documents them):
 *   name NAME                  shown in messages
 *   neutral FILE               default neutral.obj (or a .glb/.gltf/.vrm)
 *   shapes A=a.obj I=i.obj ... mouth shapes, default the five vowels
 *   expressions joy=joy.obj anger=... sorrow=... surprise=... blink=...
 *                              other shapes (paper §6.2.1), optional
 *   cut PCT  power PCT  decay PCT   stylize defaults (else stylize.h's, the paper's 10 30 30)
 *   lead MS  release MS        iface-visemes' silences (else visemes.h's 40 80)
 *   visemes FILE               a viseme table replacing the default one
 *   camera EX EY EZ TX TY TZ FOVY   eye, target (up is +Y), vertical field
 *                              of view in degrees; default: framed to fit
 *   light DX DY DZ             direction towards the light (default 0.4 0.6 1)
 *   toon T1 T2                 ramp thresholds on the half-Lambert term
 *                              0.5 + 0.5 n.l (default 0.35 0.65)
 *   tones B1 B2 B3             brightness below T1, between, above T2
 *                              (default 0.62 0.86 1)
 *   outline WIDTH R G B        outline width in pixels at 720 lines (scaled
 *                              with the picture), colour (default 2 .16 .1 .1);
 *                              WIDTH 0 turns outlines off
 *   background R G B           background colour (default .86 .9 .96)
 *   cull on|off                back-face culling (default on)
 */
#ifndef IFACE_CHARACTER_LOAD_H
#define IFACE_CHARACTER_LOAD_H

#include "render/character.h"

/* Load dir; dies naming the file and the problem (a missing folder, an empty
 * or non-manifold mesh, vertex counts that differ between neutral and a
 * shape, a bad key in character.conf). */
void character_load(struct character *ch, const char *dir);
/* The same without the expression and blink shapes (OBJ characters), for
 * programs that only need the mouth, such as iface-stylize's metric G. */
void character_load_mouth(struct character *ch, const char *dir);
/* Only character.conf and the settings read from it (name, cut, power,
 * decay, lead, release, visemes): no meshes, for iface-visemes. */
void character_load_settings(struct character *ch, const char *dir);

#endif
