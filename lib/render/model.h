/* model.h - a character as the GPU draws it: one vertex per distinct
 * (position, texture coordinate, normal) corner of the neutral mesh, with
 * per-vertex differences (position and normal) for every shape, and the
 * triangles sorted into material groups (outlined opaque ones first, then
 * unlit ones, then see-through ones).  The blend itself,
 *     p = b + sum_j w_j d_j   (and the same for normals, paper §4.4),
 * runs in the vertex shader (render.h); model_blend_cpu is the same sum on
 * the CPU, for tests.
 */
#ifndef IFACE_MODEL_H
#define IFACE_MODEL_H

#include <stddef.h>

#include "render/character.h"

struct model_group {
	int material;           /* index into the character's materials, -1 none */
	size_t first, count;    /* range of indices */
};

struct model {
	size_t nvertices;
	float *position, *normal;   /* 3 per vertex */
	float *uv;                  /* 2 per vertex, OBJ convention (v up) */
	int nshapes;
	float *dposition, *dnormal; /* 3 per vertex per shape, shape-major */
	unsigned *indices;
	size_t nindices, outlined, opaque;  /* indices [0,outlined) get outlines,
	                                       [0,opaque) are drawn without blending */
	struct model_group *groups;
	size_t ngroups;
	float lo[3], hi[3];         /* bounding box of the neutral */
};

void model_build(struct model *m, const struct character *ch);
void model_free(struct model *m);
/* The blended positions and normals (3 floats per vertex each, normals not
 * renormalised) for weights w[0..nshapes). */
void model_blend_cpu(const struct model *m, const float *w, float *position, float *normal);

#endif
