/* glb.c - binary glTF 2.0 writer for a character's morph-target lip sync
 * (see glb.h; the container is the glTF 2.0 specification's GLB: a 12-byte
 * header, a JSON chunk padded with blanks, a BIN chunk padded with zeros). */
#include "export/glb.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "export/curve.h"
#include "util/binio.h"
#include "util/cli.h"
#include "util/die.h"
#include "util/json.h"

enum { GL_FLOAT = 5126, GL_UNSIGNED_INT = 5125, GL_ARRAY_BUFFER = 34962, GL_ELEMENT_ARRAY_BUFFER = 34963 };

struct view { size_t offset, length; int target; };
struct accessor {
	int view;                   /* -1: none (zeros, or sparse values only) */
	int ctype, ncomp;
	size_t count;
	bool minmax;
	float min[3], max[3];
	size_t sparse_count;        /* > 0: sparse, with these two views */
	int sparse_indices, sparse_values;
};

struct builder {
	FILE *bin;
	char *data;
	size_t size;
	struct view *views;
	struct accessor *acc;
	size_t nviews, nacc, cap_views, cap_acc;
};

/* Append data (4-byte components: the offsets stay aligned) as a view. */
static int add_view(struct builder *b, const void *data, size_t bytes, int target)
{
	long at = ftell(b->bin);
	fwrite(data, 1, bytes, b->bin);                /* host order: little-endian checked below */
	GROW(b->views, b->cap_views, b->nviews + 1);
	b->views[b->nviews] = (struct view){ (size_t)at, bytes, target };
	return (int)b->nviews++;
}

static struct accessor *new_accessor(struct builder *b, int view, size_t count, int ncomp, int ctype)
{
	GROW(b->acc, b->cap_acc, b->nacc + 1);
	struct accessor *a = &b->acc[b->nacc++];
	*a = (struct accessor){ .view = view, .ctype = ctype, .ncomp = ncomp, .count = count };
	return a;
}

static void set_minmax(struct accessor *a, const float *f)
{
	a->minmax = true;
	for (int c = 0; c < a->ncomp; c++) {
		a->min[c] = INFINITY;
		a->max[c] = -INFINITY;
	}
	for (size_t i = 0; i < a->count; i++)
		for (int c = 0; c < a->ncomp; c++) {
			float x = f[i * (size_t)a->ncomp + (size_t)c];
			if (x < a->min[c]) a->min[c] = x;
			if (x > a->max[c]) a->max[c] = x;
		}
}

/* A buffer view holding data, and one accessor over all of it. */
static int add_accessor(struct builder *b, const void *data, size_t count, int ncomp, int ctype, int target, bool minmax)
{
	int view = add_view(b, data, count * (size_t)ncomp * 4, target);
	struct accessor *a = new_accessor(b, view, count, ncomp, ctype);
	if (minmax)
		set_minmax(a, data);
	return (int)b->nacc - 1;
}

/* A morph target's displacements (xyz per vertex): sparse (the indices and
 * values of the vertices that move) when that is smaller, no data at all
 * when nothing moves. */
static int add_target(struct builder *b, const float *delta, size_t nv)
{
	size_t moving = 0;
	for (size_t i = 0; i < nv; i++)
		moving += delta[3 * i] != 0 || delta[3 * i + 1] != 0 || delta[3 * i + 2] != 0;
	if (moving * 16 >= nv * 12)
		return add_accessor(b, delta, nv, 3, GL_FLOAT, GL_ARRAY_BUFFER, true);
	struct accessor *a = new_accessor(b, -1, nv, 3, GL_FLOAT);
	set_minmax(a, delta);
	if (moving) {
		uint32_t *idx = xmalloc(sizeof *idx * moving);
		float *val = xmalloc(sizeof *val * 3 * moving);
		for (size_t i = 0, k = 0; i < nv; i++)
			if (delta[3 * i] != 0 || delta[3 * i + 1] != 0 || delta[3 * i + 2] != 0) {
				idx[k] = (uint32_t)i;
				memcpy(val + 3 * k++, delta + 3 * i, 3 * sizeof *val);
			}
		int vi = add_view(b, idx, 4 * moving, 0), vv = add_view(b, val, 12 * moving, 0);
		a = &b->acc[b->nacc - 1];
		a->sparse_count = moving;
		a->sparse_indices = vi;
		a->sparse_values = vv;
		free(idx);
		free(val);
	}
	return (int)b->nacc - 1;
}

/* glTF vertices are OBJ corners (position, texcoord, normal) made unique. */
struct vertex_map {
	struct obj_corner *keys;
	uint32_t *index;
	size_t cap;
};

static size_t corner_slot(const struct vertex_map *m, struct obj_corner c)
{
	uint64_t h = (uint64_t)(uint32_t)c.v * 0x9E3779B97F4A7C15ull ^ (uint64_t)(uint32_t)c.vt * 0xC2B2AE3D27D4EB4Full
	           ^ (uint64_t)(uint32_t)c.vn * 0x165667B19E3779F9ull;
	size_t s = (size_t)(h ^ (h >> 29)) & (m->cap - 1);
	while (m->index[s] != UINT32_MAX &&
	       (m->keys[s].v != c.v || m->keys[s].vt != c.vt || m->keys[s].vn != c.vn))
		s = (s + 1) & (m->cap - 1);
	return s;
}

static void normalize3(float *n)
{
	double len = sqrt((double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2]);
	if (len > 1e-12) {
		for (int c = 0; c < 3; c++)
			n[c] = (float)(n[c] / len);
	} else {
		n[0] = n[1] = 0;
		n[2] = 1;
	}
}

/* Area-weighted face normals summed at each OBJ position. */
static float *smooth_normals(const struct obj_mesh *m)
{
	float *n = xcalloc(3 * m->npositions, sizeof *n);
	for (size_t t = 0; t < m->ntriangles; t++) {
		const float *p[3];
		for (int k = 0; k < 3; k++)
			p[k] = m->positions + 3 * (size_t)m->corners[3 * t + (size_t)k].v;
		float e1[3], e2[3];
		for (int c = 0; c < 3; c++) {
			e1[c] = p[1][c] - p[0][c];
			e2[c] = p[2][c] - p[0][c];
		}
		float f[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0] };
		for (int k = 0; k < 3; k++)
			for (int c = 0; c < 3; c++)
				n[3 * (size_t)m->corners[3 * t + (size_t)k].v + (size_t)c] += f[c];
	}
	for (size_t v = 0; v < m->npositions; v++)
		normalize3(n + 3 * v);
	return n;
}

struct samples { float *t, *w; size_t count; };

#define GLB_JUMP 1e-4

/* The animation's samples (glb.h, curve.h) as glTF's float32. */
static void make_samples(const struct key_seq *keys, double duration, struct samples *s)
{
	struct curve c;
	curve_from_keys(&c, keys, duration, GLB_JUMP);
	size_t nw = c.count * (size_t)c.nshapes;
	s->t = xmalloc(sizeof *s->t * c.count);
	s->w = xmalloc(sizeof *s->w * (nw ? nw : 1));
	s->count = c.count;
	for (size_t i = 0; i < c.count; i++)
		s->t[i] = (float)c.t[i];
	for (size_t i = 0; i < nw; i++)
		s->w[i] = (float)c.w[i];
	curve_free(&c);
}

static void json_floats(FILE *j, const float *v, int n)
{
	fputc('[', j);
	for (int i = 0; i < n; i++) {
		fputs(i ? "," : "", j);
		json_float(j, v[i]);
	}
	fputc(']', j);
}

static void write_json(FILE *j, const struct builder *b, const struct character *ch, const struct key_seq *keys,
                       int pos, int nrm, int uv, const int *target, int idx, int in, int outw, double duration)
{
	static const char *const types[] = { NULL, "SCALAR", "VEC2", "VEC3" };
	fprintf(j, "{\"asset\":{\"version\":\"2.0\",\"generator\":\"iFACe iface-export %s\"},", cli_version_number());
	fputs("\"scene\":0,\"scenes\":[{\"name\":", j);
	json_string(j, ch->name);
	fputs(",\"nodes\":[0]}],\"nodes\":[{\"name\":", j);
	json_string(j, ch->name);
	fputs(",\"mesh\":0}],\"materials\":[{\"name\":\"character\",\"pbrMetallicRoughness\":"
	      "{\"baseColorFactor\":[0.8,0.8,0.8,1],\"metallicFactor\":0,\"roughnessFactor\":1},\"doubleSided\":true}],", j);
	fputs("\"meshes\":[{\"name\":", j);
	json_string(j, ch->name);
	fprintf(j, ",\"primitives\":[{\"attributes\":{\"POSITION\":%d,\"NORMAL\":%d", pos, nrm);
	if (uv >= 0)
		fprintf(j, ",\"TEXCOORD_0\":%d", uv);
	fprintf(j, "},\"indices\":%d,\"material\":0,\"mode\":4,\"targets\":[", idx);
	for (int s = 0; s < keys->nshapes; s++)
		fprintf(j, "%s{\"POSITION\":%d}", s ? "," : "", target[s]);
	fputs("]}],\"weights\":[", j);
	for (int s = 0; s < keys->nshapes; s++)
		fputs(s ? ",0" : "0", j);
	fputs("],\"extras\":{\"targetNames\":[", j);
	for (int s = 0; s < keys->nshapes; s++) {
		fputs(s ? "," : "", j);
		json_string(j, keys->shapes[s]);
	}
	fputs("]}}],", j);
	fprintf(j, "\"animations\":[{\"name\":\"lipsync\",\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"weights\"}}],"
	           "\"samplers\":[{\"input\":%d,\"output\":%d,\"interpolation\":\"LINEAR\"}],\"extras\":{\"duration\":",
	        in, outw);
	json_fixed3(j, duration);
	fputs("}}],\"accessors\":[", j);
	for (size_t i = 0; i < b->nacc; i++) {
		const struct accessor *a = &b->acc[i];
		fputs(i ? ",{" : "{", j);
		if (a->view >= 0)
			fprintf(j, "\"bufferView\":%d,", a->view);
		fprintf(j, "\"componentType\":%d,\"count\":%zu,\"type\":\"%s\"", a->ctype, a->count, types[a->ncomp]);
		if (a->sparse_count)
			fprintf(j, ",\"sparse\":{\"count\":%zu,\"indices\":{\"bufferView\":%d,\"componentType\":%d},"
			           "\"values\":{\"bufferView\":%d}}",
			        a->sparse_count, a->sparse_indices, GL_UNSIGNED_INT, a->sparse_values);
		if (a->minmax) {
			fputs(",\"min\":", j);
			json_floats(j, a->min, a->ncomp);
			fputs(",\"max\":", j);
			json_floats(j, a->max, a->ncomp);
		}
		fputc('}', j);
	}
	fputs("],\"bufferViews\":[", j);
	for (size_t i = 0; i < b->nviews; i++) {
		const struct view *v = &b->views[i];
		fprintf(j, "%s{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu", i ? "," : "", v->offset, v->length);
		if (v->target)
			fprintf(j, ",\"target\":%d", v->target);
		fputc('}', j);
	}
	fprintf(j, "],\"buffers\":[{\"byteLength\":%zu}]}", b->size);
}

static void put_chunk(FILE *out, const char *data, size_t size, uint32_t type, char pad)
{
	size_t padded = (size + 3) & ~(size_t)3;
	put_u32le(out, (uint32_t)padded);
	put_u32le(out, type);
	fwrite(data, 1, size, out);
	for (; size < padded; size++)
		fputc(pad, out);
}

/* The neutral mesh as glTF wants it: one vertex per distinct (position,
 * texture coordinate, normal) corner, triangles as indices into them, and
 * their attributes (normals unit length, v flipped to glTF's top-left
 * origin; uv NULL when the OBJ has no texture coordinates). */
struct glb_mesh {
	size_t ncorners, nv;
	uint32_t *indices;          /* ncorners */
	struct obj_corner *verts;   /* nv, the corner each vertex stands for */
	float *pos, *nrm, *uv;      /* 3, 3, 2 per vertex */
};

static void unique_vertices(const struct obj_mesh *m, struct glb_mesh *g)
{
	g->ncorners = 3 * m->ntriangles;
	struct vertex_map map = { 0 };
	for (map.cap = 16; map.cap < 2 * g->ncorners; map.cap *= 2)
		;
	map.keys = xmalloc(sizeof *map.keys * map.cap);
	map.index = xmalloc(sizeof *map.index * map.cap);
	memset(map.index, 0xff, sizeof *map.index * map.cap);
	g->indices = xmalloc(sizeof *g->indices * g->ncorners);
	g->verts = xmalloc(sizeof *g->verts * g->ncorners);
	g->nv = 0;
	for (size_t i = 0; i < g->ncorners; i++) {
		struct obj_corner c = m->corners[i];
		if (m->ntexcoords == 0)
			c.vt = -1;
		size_t s = corner_slot(&map, c);
		if (map.index[s] == UINT32_MAX) {
			map.keys[s] = c;
			map.index[s] = (uint32_t)g->nv;
			g->verts[g->nv++] = c;
		}
		g->indices[i] = map.index[s];
	}
	free(map.keys);
	free(map.index);
}

static void vertex_attributes(const struct obj_mesh *m, struct glb_mesh *g)
{
	size_t nv = g->nv;
	float *smooth = smooth_normals(m);
	g->pos = xmalloc(sizeof *g->pos * 3 * nv);
	g->nrm = xmalloc(sizeof *g->nrm * 3 * nv);
	g->uv = m->ntexcoords ? xmalloc(sizeof *g->uv * 2 * nv) : NULL;
	for (size_t i = 0; i < nv; i++) {
		const struct obj_corner *c = &g->verts[i];
		memcpy(g->pos + 3 * i, m->positions + 3 * (size_t)c->v, 3 * sizeof *g->pos);
		memcpy(g->nrm + 3 * i, c->vn >= 0 ? m->normals + 3 * (size_t)c->vn : smooth + 3 * (size_t)c->v, 3 * sizeof *g->nrm);
		normalize3(g->nrm + 3 * i);
		if (g->uv) {
			g->uv[2 * i] = c->vt >= 0 ? m->texcoords[2 * (size_t)c->vt] : 0;
			g->uv[2 * i + 1] = 1 - (c->vt >= 0 ? m->texcoords[2 * (size_t)c->vt + 1] : 0);
		}
	}
	free(smooth);
}

static void glb_mesh_free(struct glb_mesh *g)
{
	free(g->uv);
	free(g->nrm);
	free(g->pos);
	free(g->verts);
	free(g->indices);
}

/* The character's shape index of every key-stream shape (all must exist). */
static void key_shapes(const struct character *ch, const struct key_seq *keys, int *shape)
{
	for (int s = 0; s < keys->nshapes; s++) {
		shape[s] = character_shape_index(ch, keys->shapes[s]);
		if (shape[s] < 0)
			die_input(ch->dir, 0, "character '%s' has no shape '%s' (the key stream's shapes must all be in character.conf's 'shapes')",
			          ch->name, keys->shapes[s]);
	}
}

/* The accessors of the file, in the order the BIN chunk holds their data. */
struct glb_accessors { int pos, nrm, uv, target[MAX_SHAPES], idx, in, out; };

static void build_buffer(struct builder *b, const struct character *ch, const struct key_seq *keys, const int *shape,
                         const struct glb_mesh *g, const struct samples *smp, struct glb_accessors *a)
{
	size_t nv = g->nv;
	b->bin = open_memstream(&b->data, &b->size);
	if (!b->bin)
		die_errno("cannot allocate the glTF buffer");
	a->pos = add_accessor(b, g->pos, nv, 3, GL_FLOAT, GL_ARRAY_BUFFER, true);
	a->nrm = add_accessor(b, g->nrm, nv, 3, GL_FLOAT, GL_ARRAY_BUFFER, false);
	a->uv = g->uv ? add_accessor(b, g->uv, nv, 2, GL_FLOAT, GL_ARRAY_BUFFER, false) : -1;
	float *delta = xmalloc(sizeof *delta * 3 * nv);
	for (int s = 0; s < keys->nshapes; s++) {
		for (size_t i = 0; i < nv; i++)
			memcpy(delta + 3 * i, ch->deltas[shape[s]] + 3 * (size_t)g->verts[i].v, 3 * sizeof *delta);
		a->target[s] = add_target(b, delta, nv);
	}
	free(delta);
	a->idx = add_accessor(b, g->indices, g->ncorners, 1, GL_UNSIGNED_INT, GL_ELEMENT_ARRAY_BUFFER, false);
	a->in = add_accessor(b, smp->t, smp->count, 1, GL_FLOAT, 0, true);
	a->out = add_accessor(b, smp->w, smp->count * (size_t)keys->nshapes, 1, GL_FLOAT, 0, false);
	if (fflush(b->bin) != 0)
		die_errno("cannot build the glTF buffer");
}

/* The GLB container: the 12-byte header, the JSON chunk, the BIN chunk. */
static void write_container(FILE *out, const char *json, size_t json_size, const char *bin, size_t bin_size)
{
	size_t total = 12 + 8 + ((json_size + 3) & ~(size_t)3) + 8 + ((bin_size + 3) & ~(size_t)3);
	if (total > UINT32_MAX)
		die_usage("the character is too large for one .glb file (%zu bytes)", total);
	fwrite("glTF", 1, 4, out);
	put_u32le(out, 2);
	put_u32le(out, (uint32_t)total);
	put_chunk(out, json, json_size, 0x4E4F534A, ' ');   /* "JSON" */
	put_chunk(out, bin, bin_size, 0x004E4942, 0);       /* "BIN\0" */
}

void glb_write(FILE *out, const struct character *ch, const struct key_seq *keys, double duration)
{
	const uint32_t one = 1;
	if (*(const unsigned char *)&one != 1)
		die("the glTF writer needs a little-endian host");
	int shape[MAX_SHAPES];
	key_shapes(ch, keys, shape);
	struct glb_mesh g;
	unique_vertices(&ch->neutral, &g);
	vertex_attributes(&ch->neutral, &g);
	struct samples smp;
	make_samples(keys, duration, &smp);

	struct builder b = { 0 };
	struct glb_accessors a;
	build_buffer(&b, ch, keys, shape, &g, &smp, &a);
	char *json;
	size_t json_size;
	FILE *j = open_memstream(&json, &json_size);
	if (!j)
		die_errno("cannot allocate the glTF JSON");
	write_json(j, &b, ch, keys, a.pos, a.nrm, a.uv, a.target, a.idx, a.in, a.out, duration);
	fclose(j);
	fclose(b.bin);
	write_container(out, json, json_size, b.data, b.size);

	free(json);
	free(b.data);
	free(b.views);
	free(b.acc);
	free(smp.t);
	free(smp.w);
	glb_mesh_free(&g);
}
