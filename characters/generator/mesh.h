/* mesh.h - the triangle mesh a character is built into, and the modelling
 * primitives every part uses: wrapped vertex rings, open grids, swept tubes
 * (hair locks, teeth, neck, torso), ellipsoids and lenses.
 *
 * A character is built once per pose (neutral, each vowel, each expression)
 * by the same code with the same resolution, so every build makes the same
 * vertices in the same order and the same triangles: only positions differ.
 * Orientation (counter-clockwise seen from outside) is decided per part from
 * the first (neutral) build and replayed in the others, so that a part that
 * collapses in some pose (a closed eye) keeps its winding.
 */
#ifndef MKCHAR_MESH_H
#define MKCHAR_MESH_H

#include <stdbool.h>
#include <stddef.h>

#include "vec.h"

/* Material slots; their names and colours are in design.c. */
enum mat {
	MAT_SKIN, MAT_LIP, MAT_MOUTH, MAT_TEETH, MAT_TONGUE,
	MAT_SCLERA, MAT_IRIS, MAT_IRIS_DARK, MAT_PUPIL, MAT_HIGHLIGHT, MAT_LASH,
	MAT_BROW, MAT_BLUSH, MAT_NOSE, MAT_HAIR, MAT_SHINE, MAT_CLOTH, MAT_CLOTH2, MAT_ACCENT, MAT_BUTTON,
	MAT_COUNT
};

struct mesh {
	double *p;            size_t nv, cap_v;   /* xyz per vertex */
	int *tri;             size_t nt, cap_t;   /* 3 vertex indices per triangle */
	unsigned char *mat;   size_t cap_m;       /* enum mat per triangle */
	unsigned char *flips; size_t nparts, cap_parts; /* orientation per part */
	const unsigned char *ref_flips;           /* replayed from the neutral build */
	size_t ref_nparts;
};

void mesh_init(struct mesh *m, const struct mesh *reference);
void mesh_free(struct mesh *m);
int mesh_vertex(struct mesh *m, vec3 p);
vec3 mesh_pos(const struct mesh *m, int v);
void mesh_tri(struct mesh *m, int a, int b, int c, enum mat mat);

/* Orientation of the triangles from first_tri on (one part): a closed part
 * so that its volume is positive; an open one so that its normals point on
 * average along dir (or away from center). */
void mesh_orient_closed(struct mesh *m, size_t first_tri);
void mesh_orient_along(struct mesh *m, size_t first_tri, vec3 dir);
void mesh_orient_away(struct mesh *m, size_t first_tri, vec3 center);

/* Quads between two wrapped rings of n vertices starting at a and b. */
void mesh_ring_strip(struct mesh *m, int a, int b, int n, enum mat mat);
/* Triangles from center to a wrapped ring of n vertices starting at a. */
void mesh_ring_fan(struct mesh *m, int center, int a, int n, enum mat mat);
/* Quads of an open grid of rows x cols vertices, row-major from start. */
void mesh_grid(struct mesh *m, int start, int rows, int cols, enum mat mat);

/* A tube swept along path[0..n-1]: the cross-section prof (k points, x y,
 * counter-clockwise) is scaled by sx[i], sy[i] in the plane across the path,
 * its y axis turned toward up[i].  Ends: SWEEP_OPEN, SWEEP_CAP (flat fan),
 * SWEEP_POINT (the last path point is a single tip vertex).  loop: the path
 * is closed (ends ignored). */
enum sweep_end { SWEEP_OPEN, SWEEP_CAP, SWEEP_POINT };
void mesh_sweep(struct mesh *m, const vec3 *path, const vec3 *up, const double *sx,
                const double *sy, int n, const double (*prof)[2], int k,
                enum sweep_end start, enum sweep_end end, bool loop, enum mat mat);
/* Cross-sections: a lens (flat lock of hair), a superellipse (exponent e). */
void profile_lens(double (*prof)[2], int k, double flat);
void profile_superellipse(double (*prof)[2], int k, double e);

/* An ellipsoid (radii r) turned by yaw (about y) then pitch (about x) and
 * placed at c; segs around, rings from pole to pole. */
void mesh_ellipsoid(struct mesh *m, vec3 c, vec3 r, double yaw, double pitch,
                    int segs, int rings, enum mat mat);
/* A lens (button): a rim of k vertices of radius r around c in the plane
 * across normal, and two poles thick/2 either side: 2k triangles. */
void mesh_lens(struct mesh *m, vec3 c, vec3 normal, double r, double thick, int k, enum mat mat);

/* Catmull-Rom curve through ctrl[0..n-1] at t in [0,1]. */
vec3 curve_at(const vec3 *ctrl, int n, double t);

#endif
