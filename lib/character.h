/* character.h - a character folder (characters/NAME/): character.conf, a
 * neutral mesh and one target mesh per mouth shape with the same vertices in
 * the same order (neutral.obj, a.obj i.obj u.obj e.obj o.obj by default).
 * Used by iface-stylize (the mouth-speed metric G, stylize defaults) and
 * iface-render (geometry, look).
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
 *   cut PCT  power PCT  decay PCT   stylize defaults (paper: 10 30 30)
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
#ifndef IFACE_CHARACTER_H
#define IFACE_CHARACTER_H

#include <stdbool.h>

#include "conf.h"
#include "keys.h"
#include "material.h"
#include "obj.h"

/* How the character is to be drawn (character.conf, with defaults). */
struct character_look {
	bool has_camera;
	double eye[3], target[3], fovy;
	double light[3];
	double toon[2], tones[3];
	double outline_width, outline_rgb[3];
	double background[3];
	bool cull;
};

struct character {
	char *dir;
	char *name;
	struct conf conf;
	struct obj_mesh neutral;
	/* shapes[0..nmouth) are the mouth shapes ("shapes"), the rest the
	 * expressions and blink ("expressions") */
	int nshapes, nmouth;
	char shape_names[MAX_SHAPES][SHAPE_NAME_MAX];
	char *shape_paths[MAX_SHAPES];
	float *deltas[MAX_SHAPES];   /* target - neutral, xyz per vertex */
	/* normals per triangle corner (3 floats per corner of neutral.corners):
	 * the neutral's (its vn, or smooth normals when it has none) and each
	 * shape's difference from them */
	float *corner_normals;
	float *normal_deltas[MAX_SHAPES];
	struct material_set materials;   /* neutral.materials[i] is materials.items[material_of[i]] */
	int *material_of;
	struct character_look look;
	double cut, power, decay;    /* percent */
	char *viseme_table;          /* full path, or NULL for the default */
};

/* Load dir; dies naming the file and the problem (a missing folder, an empty
 * or non-manifold mesh, vertex counts that differ between neutral and a
 * shape, a bad key in character.conf). */
void character_load(struct character *ch, const char *dir);
/* The same without the expression and blink shapes (OBJ characters), for
 * programs that only need the mouth, such as iface-stylize's metric G. */
void character_load_mouth(struct character *ch, const char *dir);
void character_free(struct character *ch);
/* Index of the shape called name, or -1. */
int character_shape_index(const struct character *ch, const char *name);
/* G[i][j] = sum over vertices of d_i . d_j for the key stream's shapes, in
 * its order (G is nshapes x nshapes, row-major); dies if the character lacks
 * one of them. */
void character_gram(const struct character *ch, const struct key_seq *keys, double *G);
/* Add a shape from target positions (nvertices x xyz) and, optionally, its
 * per-corner normals (NULL: smooth normals of the target positions); used by
 * the OBJ and glTF loaders. */
void character_add_shape(struct character *ch, const char *name, const char *source,
                         const float *positions, size_t nvertices, const float *corner_normals);
/* Smooth (area-weighted) normals per corner of mesh m's triangles for the
 * given positions (3 floats per vertex of m). */
float *mesh_smooth_corner_normals(const struct obj_mesh *m, const float *positions);
/* Join dir and a relative file name (absolute names are kept). */
char *path_join(const char *dir, const char *file);

#endif
