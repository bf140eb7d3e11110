/* character.h - a character in memory: the neutral mesh, the blendshape
 * targets (mouth shapes A I U E O, expressions, blink) as differences from
 * it with their normals, the materials and the look of character.conf.
 * character_load.h reads one from a folder of OBJ meshes or a glTF/VRM
 * file; iface-render draws it (render.h), iface-stylize takes its mouth
 * shapes for the speed metric G (stylize.h).
 */#ifndef IFACE_CHARACTER_H
#define IFACE_CHARACTER_H

#include <stdbool.h>

#include "render/material.h"
#include "render/obj.h"
#include "streams/shapes.h"
#include "util/conf.h"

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
	double cut, power, decay;    /* percent; NAN where character.conf does not say */
	double lead, release;        /* ms (iface-visemes); NAN where it does not say */
	char *viseme_table;          /* full path, or NULL for the default */
};

void character_free(struct character *ch);
/* Index of the shape called name, or -1. */
int character_shape_index(const struct character *ch, const char *name);
/* Add a shape from target positions (nvertices x xyz) and, optionally, its
 * per-corner normals (NULL: smooth normals of the target positions); used by
 * the OBJ and glTF loaders. */
void character_add_shape(struct character *ch, const char *name, const char *source,
                         const float *positions, size_t nvertices, const float *corner_normals);
/* Smooth (area-weighted) normals per corner of mesh m's triangles for the
 * given positions (3 floats per vertex of m). */
float *mesh_smooth_corner_normals(const struct obj_mesh *m, const float *positions);
#endif
