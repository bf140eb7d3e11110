/* gltf.c - glTF 2.0 / VRM characters (see gltf.h): our own reading of the
 * container (.glb chunks, .gltf with data: URIs or files), accessors, the
 * node tree, morph targets and VRM expression binds.
 *
 * Every number of the JSON that becomes a size, an offset or an index goes
 * through jp_whole (a whole number within its range, or an error naming
 * it), every range of bytes is checked against what holds it before it is
 * read, and the node graph is walked once per node: a file from anywhere
 * can make this reader refuse it, not read outside its buffers or run out
 * of time or memory.  The limits are in man/iface-formats.5.
 *
 * The loading, in steps: open the file (the JSON and its buffers), walk
 * the scene's node tree into instances (a mesh with its world matrix),
 * read the materials, append every triangle primitive of every instance to
 * the neutral mesh, then each shape as the neutral plus its morph targets'
 * weighted differences. */
#include "render/gltf.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "render/character.h"
#include "util/die.h"
#include "util/jsonparse.h"
#include "util/path.h"

/* The most elements one accessor may have, and vertices and triangles the
 * whole character: a VRoid character has ~100,000 vertices. */
#define GLTF_COUNT_MAX (1 << 24)
#define GLTF_MESH_MAX (1 << 24)
/* the deepest node tree walked (a VRM's bones nest some 30 deep) */
#define GLTF_DEPTH_MAX 256

struct blob { unsigned char *data; size_t size; };

struct gltf {
	const char *path;
	char *dir;
	struct jp_value *root;
	struct blob *buffers;
	size_t nbuffers;
	struct blob glb_bin;
};

static const double identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

/* ---- numbers and references ----------------------------------------- */

/* The number of v for a message: "-1", "1e+30", or what v is instead. */
static const char *shown(const struct jp_value *v, char *buf, size_t len)
{
	if (!v)
		return "nothing";
	if (v->type != JP_NUMBER)
		return v->type == JP_STRING ? "a string" : v->type == JP_ARRAY ? "an array" : v->type == JP_OBJECT ? "an object" : "not a number";
	snprintf(buf, len, "%.17g", v->number);
	return buf;
}

/* Member key of object o (which where names) as a whole number in
 * [0, max]; fallback when it is absent (SIZE_MAX: it is required). */
static size_t whole(const struct gltf *g, const struct jp_value *o, const char *where, const char *key, size_t fallback,
                    size_t max)
{
	const struct jp_value *v = jp_get(o, key);
	if (!v && fallback != SIZE_MAX)
		return fallback;
	size_t n;
	if (!jp_whole(v, (double)max, &n)) {
		char buf[32];
		die_input(g->path, 0, "%s.%s: %s is not a whole number in [0, %zu]", where, key, shown(v, buf, sizeof buf), max);
	}
	return n;
}

/* The element of the document's array named by ref (found at where);
 * *index gets its index. */
static const struct jp_value *item_at(const struct gltf *g, const char *array, const struct jp_value *ref,
                                      const char *where, size_t *index)
{
	const struct jp_value *list = jp_get(g->root, array);
	size_t n = list && list->type == JP_ARRAY ? list->count : 0, i;
	if (!n || !jp_whole(ref, (double)(n - 1), &i)) {
		char buf[32];
		die_input(g->path, 0, "%s names %s[%s], which does not exist (there are %zu)", where, array,
		          shown(ref, buf, sizeof buf), n);
	}
	if (index)
		*index = i;
	return &list->items[i];
}

static const struct jp_value *item(const struct gltf *g, const char *array, const struct jp_value *ref,
                                   const char *where)
{
	return item_at(g, array, ref, where, NULL);
}

static size_t count_of(const struct gltf *g, const char *array)
{
	const struct jp_value *list = jp_get(g->root, array);
	return list && list->type == JP_ARRAY ? list->count : 0;
}

/* ---- the file and its buffers ---------------------------------------- */

/* A whole regular file (a device or a pipe would never end). */
static unsigned char *read_all(const char *path, size_t *size, const char *what, const char *from)
{
	FILE *f = fopen(path, "rb");
	struct stat st;
	if (!f)
		die_input(from, 0, "cannot read %s %s", what, path);
	if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode))
		die_input(from, 0, "cannot read %s %s: not a regular file", what, path);
	unsigned char *data = NULL;
	size_t n = 0, cap = 0;
	for (;;) {
		if (n == cap) {
			cap = cap ? 2 * cap : 1 << 16;
			data = xrealloc(data, cap);
		}
		size_t got = fread(data + n, 1, cap - n, f);
		n += got;
		if (!got)
			break;
	}
	if (ferror(f))
		die_input(from, 0, "cannot read %s %s", what, path);
	fclose(f);
	*size = n;
	return data;
}

static uint32_t le32(const unsigned char *p)
{
	return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static int b64(int c)
{
	if (c >= 'A' && c <= 'Z') return c - 'A';
	if (c >= 'a' && c <= 'z') return c - 'a' + 26;
	if (c >= '0' && c <= '9') return c - '0' + 52;
	if (c == '+' || c == '-') return 62;
	if (c == '/' || c == '_') return 63;
	return -1;
}

static struct blob decode_base64(const char *s)
{
	struct blob b = { xmalloc(strlen(s) * 3 / 4 + 4), 0 };
	unsigned acc = 0;
	int bits = 0;
	for (; *s; s++) {
		int v = b64((unsigned char)*s);
		if (v < 0)
			continue;
		acc = acc << 6 | (unsigned)v;
		bits += 6;
		if (bits >= 8) {
			bits -= 8;
			b.data[b.size++] = (unsigned char)(acc >> bits);
		}
	}
	return b;
}

/* A buffer's or image's uri: data: URI or a file beside the .gltf. */
static struct blob load_uri(const struct gltf *g, const char *uri)
{
	if (!strncmp(uri, "data:", 5)) {
		const char *comma = strchr(uri, ',');
		if (!comma)
			die_input(g->path, 0, "a data: URI without data");
		return decode_base64(comma + 1);
	}
	char *p = path_join(g->dir, uri);
	struct blob b;
	b.data = read_all(p, &b.size, "the buffer", g->path);
	free(p);
	return b;
}

/* The JSON chunk (and the binary one kept) of a .glb. */
static void glb_chunks(struct gltf *g, const unsigned char *file, size_t size, const char **json, size_t *json_len)
{
	if (le32(file + 4) != 2)
		die_input(g->path, 0, "glTF version %u, only 2 is supported", le32(file + 4));
	size_t at = 12;
	*json = NULL;
	while (size - at >= 8) {
		size_t len = le32(file + at);
		uint32_t type = le32(file + at + 4);
		if (len > size - at - 8)
			die_input(g->path, 0, "a .glb chunk runs past the end of the file");
		if (type == 0x4E4F534A && !*json) {
			*json = (const char *)file + at + 8;
			*json_len = len;
		} else if (type == 0x004E4942 && !g->glb_bin.data) {
			g->glb_bin.data = xmalloc(len + 1);
			memcpy(g->glb_bin.data, file + at + 8, len);
			g->glb_bin.size = len;
		}
		size_t padded = (len + 3) & ~(size_t)3;
		if (padded > size - at - 8)
			break;
		at += 8 + padded;
	}
	if (!*json)
		die_input(g->path, 0, "a .glb without a JSON chunk");
}

static void open_gltf(struct gltf *g, const char *path)
{
	memset(g, 0, sizeof *g);
	g->path = path;
	g->dir = path_dirname(path);
	size_t size;
	unsigned char *file = read_all(path, &size, "the model", path);
	const char *json = (const char *)file;
	size_t json_len = size;
	if (size >= 12 && !memcmp(file, "glTF", 4))
		glb_chunks(g, file, size, &json, &json_len);
	char err[256];
	g->root = jp_parse(json, json_len, err, sizeof err);
	if (!g->root || g->root->type != JP_OBJECT)
		die_input(path, 0, "not a glTF file: %s", g->root ? "the JSON is not an object" : err);
	const struct jp_value *buffers = jp_get(g->root, "buffers");
	g->nbuffers = count_of(g, "buffers");
	g->buffers = xcalloc(g->nbuffers + 1, sizeof *g->buffers);
	for (size_t i = 0; i < g->nbuffers; i++) {
		const char *uri = jp_string(jp_get(jp_at(buffers, i), "uri"));
		if (uri)
			g->buffers[i] = load_uri(g, uri);
		else if (i == 0 && g->glb_bin.data) {
			g->buffers[i] = g->glb_bin;
			g->glb_bin.data = NULL;
		} else
			die_input(path, 0, "buffers[%zu] has no data", i);
	}
	free(file);
}

static void close_gltf(struct gltf *g)
{
	for (size_t i = 0; i < g->nbuffers; i++)
		free(g->buffers[i].data);
	free(g->buffers);
	free(g->glb_bin.data);
	jp_free(g->root);
	free(g->dir);
}

/* ---- buffer views and accessors -------------------------------------- */

/* The bytes of the bufferView that ref names (at where), and its stride. */
static const unsigned char *view_bytes(const struct gltf *g, const struct jp_value *ref, const char *where,
                                       size_t *size, size_t *stride)
{
	size_t i;
	const struct jp_value *bv = item_at(g, "bufferViews", ref, where, &i);
	char at[48];
	snprintf(at, sizeof at, "bufferViews[%zu]", i);
	if (!g->nbuffers)
		die_input(g->path, 0, "%s: the file has no buffers", at);
	const struct blob *b = &g->buffers[whole(g, bv, at, "buffer", SIZE_MAX, g->nbuffers - 1)];
	size_t off = whole(g, bv, at, "byteOffset", 0, b->size);
	*size = whole(g, bv, at, "byteLength", SIZE_MAX, b->size - off);
	*stride = whole(g, bv, at, "byteStride", 0, 252);
	return b->data + off;
}

static int components(const char *type)
{
	static const char *const names[] = { "SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4" };
	static const int counts[] = { 1, 2, 3, 4, 4, 9, 16 };
	for (int i = 0; i < 7; i++)
		if (type && !strcmp(type, names[i]))
			return counts[i];
	return 0;
}

static size_t component_size(size_t ct)
{
	switch (ct) {
	case 5126: case 5125: return 4;
	case 5123: case 5122: return 2;
	case 5121: case 5120: return 1;
	default: return 0;
	}
}

static double component(const unsigned char *p, size_t ct, bool normalized)
{
	switch (ct) {
	case 5126: { uint32_t u = le32(p); float f; memcpy(&f, &u, 4); return f; }
	case 5125: return le32(p);
	case 5123: { unsigned v = (unsigned)(p[0] | p[1] << 8); return normalized ? v / 65535.0 : v; }
	case 5122: { int v = (int16_t)(p[0] | p[1] << 8); return normalized ? fmax(v / 32767.0, -1) : v; }
	case 5121: return normalized ? p[0] / 255.0 : p[0];
	default: { int v = (int8_t)p[0]; return normalized ? fmax(v / 127.0, -1) : v; }
	}
}

/* A range of count elements of elem bytes every stride bytes from off,
 * inside size bytes? (count >= 1, stride >= 1; no product can wrap) */
static bool fits(size_t size, size_t off, size_t count, size_t elem, size_t stride)
{
	return off <= size && elem <= size - off && count - 1 <= (size - off - elem) / stride;
}

/* Accessor ref (at where) as want components per element (doubles:
 * integers, normalised integers scaled, floats that must be finite);
 * integers only when integers is set (indices); sparse accessors too.
 * Returns the elements, *count of them. */
static double *read_accessor(const struct gltf *g, const struct jp_value *ref, const char *where, int want,
                             bool integers, size_t *count)
{
	size_t a;
	const struct jp_value *acc = item_at(g, "accessors", ref, where, &a);
	char at[48];
	snprintf(at, sizeof at, "accessors[%zu]", a);
	int nc = components(jp_string(jp_get(acc, "type")));
	size_t ct = whole(g, acc, at, "componentType", SIZE_MAX, 5126), csize = component_size(ct);
	if (!nc || !csize || nc < want || (integers && (ct == 5126 || nc != 1)))
		die_input(g->path, 0, "%s: unsupported type %s or component type %zu here", at,
		          jp_string(jp_get(acc, "type")) ? jp_string(jp_get(acc, "type")) : "(none)", ct);
	size_t n = whole(g, acc, at, "count", SIZE_MAX, GLTF_COUNT_MAX);
	bool normalized = jp_get(acc, "normalized") && jp_get(acc, "normalized")->type == JP_TRUE;
	double *out = xcalloc(n * (size_t)want + 1, sizeof *out);
	const struct jp_value *view = jp_get(acc, "bufferView");
	size_t elem = (size_t)nc * csize;
	if (view && n) {
		size_t size, stride;
		const unsigned char *base = view_bytes(g, view, at, &size, &stride);
		size_t off = whole(g, acc, at, "byteOffset", 0, size);
		if (!stride)
			stride = elem;
		if (!fits(size, off, n, elem, stride))
			die_input(g->path, 0, "%s lies outside its buffer view", at);
		for (size_t i = 0; i < n; i++)
			for (int c = 0; c < want; c++)
				out[i * (size_t)want + (size_t)c] = component(base + off + i * stride + (size_t)c * csize, ct, normalized);
	}
	const struct jp_value *sparse = jp_get(acc, "sparse");
	if (sparse) {
		char sat[64];
		snprintf(sat, sizeof sat, "%s.sparse", at);
		size_t k = whole(g, sparse, sat, "count", SIZE_MAX, n);
		const struct jp_value *ix = jp_get(sparse, "indices"), *vx = jp_get(sparse, "values");
		size_t isz, istr, vsz, vstr;
		const unsigned char *ib = view_bytes(g, jp_get(ix, "bufferView"), sat, &isz, &istr);
		const unsigned char *vb = view_bytes(g, jp_get(vx, "bufferView"), sat, &vsz, &vstr);
		size_t ioff = whole(g, ix, sat, "byteOffset", 0, isz), voff = whole(g, vx, sat, "byteOffset", 0, vsz);
		size_t ict = whole(g, ix, sat, "componentType", SIZE_MAX, 5125);
		if (ict != 5121 && ict != 5123 && ict != 5125)
			die_input(g->path, 0, "%s: indices of component type %zu (not an unsigned integer)", sat, ict);
		size_t isize = component_size(ict);
		if (k && (!fits(isz, ioff, k, isize, isize) || !fits(vsz, voff, k, elem, elem)))
			die_input(g->path, 0, "%s lies outside its buffer views", sat);
		for (size_t j = 0; j < k; j++) {
			size_t i = (size_t)component(ib + ioff + j * isize, ict, false);
			if (i >= n)
				die_input(g->path, 0, "%s: index %zu is beyond the %zu elements", sat, i, n);
			for (int c = 0; c < want; c++)
				out[i * (size_t)want + (size_t)c] = component(vb + voff + j * elem + (size_t)c * csize, ct, normalized);
		}
	}
	for (size_t i = 0; i < n * (size_t)want; i++)
		if (!isfinite(out[i]))
			die_input(g->path, 0, "%s holds a number that is not finite", at);
	*count = n;
	return out;
}

/* ---- the node tree ---------------------------------------------------- */

static void mat_mul(const double *a, const double *b, double *out)
{
	double r[16];
	for (int c = 0; c < 4; c++)
		for (int row = 0; row < 4; row++) {
			double s = 0;
			for (int k = 0; k < 4; k++)
				s += a[4 * k + row] * b[4 * c + k];
			r[4 * c + row] = s;
		}
	memcpy(out, r, sizeof r);
}

static void node_matrix(const struct jp_value *node, double *m)
{
	const struct jp_value *mat = jp_get(node, "matrix");
	memcpy(m, identity, sizeof identity);
	if (mat) {
		for (int i = 0; i < 16; i++)
			m[i] = jp_number(jp_at(mat, (size_t)i), identity[i]);
		return;
	}
	const struct jp_value *t = jp_get(node, "translation"), *r = jp_get(node, "rotation"), *s = jp_get(node, "scale");
	double x = jp_number(jp_at(r, 0), 0), y = jp_number(jp_at(r, 1), 0), z = jp_number(jp_at(r, 2), 0), w = jp_number(jp_at(r, 3), 1);
	double sc[3] = { jp_number(jp_at(s, 0), 1), jp_number(jp_at(s, 1), 1), jp_number(jp_at(s, 2), 1) };
	double R[9] = { 1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
	                2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
	                2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y) };
	for (int c = 0; c < 3; c++)
		for (int row = 0; row < 3; row++)
			m[4 * c + row] = R[3 * c + row] * sc[c];
	for (int i = 0; i < 3; i++)
		m[12 + i] = jp_number(jp_at(t, (size_t)i), 0);
}

/* One drawn mesh: a node's mesh with its world matrix. */
struct instance { size_t mesh; double m[16]; };

struct walk {
	const struct gltf *g;
	struct instance *inst;
	size_t count, cap;
	bool *seen;               /* per node: walked already */
};

static void visit(struct walk *w, const struct jp_value *ref, const char *where, const double *parent, int depth)
{
	size_t index;
	const struct jp_value *node = item_at(w->g, "nodes", ref, where, &index);
	if (w->seen[index])
		die_input(w->g->path, 0, "nodes[%zu] is reached twice (a node has one parent at most, and a scene lists roots)", index);
	w->seen[index] = true;
	if (depth > GLTF_DEPTH_MAX)
		die_input(w->g->path, 0, "the node tree is deeper than %d", GLTF_DEPTH_MAX);
	double local[16], world[16];
	node_matrix(node, local);
	mat_mul(parent, local, world);
	for (int i = 0; i < 16; i++)
		if (!isfinite(world[i]))
			die_input(w->g->path, 0, "nodes[%zu]: its transform is not finite", index);
	char at[48];
	snprintf(at, sizeof at, "nodes[%zu]", index);
	const struct jp_value *mesh = jp_get(node, "mesh");
	if (mesh) {
		GROW(w->inst, w->cap, w->count + 1);
		struct instance *in = &w->inst[w->count++];
		item_at(w->g, "meshes", mesh, at, &in->mesh);
		/* a skinned mesh is drawn in its bind pose: the node transform does not apply */
		memcpy(in->m, jp_get(node, "skin") ? identity : world, sizeof in->m);
	}
	const struct jp_value *children = jp_get(node, "children");
	for (size_t i = 0; children && i < children->count; i++)
		visit(w, &children->items[i], at, world, depth + 1);
}

/* The instances of the scene (the default one), or every mesh once,
 * untransformed, when the file has no scene or its scene no nodes. */
static void collect_instances(const struct gltf *g, struct walk *w)
{
	memset(w, 0, sizeof *w);
	w->g = g;
	w->seen = xcalloc(count_of(g, "nodes") + 1, sizeof *w->seen);
	const struct jp_value *roots = NULL;
	if (count_of(g, "scenes")) {
		const struct jp_value *index = jp_get(g->root, "scene"), zero = { .type = JP_NUMBER, .number = 0 };
		roots = jp_get(item(g, "scenes", index ? index : &zero, "the document's scene"), "nodes");
	}
	if (roots) {
		for (size_t i = 0; i < roots->count; i++)
			visit(w, &roots->items[i], "the scene", identity, 0);
		return;
	}
	for (size_t i = 0; i < count_of(g, "meshes"); i++) {
		GROW(w->inst, w->cap, w->count + 1);
		w->inst[w->count].mesh = i;
		memcpy(w->inst[w->count++].m, identity, sizeof identity);
	}
}

/* ---- materials -------------------------------------------------------- */

static float srgb(double linear)
{
	return (float)(linear <= 0.0031308 ? 12.92 * linear : 1.055 * pow(linear, 1 / 2.4) - 0.055);
}

/* A colour factor: a number in [0, 1] (fallback when absent). */
static double factor(const struct gltf *g, const struct jp_value *f, size_t i, size_t material)
{
	const struct jp_value *v = jp_at(f, i);
	if (!v)
		return 1;
	if (v->type != JP_NUMBER || !(v->number >= 0 && v->number <= 1))
		die_input(g->path, 0, "materials[%zu]: a baseColorFactor outside [0, 1]", material);
	return v->number;
}

static void load_materials(const struct gltf *g, struct character *ch)
{
	const struct jp_value *mats = jp_get(g->root, "materials");
	size_t n = count_of(g, "materials");
	for (size_t i = 0; i <= n; i++) {
		const struct jp_value *m = i < n ? jp_at(mats, i) : NULL;
		char fallback[32], at[48];
		snprintf(fallback, sizeof fallback, i < n ? "material%zu" : "default", i);
		snprintf(at, sizeof at, "materials[%zu]", i);
		const char *name = jp_string(jp_get(m, "name"));
		struct material *mt = material_add(&ch->materials, name ? name : fallback);
		if (!m)
			break;
		const struct jp_value *pbr = jp_get(m, "pbrMetallicRoughness");
		const struct jp_value *f = jp_get(pbr, "baseColorFactor");
		for (int c = 0; c < 3; c++)
			mt->kd[c] = srgb(factor(g, f, (size_t)c, i));
		const char *mode = jp_string(jp_get(m, "alphaMode"));
		if (mode && !strcmp(mode, "BLEND"))
			mt->d = (float)factor(g, f, 3, i);
		mt->unlit = jp_get(jp_get(m, "extensions"), "KHR_materials_unlit") != NULL;
		const struct jp_value *tex = jp_get(jp_get(pbr, "baseColorTexture"), "index");
		if (!tex)
			continue;
		const struct jp_value *source = jp_get(item(g, "textures", tex, at), "source");
		if (!source)
			continue;
		const struct jp_value *img = item(g, "images", source, at);
		const char *uri = jp_string(jp_get(img, "uri"));
		const char *mime = jp_string(jp_get(img, "mimeType"));
		if (uri && strncmp(uri, "data:", 5)) {
			mt->texture = path_join(g->dir, uri);
			continue;
		}
		struct blob b;
		if (uri)
			b = load_uri(g, uri);
		else {
			size_t size, stride;
			const unsigned char *p = view_bytes(g, jp_get(img, "bufferView"), at, &size, &stride);
			b.data = xmalloc(size + 1);
			memcpy(b.data, p, size);
			b.size = size;
		}
		mt->texture_data = b.data;
		mt->texture_size = b.size;
		bool jpeg = (mime && strstr(mime, "jpeg")) || (uri && strstr(uri, "image/jpeg"));
		mt->texture = xstrdup(jpeg ? "embedded.jpg" : "embedded.png");
	}
}

/* ---- the neutral mesh ------------------------------------------------- */

/* Where a primitive of an instance lies in the neutral's vertices. */
struct piece { size_t instance, prim, first, count; };
struct pieces { struct piece *items; size_t count, cap; bool all_normals; };

/* A point or direction of the file through matrix m (w 1 or 0) as floats:
 * a point within MESH_COORD_MAX, a direction finite. */
static void transform(const struct gltf *g, const double *m, const double *x, double w, float *out, size_t mesh)
{
	for (int r = 0; r < 3; r++) {
		double v = m[r] * x[0] + m[4 + r] * x[1] + m[8 + r] * x[2] + m[12 + r] * w;
		if (!(fabs(v) <= (w ? MESH_COORD_MAX : FLT_MAX)))
			die_input(g->path, 0, "meshes[%zu]: a %s beyond %g once its node's transform applies", mesh,
			          w ? "vertex" : "normal", w ? MESH_COORD_MAX : FLT_MAX);
		out[r] = (float)v;
	}
}

/* Append primitive p of instance k (a triangle list with POSITION) to the
 * neutral, with its normals, texture coordinates and triangles. */
static void append_primitive(const struct gltf *g, struct character *ch, const struct walk *w, size_t k,
                             size_t p, struct pieces *pc, size_t default_material)
{
	const struct instance *in = &w->inst[k];
	const struct jp_value *prim = jp_at(jp_get(jp_at(jp_get(g->root, "meshes"), in->mesh), "primitives"), p);
	const struct jp_value *attr = jp_get(prim, "attributes");
	char at[64];
	snprintf(at, sizeof at, "meshes[%zu].primitives[%zu]", in->mesh, p);
	struct obj_mesh *mesh = &ch->neutral;
	size_t n, nn = 0, nt = 0, ni;
	double *pos = read_accessor(g, jp_get(attr, "POSITION"), at, 3, false, &n);
	double *nrm = jp_get(attr, "NORMAL") ? read_accessor(g, jp_get(attr, "NORMAL"), at, 3, false, &nn) : NULL;
	double *uv = jp_get(attr, "TEXCOORD_0") ? read_accessor(g, jp_get(attr, "TEXCOORD_0"), at, 2, false, &nt) : NULL;
	double *idx = jp_get(prim, "indices") ? read_accessor(g, jp_get(prim, "indices"), at, 1, true, &ni) : NULL;
	if (!idx)
		ni = n;
	pc->all_normals &= nrm && nn == n;
	size_t base = mesh->npositions;
	if (n > GLTF_MESH_MAX - base || ni / 3 > GLTF_MESH_MAX - mesh->ntriangles)
		die_input(g->path, 0, "more than %d vertices or triangles in all", GLTF_MESH_MAX);
	GROW(mesh->positions, mesh->cap_p, 3 * (base + n));
	GROW(mesh->normals, mesh->cap_n, 3 * (base + n));
	GROW(mesh->texcoords, mesh->cap_t, 2 * (base + n));
	for (size_t v = 0; v < n; v++) {
		transform(g, in->m, pos + 3 * v, 1, mesh->positions + 3 * (base + v), in->mesh);
		/* normals: the linear part (uniform scale assumed), renormalised later */
		if (nrm && v < nn)
			transform(g, in->m, nrm + 3 * v, 0, mesh->normals + 3 * (base + v), in->mesh);
		else
			memset(mesh->normals + 3 * (base + v), 0, 3 * sizeof(float));
		mesh->texcoords[2 * (base + v)] = uv && v < nt ? (float)uv[2 * v] : 0;
		mesh->texcoords[2 * (base + v) + 1] = uv && v < nt ? (float)(1 - uv[2 * v + 1]) : 0;
	}
	mesh->npositions = mesh->nnormals = mesh->ntexcoords = base + n;
	size_t material = default_material;
	if (jp_get(prim, "material"))
		item_at(g, "materials", jp_get(prim, "material"), at, &material);
	for (size_t t = 0; t + 2 < ni; t += 3) {
		GROW(mesh->corners, mesh->cap_c, 3 * (mesh->ntriangles + 1));
		GROW(mesh->tri_material, mesh->cap_m, mesh->ntriangles + 1);
		for (int c = 0; c < 3; c++) {
			/* compared as a double before it becomes an index: a
			 * negative one (-16512 from the fuzzer) made the cast undefined */
			double d = idx ? idx[t + (size_t)c] : (double)(t + (size_t)c);
			if (!(d >= 0 && d < (double)n))
				die_input(g->path, 0, "%s: an index (%g) beyond its %zu vertices", at, d, n);
			size_t v = (size_t)d;
			int vi = (int)(base + v);
			mesh->corners[3 * mesh->ntriangles + (size_t)c] = (struct obj_corner){ vi, vi, vi };
		}
		mesh->tri_material[mesh->ntriangles++] = (int)material;
	}
	GROW(pc->items, pc->cap, pc->count + 1);
	pc->items[pc->count++] = (struct piece){ k, p, base, n };
	free(pos); free(nrm); free(uv); free(idx);
}

static bool is_drawn(const struct jp_value *prim)
{
	return jp_number(jp_get(prim, "mode"), 4) == 4 && jp_get(jp_get(prim, "attributes"), "POSITION");
}

/* The neutral: every triangle primitive of every instance; its materials
 * and normals per corner (the file's when every vertex has one, else
 * smooth ones). */
static void build_neutral(const struct gltf *g, const struct walk *w, struct character *ch, struct pieces *pc)
{
	struct obj_mesh *mesh = &ch->neutral;
	memset(mesh, 0, sizeof *mesh);
	mesh->path = xstrdup(g->path);
	memset(pc, 0, sizeof *pc);
	pc->all_normals = true;
	size_t default_material = ch->materials.count - 1;
	for (size_t k = 0; k < w->count; k++) {
		const struct jp_value *prims = jp_get(jp_at(jp_get(g->root, "meshes"), w->inst[k].mesh), "primitives");
		for (size_t p = 0; prims && p < prims->count; p++)
			if (is_drawn(&prims->items[p]))
				append_primitive(g, ch, w, k, p, pc, default_material);
	}
	if (!mesh->npositions || !mesh->ntriangles)
		die_input(g->path, 0, "empty mesh: %zu vertices, %zu triangles", mesh->npositions, mesh->ntriangles);
	mesh->nmaterials = ch->materials.count;
	mesh->materials = xmalloc(sizeof(char *) * mesh->nmaterials);
	ch->material_of = xmalloc(sizeof(int) * mesh->nmaterials);
	for (size_t i = 0; i < mesh->nmaterials; i++) {
		mesh->materials[i] = xstrdup(ch->materials.items[i].name);
		ch->material_of[i] = (int)i;
	}
	if (pc->all_normals) {
		ch->corner_normals = xmalloc(sizeof(float) * 9 * mesh->ntriangles);
		for (size_t c = 0; c < 3 * mesh->ntriangles; c++) {
			float *o = ch->corner_normals + 3 * c;
			const float *n = mesh->normals + 3 * mesh->corners[c].v;
			double len = sqrt((double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2]);
			for (int i = 0; i < 3; i++)
				o[i] = len > 0 ? (float)(n[i] / len) : (i == 2);
		}
	} else
		ch->corner_normals = mesh_smooth_corner_normals(mesh, mesh->positions);
}

/* ---- the shapes ------------------------------------------------------- */

/* One shape: (mesh, target, weight) binds. */
struct bind { size_t mesh, target; double weight; };
struct shape_binds { struct bind b[64]; int n; };

static void add_bind(struct shape_binds *s, size_t mesh, size_t target, double weight)
{
	if (s->n < 64)
		s->b[s->n++] = (struct bind){ mesh, target, weight };
}

/* Targets named name in any mesh (extras.targetNames of the mesh or its
 * first primitive). */
static void binds_by_target_name(const struct gltf *g, const char *name, struct shape_binds *s)
{
	const struct jp_value *meshes = jp_get(g->root, "meshes");
	for (size_t m = 0; m < count_of(g, "meshes"); m++) {
		const struct jp_value *mesh = jp_at(meshes, m);
		const struct jp_value *names = jp_get(jp_get(mesh, "extras"), "targetNames");
		if (!names)
			names = jp_get(jp_get(jp_at(jp_get(mesh, "primitives"), 0), "extras"), "targetNames");
		for (size_t t = 0; names && t < names->count; t++) {
			const char *tn = jp_string(jp_at(names, t));
			if (tn && !strcmp(tn, name))
				add_bind(s, m, t, 1);
		}
	}
}

/* A bind's weight: a number (fallback when absent). */
static double bind_weight(const struct gltf *g, const struct jp_value *b, double fallback, const char *where)
{
	const struct jp_value *v = jp_get(b, "weight");
	if (v && v->type != JP_NUMBER)
		die_input(g->path, 0, "%s: a weight that is not a number", where);
	return v ? v->number : fallback;
}

/* VRM 1.0 expressions.preset.NAME / VRM 0.x blendShapeGroups presetName. */
static void binds_by_vrm(const struct gltf *g, const char *vrm1, const char *vrm0, struct shape_binds *s)
{
	const struct jp_value *ext = jp_get(g->root, "extensions");
	const struct jp_value *e1 = jp_get(jp_get(jp_get(jp_get(ext, "VRMC_vrm"), "expressions"), "preset"), vrm1);
	const struct jp_value *binds = jp_get(e1, "morphTargetBinds");
	char at[96];
	for (size_t i = 0; binds && i < binds->count; i++) {
		const struct jp_value *b = jp_at(binds, i);
		snprintf(at, sizeof at, "the VRM expression %s", vrm1);
		const struct jp_value *node = item(g, "nodes", jp_get(b, "node"), at);
		size_t mesh;
		item_at(g, "meshes", jp_get(node, "mesh"), at, &mesh);
		add_bind(s, mesh, whole(g, b, at, "index", SIZE_MAX, INT_MAX), bind_weight(g, b, 1, at));
	}
	const struct jp_value *groups = jp_get(jp_get(jp_get(ext, "VRM"), "blendShapeMaster"), "blendShapeGroups");
	for (size_t i = 0; vrm0 && groups && i < groups->count; i++) {
		const struct jp_value *grp = jp_at(groups, i);
		const char *preset = jp_string(jp_get(grp, "presetName"));
		if (!preset || strcmp(preset, vrm0))
			continue;
		snprintf(at, sizeof at, "the VRM blend shape group %s", vrm0);
		const struct jp_value *bl = jp_get(grp, "binds");
		for (size_t k = 0; bl && k < bl->count; k++) {
			const struct jp_value *b = jp_at(bl, k);
			size_t mesh;
			item_at(g, "meshes", jp_get(b, "mesh"), at, &mesh);
			add_bind(s, mesh, whole(g, b, at, "index", SIZE_MAX, INT_MAX), bind_weight(g, b, 100, at) / 100);
		}
	}
}

struct shape_name { const char *ours, *vrm1, *vrm0, *names[6]; bool required; };

static const struct shape_name shape_names[] = {
	{ "A", "aa", "a", { "aa", "\xE3\x81\x82", "A", "a", NULL }, true },
	{ "I", "ih", "i", { "ih", "\xE3\x81\x84", "I", "i", NULL }, true },
	{ "U", "ou", "u", { "ou", "\xE3\x81\x86", "U", "u", NULL }, true },
	{ "E", "ee", "e", { "ee", "\xE3\x81\x88", "E", "e", NULL }, true },
	{ "O", "oh", "o", { "oh", "\xE3\x81\x8A", "O", "o", NULL }, true },
	/* expressions: VRM presets, our names, MMD's 笑い 怒り 困る びっくり まばたき */
	{ "joy", "happy", "joy", { "joy", "happy", "\xE7\xAC\x91\xE3\x81\x84", NULL }, false },
	{ "anger", "angry", "angry", { "anger", "angry", "\xE6\x80\x92\xE3\x82\x8A", NULL }, false },
	{ "sorrow", "sad", "sorrow", { "sorrow", "sad", "\xE5\x9B\xB0\xE3\x82\x8B", NULL }, false },
	{ "surprise", "surprised", NULL, { "surprise", "surprised", "\xE3\x81\xB3\xE3\x81\xA3\xE3\x81\x8F\xE3\x82\x8A", NULL }, false },
	{ "blink", "blink", "blink", { "blink", "\xE3\x81\xBE\xE3\x81\xB0\xE3\x81\x9F\xE3\x81\x8D", NULL }, false },
};

/* Add bind b's target to the shape's positions pos and normal
 * differences vn, over the pieces of its mesh; false when some target
 * lacks normals. */
static bool apply_bind(const struct gltf *g, const struct walk *w, const struct pieces *pc, const struct bind *b,
                       float *pos, float *vn)
{
	bool have_normals = true;
	for (size_t k = 0; k < pc->count; k++) {
		const struct piece *pi = &pc->items[k];
		const struct instance *in = &w->inst[pi->instance];
		if (in->mesh != b->mesh)
			continue;
		const struct jp_value *prim = jp_at(jp_get(jp_at(jp_get(g->root, "meshes"), in->mesh), "primitives"), pi->prim);
		const struct jp_value *target = jp_at(jp_get(prim, "targets"), b->target);
		if (!target || !jp_get(target, "POSITION"))
			continue;
		char at[96];
		snprintf(at, sizeof at, "meshes[%zu].primitives[%zu].targets[%zu]", in->mesh, pi->prim, b->target);
		size_t dn, dnn = 0;
		double *d = read_accessor(g, jp_get(target, "POSITION"), at, 3, false, &dn);
		double *dnrm = jp_get(target, "NORMAL") ? read_accessor(g, jp_get(target, "NORMAL"), at, 3, false, &dnn) : NULL;
		have_normals &= dnrm != NULL;
		const double *m = in->m;
		for (size_t v = 0; v < pi->count && v < dn; v++)
			for (int r = 0; r < 3; r++) {
				const double *x = d + 3 * v;
				pos[3 * (pi->first + v) + r] += (float)(b->weight * (m[r] * x[0] + m[4 + r] * x[1] + m[8 + r] * x[2]));
				if (dnrm && v < dnn) {
					const double *y = dnrm + 3 * v;
					vn[3 * (pi->first + v) + r] += (float)(b->weight * (m[r] * y[0] + m[4 + r] * y[1] + m[8 + r] * y[2]));
				}
			}
		free(d);
		free(dnrm);
	}
	return have_normals;
}

/* Every shape that the file binds: the neutral plus its binds' weighted
 * differences, with the file's normal differences when it has them all
 * and the neutral's normals came from the file too, else smooth normals
 * of the shape.  A missing vowel is an error naming it. */
static void load_shapes(const struct gltf *g, const struct walk *w, const struct pieces *pc, struct character *ch)
{
	const struct obj_mesh *mesh = &ch->neutral;
	size_t nv = mesh->npositions;
	float *pos = xmalloc(sizeof(float) * 3 * nv), *vn = xmalloc(sizeof(float) * 3 * nv);
	float *cn = xmalloc(sizeof(float) * 9 * mesh->ntriangles);
	for (size_t s = 0; s < sizeof shape_names / sizeof shape_names[0]; s++) {
		const struct shape_name *sn = &shape_names[s];
		struct shape_binds b = { .n = 0 };
		binds_by_vrm(g, sn->vrm1, sn->vrm0, &b);
		for (int k = 0; !b.n && sn->names[k]; k++)
			binds_by_target_name(g, sn->names[k], &b);
		if (!b.n) {
			if (sn->required)
				die_input(g->path, 0, "no mouth shape for the vowel %s (a morph target or VRM expression named %s, %s or %s)",
				          sn->ours, sn->vrm1, sn->names[1], sn->ours);
			continue;
		}
		memcpy(pos, mesh->positions, sizeof(float) * 3 * nv);
		memset(vn, 0, sizeof(float) * 3 * nv);
		bool have_normals = true;
		for (int j = 0; j < b.n; j++)
			have_normals &= apply_bind(g, w, pc, &b.b[j], pos, vn);
		for (size_t i = 0; i < 3 * nv; i++)
			if (!(fabsf(pos[i]) <= MESH_COORD_MAX) || !(fabsf(vn[i]) <= MESH_COORD_MAX))
				die_input(g->path, 0, "the shape %s puts a vertex beyond %g (or a normal at infinity)", sn->ours,
				          MESH_COORD_MAX);
		const float *corner = pc->all_normals ? ch->corner_normals : NULL;   /* unchanged normals */
		if (pc->all_normals && have_normals) {
			for (size_t c = 0; c < 3 * mesh->ntriangles; c++)
				for (int i = 0; i < 3; i++)
					cn[3 * c + i] = ch->corner_normals[3 * c + i] + vn[3 * mesh->corners[c].v + i];
			corner = cn;
		}
		character_add_shape(ch, sn->ours, g->path, pos, nv, corner);
		if (sn->required)
			ch->nmouth = ch->nshapes;
	}
	free(pos);
	free(vn);
	free(cn);
}

void gltf_load_character(struct character *ch, const char *path)
{
	struct gltf g;
	open_gltf(&g, path);
	struct walk w;
	collect_instances(&g, &w);
	load_materials(&g, ch);
	struct pieces pc;
	build_neutral(&g, &w, ch, &pc);
	load_shapes(&g, &w, &pc, ch);
	free(pc.items);
	free(w.inst);
	free(w.seen);
	close_gltf(&g);
}
