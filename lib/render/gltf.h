/* gltf.h - characters made in Blender, VRoid and the like: a glTF 2.0 file
 * (.gltf JSON with its buffers, or binary .glb; VRM .vrm is a .glb) read by
 * our own JSON and buffer parser.  All mesh primitives of the scene's
 * meshes (node transforms applied) become one neutral mesh; the morph
 * targets named for the vowels become the mouth shapes A I U E O:
 *   VRM 0.x blend shape presets a i u e o, VRM 1.0 expressions aa ih ou ee oh,
 *   target names aa ih ou ee oh, MMD's あ い う え お, or A I U E O.
 * VRM joy/angry/sorrow/surprised/blink (1.0: happy angry sad surprised
 * blink) become the expressions.  A missing vowel is an error naming it.
 * Materials: baseColorFactor and baseColorTexture (embedded or a file).
 */
#ifndef IFACE_GLTF_H
#define IFACE_GLTF_H

struct character;

/* Fill ch (its conf and dir already set) from path; dies on bad input. */
void gltf_load_character(struct character *ch, const char *path);

#endif
