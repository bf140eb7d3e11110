/* character.c - the character in memory (see character.h): its shapes as
 * differences from the neutral mesh, the normals per corner, and freeing it.
 * The loaders (character_load.c for folders and OBJ, gltf.c for glTF/VRM)
 * build on these. */
#include "render/character.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

float *mesh_smooth_corner_normals(const struct obj_mesh *m, const float *p)
{
	float *vn = xcalloc(3 * m->npositions, sizeof *vn);
	for (size_t t = 0; t < m->ntriangles; t++) {
		const float *a = p + 3 * m->corners[3 * t].v, *b = p + 3 * m->corners[3 * t + 1].v,
		            *c = p + 3 * m->corners[3 * t + 2].v;
		float u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
		float w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
		float n[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
		for (int k = 0; k < 3; k++)
			for (int i = 0; i < 3; i++)
				vn[3 * m->corners[3 * t + k].v + i] += n[i];   /* |n| = 2 x area */
	}
	for (size_t v = 0; v < m->npositions; v++) {
		float *n = vn + 3 * v;
		float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
		if (len > 0)
			for (int i = 0; i < 3; i++)
				n[i] /= len;
		else
			n[2] = 1;
	}
	float *cn = xmalloc(sizeof(float) * 9 * m->ntriangles);
	for (size_t c = 0; c < 3 * m->ntriangles; c++)
		memcpy(cn + 3 * c, vn + 3 * m->corners[c].v, 3 * sizeof(float));
	free(vn);
	return cn;
}

void character_add_shape(struct character *ch, const char *name, const char *source,
                         const float *positions, size_t nvertices, const float *corner_normals)
{
	if (ch->nshapes == MAX_SHAPES)
		die_input(ch->conf.path, 0, "more than %d shapes", MAX_SHAPES);
	if (strlen(name) >= SHAPE_NAME_MAX || !*name)
		die_input(ch->conf.path, 0, "bad shape name '%s'", name);
	if (character_shape_index(ch, name) >= 0)
		die_input(ch->conf.path, 0, "shape '%s' is named twice", name);
	if (nvertices != ch->neutral.npositions)
		die_input(source, 0, "%zu vertices, but %s has %zu: a shape must have the neutral mesh's vertices in the same order",
		          nvertices, ch->neutral.path, ch->neutral.npositions);
	int s = ch->nshapes++;
	strcpy(ch->shape_names[s], name);
	ch->shape_paths[s] = xstrdup(source);
	size_t n = 3 * nvertices;
	ch->deltas[s] = xmalloc(sizeof(float) * n);
	for (size_t i = 0; i < n; i++)
		ch->deltas[s][i] = positions[i] - ch->neutral.positions[i];
	size_t nc = 9 * ch->neutral.ntriangles;
	float *own = corner_normals ? NULL : mesh_smooth_corner_normals(&ch->neutral, positions);
	const float *tn = corner_normals ? corner_normals : own;
	ch->normal_deltas[s] = xmalloc(sizeof(float) * nc);
	for (size_t i = 0; i < nc; i++)
		ch->normal_deltas[s][i] = tn[i] - ch->corner_normals[i];
	free(own);
}

void character_free(struct character *ch)
{
	for (int s = 0; s < ch->nshapes; s++) {
		free(ch->deltas[s]);
		free(ch->normal_deltas[s]);
		free(ch->shape_paths[s]);
	}
	free(ch->corner_normals);
	free(ch->material_of);
	material_set_free(&ch->materials);
	obj_free(&ch->neutral);
	conf_free(&ch->conf);
	free(ch->viseme_table);
	free(ch->name);
	free(ch->dir);
	memset(ch, 0, sizeof *ch);
}

int character_shape_index(const struct character *ch, const char *name)
{
	for (int s = 0; s < ch->nshapes; s++)
		if (!strcmp(ch->shape_names[s], name))
			return s;
	return -1;
}
