/* obj.h - Wavefront OBJ meshes as any CG package exports them: positions
 * (v), texture coordinates (vt), normals (vn), polygon faces (f, with
 * v, v/vt, v//vn or v/vt/vn corners, negative indices allowed; polygons are
 * split into triangle fans), materials (mtllib, usemtl).  The vertex order of
 * the "v" lines is what blendshapes share between a neutral mesh and its
 * targets.
 */
#ifndef IFACE_OBJ_H
#define IFACE_OBJ_H

#include <stddef.h>

/* The largest coordinate (in magnitude) a mesh may have, here and in
 * glTF files: products of two coordinates (the renderer's normals and
 * areas) stay finite in single precision. */
#define MESH_COORD_MAX 1e9

struct obj_corner { int v, vt, vn; };      /* 0-based; -1 when absent */

struct obj_mesh {
	char *path;
	float *positions;   size_t npositions;  /* xyz per vertex */
	float *texcoords;   size_t ntexcoords;  /* uv */
	float *normals;     size_t nnormals;    /* xyz */
	struct obj_corner *corners;              /* 3 per triangle */
	int *tri_material;                       /* material index per triangle, -1 none */
	size_t ntriangles;
	char **materials;   size_t nmaterials;   /* names from usemtl, in order of first use */
	char *mtllib;                            /* first mtllib, relative to the OBJ */
	size_t cap_p, cap_t, cap_n, cap_c, cap_m, cap_mat;
};

/* Read an OBJ file; dies with file:line on malformed lines or indices, and
 * on numbers beyond MESH_COORD_MAX. */
void obj_read(struct obj_mesh *m, const char *path);
/* The same without the faces: "f" lines are only counted (ntriangles is
 * the number of triangles they make; corners and tri_material stay NULL).
 * For blendshape targets, whose faces are the neutral's. */
void obj_read_vertices(struct obj_mesh *m, const char *path);
void obj_free(struct obj_mesh *m);

#endif
