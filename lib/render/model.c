/* model.c - GPU-ready vertex arrays from a character (see model.h). */
#include "render/model.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

struct slot { int v, vt, vn; unsigned index; };

static uint64_t hash3(int a, int b, int c)
{
	uint64_t h = (uint64_t)(unsigned)a * 0x9E3779B97F4A7C15ull;
	h ^= (uint64_t)(unsigned)b * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
	h ^= (uint64_t)(unsigned)c * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
	return h ^ (h >> 29);
}

/* Draw order of a material: outlined opaque, unlit opaque, see-through. */
static int material_rank(const struct character *ch, int material)
{
	if (material < 0)
		return 0;
	const struct material *mt = &ch->materials.items[material];
	return mt->d < 1 ? 2 : mt->unlit ? 1 : 0;
}

static const struct character *sort_ch;
static const int *sort_mat;
static int cmp_tri(const void *a, const void *b)
{
	size_t x = *(const size_t *)a, y = *(const size_t *)b;
	int ma = sort_mat[x], mb = sort_mat[y];
	int ra = material_rank(sort_ch, ma), rb = material_rank(sort_ch, mb);
	if (ra != rb)
		return ra - rb;
	if (ma != mb)
		return ma - mb;
	return x < y ? -1 : x > y;
}

void model_build(struct model *m, const struct character *ch)
{
	memset(m, 0, sizeof *m);
	const struct obj_mesh *mesh = &ch->neutral;
	size_t ncorners = 3 * mesh->ntriangles;
	size_t cap = 16;
	while (cap < 2 * ncorners)
		cap *= 2;
	struct slot *table = xmalloc(cap * sizeof *table);
	for (size_t i = 0; i < cap; i++)
		table[i].v = -1;
	unsigned *corner_vertex = xmalloc(ncorners * sizeof *corner_vertex);
	size_t *first_corner = xmalloc(ncorners * sizeof *first_corner);
	size_t nv = 0;
	for (size_t c = 0; c < ncorners; c++) {
		struct obj_corner k = mesh->corners[c];
		size_t h = hash3(k.v, k.vt, k.vn) & (cap - 1);
		while (table[h].v >= 0 && (table[h].v != k.v || table[h].vt != k.vt || table[h].vn != k.vn))
			h = (h + 1) & (cap - 1);
		if (table[h].v < 0) {
			table[h] = (struct slot){ k.v, k.vt, k.vn, (unsigned)nv };
			first_corner[nv++] = c;
		}
		corner_vertex[c] = table[h].index;
	}
	free(table);

	m->nvertices = nv;
	m->nshapes = ch->nshapes;
	m->position = xmalloc(sizeof(float) * 3 * nv);
	m->normal = xmalloc(sizeof(float) * 3 * nv);
	m->uv = xmalloc(sizeof(float) * 2 * nv);
	size_t ns = (size_t)(ch->nshapes ? ch->nshapes : 1);
	m->dposition = xmalloc(sizeof(float) * 3 * nv * ns);
	m->dnormal = xmalloc(sizeof(float) * 3 * nv * ns);
	for (size_t i = 0; i < nv; i++) {
		size_t c = first_corner[i];
		struct obj_corner k = mesh->corners[c];
		memcpy(m->position + 3 * i, mesh->positions + 3 * k.v, 3 * sizeof(float));
		memcpy(m->normal + 3 * i, ch->corner_normals + 3 * c, 3 * sizeof(float));
		if (k.vt >= 0)
			memcpy(m->uv + 2 * i, mesh->texcoords + 2 * k.vt, 2 * sizeof(float));
		else
			m->uv[2 * i] = m->uv[2 * i + 1] = 0;
		for (int s = 0; s < ch->nshapes; s++) {
			memcpy(m->dposition + 3 * (s * nv + i), ch->deltas[s] + 3 * k.v, 3 * sizeof(float));
			memcpy(m->dnormal + 3 * (s * nv + i), ch->normal_deltas[s] + 3 * c, 3 * sizeof(float));
		}
	}
	for (int a = 0; a < 3; a++) {
		m->lo[a] = m->hi[a] = mesh->positions[a];
		for (size_t v = 0; v < mesh->npositions; v++) {
			float x = mesh->positions[3 * v + a];
			if (x < m->lo[a]) m->lo[a] = x;
			if (x > m->hi[a]) m->hi[a] = x;
		}
	}

	/* triangles sorted by material; a material index of the mesh is mapped
	 * to the character's material list */
	int *mat = xmalloc(sizeof(int) * (mesh->ntriangles + 1));
	size_t *order = xmalloc(sizeof(size_t) * (mesh->ntriangles + 1));
	for (size_t t = 0; t < mesh->ntriangles; t++) {
		int k = mesh->tri_material[t];
		mat[t] = k >= 0 && ch->material_of ? ch->material_of[k] : -1;
		order[t] = t;
	}
	sort_ch = ch;
	sort_mat = mat;
	qsort(order, mesh->ntriangles, sizeof *order, cmp_tri);
	m->nindices = ncorners;
	m->indices = xmalloc(sizeof(unsigned) * ncorners);
	m->outlined = m->opaque = 0;
	for (size_t i = 0; i < mesh->ntriangles; i++) {
		size_t t = order[i];
		for (int k = 0; k < 3; k++)
			m->indices[3 * i + k] = corner_vertex[3 * t + k];
		int rank = material_rank(ch, mat[t]);
		if (rank == 0)
			m->outlined = 3 * (i + 1);
		if (rank <= 1)
			m->opaque = 3 * (i + 1);
		if (!m->ngroups || m->groups[m->ngroups - 1].material != mat[t]) {
			m->groups = xrealloc(m->groups, sizeof *m->groups * (m->ngroups + 1));
			m->groups[m->ngroups++] = (struct model_group){ mat[t], 3 * i, 0 };
		}
		m->groups[m->ngroups - 1].count += 3;
	}
	free(mat);
	free(order);
	free(corner_vertex);
	free(first_corner);
}

void model_blend_cpu(const struct model *m, const float *w, float *position, float *normal)
{
	size_t nv = m->nvertices;
	memcpy(position, m->position, sizeof(float) * 3 * nv);
	memcpy(normal, m->normal, sizeof(float) * 3 * nv);
	for (int s = 0; s < m->nshapes; s++) {
		if (w[s] == 0)
			continue;
		const float *dp = m->dposition + 3 * s * nv, *dn = m->dnormal + 3 * s * nv;
		for (size_t i = 0; i < 3 * nv; i++) {
			position[i] += w[s] * dp[i];
			normal[i] += w[s] * dn[i];
		}
	}
}

void model_free(struct model *m)
{
	free(m->position);
	free(m->normal);
	free(m->uv);
	free(m->dposition);
	free(m->dnormal);
	free(m->indices);
	free(m->groups);
	memset(m, 0, sizeof *m);
}
