/* gltf.c - glTF 2.0 / VRM characters (see gltf.h): our own reading of the
 * container (.glb chunks, .gltf with data: URIs or files), accessors, the
 * node tree, morph targets and VRM expression binds. */
#include "render/gltf.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/character.h"
#include "util/die.h"
#include "util/jsonparse.h"
#include "util/path.h"

struct blob { unsigned char *data; size_t size; };

struct gltf {
	const char *path;
	char *dir;
	struct jp_value *root;
	struct blob *buffers;
	size_t nbuffers;
	struct blob glb_bin;
};

static unsigned char *read_all(const char *path, size_t *size, const char *what, const char *from)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		die_input(from, 0, "cannot read %s %s", what, path);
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
static struct blob load_uri(struct gltf *g, const char *uri)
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

static const struct jp_value *item(struct gltf *g, const char *array, double index)
{
	const struct jp_value *v = jp_at(jp_get(g->root, array), (size_t)index);
	if (!v || index < 0)
		die_input(g->path, 0, "%s[%g] does not exist", array, index);
	return v;
}

/* The bytes of bufferView i and its stride. */
static const unsigned char *view_bytes(struct gltf *g, double i, size_t *size, size_t *stride)
{
	const struct jp_value *bv = item(g, "bufferViews", i);
	double b = jp_number(jp_get(bv, "buffer"), -1);
	if (b < 0 || (size_t)b >= g->nbuffers)
		die_input(g->path, 0, "bufferViews[%g] refers to a missing buffer", i);
	size_t off = (size_t)jp_number(jp_get(bv, "byteOffset"), 0), len = (size_t)jp_number(jp_get(bv, "byteLength"), 0);
	if (off + len > g->buffers[(size_t)b].size)
		die_input(g->path, 0, "bufferViews[%g] lies outside its buffer", i);
	*size = len;
	*stride = (size_t)jp_number(jp_get(bv, "byteStride"), 0);
	return g->buffers[(size_t)b].data + off;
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

/* Accessor a as floats (want components each; normalised integers scaled
 * to [0,1]); returns the count.  Sparse accessors are read too. */
static float *read_accessor(struct gltf *g, double a, int want, size_t *count)
{
	const struct jp_value *acc = item(g, "accessors", a);
	int nc = components(jp_string(jp_get(acc, "type")));
	int ct = (int)jp_number(jp_get(acc, "componentType"), 0);
	size_t n = (size_t)jp_number(jp_get(acc, "count"), 0);
	bool normalized = jp_get(acc, "normalized") && jp_get(acc, "normalized")->type == JP_TRUE;
	int csize = ct == 5126 || ct == 5125 ? 4 : ct == 5123 || ct == 5122 ? 2 : ct == 5121 || ct == 5120 ? 1 : 0;
	if (!nc || !csize || nc < want)
		die_input(g->path, 0, "accessors[%g]: unsupported type or component type %d", a, ct);
	float *out = xcalloc(n * (size_t)want + 1, sizeof(float));
	const struct jp_value *view = jp_get(acc, "bufferView");
	if (view) {
		size_t size, stride;
		const unsigned char *base = view_bytes(g, jp_number(view, 0), &size, &stride);
		size_t off = (size_t)jp_number(jp_get(acc, "byteOffset"), 0);
		if (!stride)
			stride = (size_t)(nc * csize);
		if (n && off + (n - 1) * stride + (size_t)(nc * csize) > size)
			die_input(g->path, 0, "accessors[%g] lies outside its buffer view", a);
		for (size_t i = 0; i < n; i++)
			for (int c = 0; c < want; c++) {
				const unsigned char *p = base + off + i * stride + (size_t)(c * csize);
				float v;
				switch (ct) {
				case 5126: { uint32_t u = le32(p); memcpy(&v, &u, 4); break; }
				case 5125: v = (float)le32(p); break;
				case 5123: v = (float)(p[0] | p[1] << 8); if (normalized) v /= 65535.0f; break;
				case 5122: v = (float)(int16_t)(p[0] | p[1] << 8); if (normalized) v = fmaxf(v / 32767.0f, -1); break;
				case 5121: v = p[0]; if (normalized) v /= 255.0f; break;
				default: v = (float)(int8_t)p[0]; if (normalized) v = fmaxf(v / 127.0f, -1); break;
				}
				out[i * (size_t)want + (size_t)c] = v;
			}
	}
	const struct jp_value *sparse = jp_get(acc, "sparse");
	if (sparse) {
		size_t k = (size_t)jp_number(jp_get(sparse, "count"), 0), isz, istr, vsz, vstr;
		const struct jp_value *ix = jp_get(sparse, "indices"), *vx = jp_get(sparse, "values");
		const unsigned char *ib = view_bytes(g, jp_number(jp_get(ix, "bufferView"), -1), &isz, &istr);
		const unsigned char *vb = view_bytes(g, jp_number(jp_get(vx, "bufferView"), -1), &vsz, &vstr);
		ib += (size_t)jp_number(jp_get(ix, "byteOffset"), 0);
		vb += (size_t)jp_number(jp_get(vx, "byteOffset"), 0);
		int ict = (int)jp_number(jp_get(ix, "componentType"), 5125);
		if (ct != 5126)
			die_input(g->path, 0, "accessors[%g]: sparse values must be floats", a);
		for (size_t j = 0; j < k; j++) {
			size_t at = ict == 5125 ? le32(ib + 4 * j) : ict == 5123 ? (size_t)(ib[2 * j] | ib[2 * j + 1] << 8) : ib[j];
			if (at >= n)
				die_input(g->path, 0, "accessors[%g]: a sparse index is out of range", a);
			for (int c = 0; c < want; c++) {
				uint32_t u = le32(vb + (j * (size_t)nc + (size_t)c) * 4);
				memcpy(&out[at * (size_t)want + (size_t)c], &u, 4);
			}
		}
	}
	*count = n;
	return out;
}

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
	static const double id[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
	memcpy(m, id, sizeof id);
	if (mat) {
		for (int i = 0; i < 16; i++)
			m[i] = jp_number(jp_at(mat, (size_t)i), id[i]);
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
struct instance { int mesh, node; double m[16]; size_t first_vertex; };

struct walk { struct gltf *g; struct instance *inst; size_t count, cap; };

static void visit(struct walk *w, double index, const double *parent, int depth)
{
	if (depth > 64)
		die_input(w->g->path, 0, "the node tree is too deep (a cycle?)");
	const struct jp_value *node = item(w->g, "nodes", index);
	double local[16], world[16];
	node_matrix(node, local);
	mat_mul(parent, local, world);
	const struct jp_value *mesh = jp_get(node, "mesh");
	if (mesh) {
		GROW(w->inst, w->cap, w->count + 1);
		struct instance *in = &w->inst[w->count++];
		in->mesh = (int)jp_number(mesh, -1);
		in->node = (int)index;
		/* a skinned mesh is drawn in its bind pose: the node transform does not apply */
		static const double id[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
		memcpy(in->m, jp_get(node, "skin") ? id : world, sizeof in->m);
	}
	const struct jp_value *children = jp_get(node, "children");
	for (size_t i = 0; children && i < children->count; i++)
		visit(w, jp_number(jp_at(children, i), -1), world, depth + 1);
}

static void open_gltf(struct gltf *g, const char *path)
{
	memset(g, 0, sizeof *g);
	g->path = path;
	g->dir = xstrdup(path);
	char *slash = strrchr(g->dir, '/');
	if (slash)
		*slash = '\0';
	else
		strcpy(g->dir, ".");
	size_t size;
	unsigned char *file = read_all(path, &size, "the model", path);
	const char *json = (const char *)file;
	size_t json_len = size;
	if (size >= 12 && !memcmp(file, "glTF", 4)) {
		if (le32(file + 4) != 2)
			die_input(path, 0, "glTF version %u, only 2 is supported", le32(file + 4));
		size_t at = 12;
		json = NULL;
		while (at + 8 <= size) {
			size_t len = le32(file + at);
			uint32_t type = le32(file + at + 4);
			if (at + 8 + len > size)
				die_input(path, 0, "a .glb chunk runs past the end of the file");
			if (type == 0x4E4F534A && !json) {
				json = (const char *)file + at + 8;
				json_len = len;
			} else if (type == 0x004E4942 && !g->glb_bin.data) {
				g->glb_bin.data = xmalloc(len + 1);
				memcpy(g->glb_bin.data, file + at + 8, len);
				g->glb_bin.size = len;
			}
			at += 8 + ((len + 3) & ~(size_t)3);
		}
		if (!json)
			die_input(path, 0, "a .glb without a JSON chunk");
	}
	char err[256];
	g->root = jp_parse(json, json_len, err, sizeof err);
	if (!g->root || g->root->type != JP_OBJECT)
		die_input(path, 0, "not a glTF file: %s", g->root ? "the JSON is not an object" : err);
	const struct jp_value *buffers = jp_get(g->root, "buffers");
	g->nbuffers = buffers ? buffers->count : 0;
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

static float srgb(double linear)
{
	return (float)(linear <= 0.0031308 ? 12.92 * linear : 1.055 * pow(linear, 1 / 2.4) - 0.055);
}

static void load_materials(struct gltf *g, struct character *ch)
{
	const struct jp_value *mats = jp_get(g->root, "materials");
	size_t n = mats ? mats->count : 0;
	for (size_t i = 0; i <= n; i++) {
		const struct jp_value *m = i < n ? jp_at(mats, i) : NULL;
		char fallback[32];
		snprintf(fallback, sizeof fallback, i < n ? "material%zu" : "default", i);
		const char *name = jp_string(jp_get(m, "name"));
		struct material *mt = material_add(&ch->materials, name ? name : fallback);
		if (!m)
			break;
		const struct jp_value *pbr = jp_get(m, "pbrMetallicRoughness");
		const struct jp_value *f = jp_get(pbr, "baseColorFactor");
		for (int c = 0; c < 3; c++)
			mt->kd[c] = srgb(jp_number(jp_at(f, (size_t)c), 1));
		const char *mode = jp_string(jp_get(m, "alphaMode"));
		if (mode && !strcmp(mode, "BLEND"))
			mt->d = (float)jp_number(jp_at(f, 3), 1);
		mt->unlit = jp_get(jp_get(m, "extensions"), "KHR_materials_unlit") != NULL;
		const struct jp_value *tex = jp_get(jp_get(pbr, "baseColorTexture"), "index");
		if (!tex)
			continue;
		const struct jp_value *source = jp_get(item(g, "textures", jp_number(tex, -1)), "source");
		if (!source)
			continue;
		const struct jp_value *img = item(g, "images", jp_number(source, -1));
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
			const unsigned char *p = view_bytes(g, jp_number(jp_get(img, "bufferView"), -1), &size, &stride);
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

/* One shape: (mesh, target, weight) binds. */
struct bind { int mesh, target; double weight; };
struct shape_binds { struct bind b[64]; int n; };

static void add_bind(struct shape_binds *s, int mesh, int target, double weight)
{
	if (s->n < 64 && mesh >= 0 && target >= 0)
		s->b[s->n++] = (struct bind){ mesh, target, weight };
}

/* Targets named name in any mesh (extras.targetNames of the mesh or its
 * first primitive). */
static void binds_by_target_name(struct gltf *g, const char *name, struct shape_binds *s)
{
	const struct jp_value *meshes = jp_get(g->root, "meshes");
	for (size_t m = 0; meshes && m < meshes->count; m++) {
		const struct jp_value *mesh = jp_at(meshes, m);
		const struct jp_value *names = jp_get(jp_get(mesh, "extras"), "targetNames");
		if (!names)
			names = jp_get(jp_get(jp_at(jp_get(mesh, "primitives"), 0), "extras"), "targetNames");
		for (size_t t = 0; names && t < names->count; t++) {
			const char *tn = jp_string(jp_at(names, t));
			if (tn && !strcmp(tn, name))
				add_bind(s, (int)m, (int)t, 1);
		}
	}
}

/* VRM 1.0 expressions.preset.NAME / VRM 0.x blendShapeGroups presetName. */
static void binds_by_vrm(struct gltf *g, const char *vrm1, const char *vrm0, struct shape_binds *s)
{
	const struct jp_value *ext = jp_get(g->root, "extensions");
	const struct jp_value *e1 = jp_get(jp_get(jp_get(jp_get(ext, "VRMC_vrm"), "expressions"), "preset"), vrm1);
	const struct jp_value *binds = jp_get(e1, "morphTargetBinds");
	for (size_t i = 0; binds && i < binds->count; i++) {
		const struct jp_value *b = jp_at(binds, i);
		const struct jp_value *node = jp_get(item(g, "nodes", jp_number(jp_get(b, "node"), -1)), "mesh");
		add_bind(s, (int)jp_number(node, -1), (int)jp_number(jp_get(b, "index"), -1), jp_number(jp_get(b, "weight"), 1));
	}
	const struct jp_value *groups = jp_get(jp_get(jp_get(ext, "VRM"), "blendShapeMaster"), "blendShapeGroups");
	for (size_t i = 0; vrm0 && groups && i < groups->count; i++) {
		const struct jp_value *grp = jp_at(groups, i);
		const char *preset = jp_string(jp_get(grp, "presetName"));
		if (!preset || strcmp(preset, vrm0))
			continue;
		const struct jp_value *bl = jp_get(grp, "binds");
		for (size_t k = 0; bl && k < bl->count; k++) {
			const struct jp_value *b = jp_at(bl, k);
			add_bind(s, (int)jp_number(jp_get(b, "mesh"), -1), (int)jp_number(jp_get(b, "index"), -1),
			         jp_number(jp_get(b, "weight"), 100) / 100);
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

void gltf_load_character(struct character *ch, const char *path)
{
	struct gltf g;
	open_gltf(&g, path);
	struct walk w = { &g, NULL, 0, 0 };
	static const double id[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
	const struct jp_value *scenes = jp_get(g.root, "scenes");
	const struct jp_value *scene = jp_at(scenes, (size_t)jp_number(jp_get(g.root, "scene"), 0));
	const struct jp_value *roots = jp_get(scene, "nodes");
	if (roots)
		for (size_t i = 0; i < roots->count; i++)
			visit(&w, jp_number(jp_at(roots, i), -1), id, 0);
	else   /* no scene: every mesh once, untransformed */
		for (size_t i = 0; jp_get(g.root, "meshes") && i < jp_get(g.root, "meshes")->count; i++) {
			GROW(w.inst, w.cap, w.count + 1);
			w.inst[w.count] = (struct instance){ (int)i, -1, { 0 }, 0 };
			memcpy(w.inst[w.count++].m, id, sizeof id);
		}
	load_materials(&g, ch);
	size_t default_material = ch->materials.count - 1;

	/* the neutral: every triangle primitive of every instance */
	struct obj_mesh *mesh = &ch->neutral;
	memset(mesh, 0, sizeof *mesh);
	mesh->path = xstrdup(path);
	bool all_normals = true;
	for (size_t k = 0; k < w.count; k++) {
		struct instance *in = &w.inst[k];
		in->first_vertex = mesh->npositions;
		const struct jp_value *prims = jp_get(item(&g, "meshes", in->mesh), "primitives");
		for (size_t p = 0; prims && p < prims->count; p++) {
			const struct jp_value *prim = jp_at(prims, p), *attr = jp_get(prim, "attributes");
			if (jp_number(jp_get(prim, "mode"), 4) != 4 || !jp_get(attr, "POSITION"))
				continue;
			size_t n, nn = 0, nt = 0, ni;
			float *pos = read_accessor(&g, jp_number(jp_get(attr, "POSITION"), -1), 3, &n);
			float *nrm = jp_get(attr, "NORMAL") ? read_accessor(&g, jp_number(jp_get(attr, "NORMAL"), -1), 3, &nn) : NULL;
			float *uv = jp_get(attr, "TEXCOORD_0") ? read_accessor(&g, jp_number(jp_get(attr, "TEXCOORD_0"), -1), 2, &nt) : NULL;
			float *idx = jp_get(prim, "indices") ? read_accessor(&g, jp_number(jp_get(prim, "indices"), -1), 1, &ni) : NULL;
			if (!idx)
				ni = n;
			all_normals &= nrm && nn == n;
			size_t base = mesh->npositions;
			GROW(mesh->positions, mesh->cap_p, 3 * (base + n));
			GROW(mesh->normals, mesh->cap_n, 3 * (base + n));
			GROW(mesh->texcoords, mesh->cap_t, 2 * (base + n));
			for (size_t v = 0; v < n; v++) {
				const double *m = in->m;
				const float *x = pos + 3 * v;
				for (int r = 0; r < 3; r++) {
					mesh->positions[3 * (base + v) + r] = (float)(m[r] * x[0] + m[4 + r] * x[1] + m[8 + r] * x[2] + m[12 + r]);
					/* normals: the linear part (uniform scale assumed), renormalised later */
					mesh->normals[3 * (base + v) + r] = nrm && v < nn
						? (float)(m[r] * nrm[3 * v] + m[4 + r] * nrm[3 * v + 1] + m[8 + r] * nrm[3 * v + 2]) : 0;
				}
				mesh->texcoords[2 * (base + v)] = uv && v < nt ? uv[2 * v] : 0;
				mesh->texcoords[2 * (base + v) + 1] = uv && v < nt ? 1 - uv[2 * v + 1] : 0;
			}
			mesh->npositions = mesh->nnormals = mesh->ntexcoords = base + n;
			double mat = jp_number(jp_get(prim, "material"), -1);
			int material = mat >= 0 && mat < (double)default_material ? (int)mat : (int)default_material;
			for (size_t t = 0; t + 2 < ni; t += 3) {
				GROW(mesh->corners, mesh->cap_c, 3 * (mesh->ntriangles + 1));
				GROW(mesh->tri_material, mesh->cap_m, mesh->ntriangles + 1);
				for (int c = 0; c < 3; c++) {
					size_t v = idx ? (size_t)idx[t + (size_t)c] : t + (size_t)c;
					if (v >= n)
						die_input(path, 0, "meshes[%d]: an index (%zu) beyond its %zu vertices", in->mesh, v, n);
					int vi = (int)(base + v);
					mesh->corners[3 * mesh->ntriangles + (size_t)c] = (struct obj_corner){ vi, vi, vi };
				}
				mesh->tri_material[mesh->ntriangles++] = material;
			}
			free(pos); free(nrm); free(uv); free(idx);
		}
	}
	if (!mesh->npositions || !mesh->ntriangles)
		die_input(path, 0, "empty mesh: %zu vertices, %zu triangles", mesh->npositions, mesh->ntriangles);
	mesh->nmaterials = ch->materials.count;
	mesh->materials = xmalloc(sizeof(char *) * mesh->nmaterials);
	ch->material_of = xmalloc(sizeof(int) * mesh->nmaterials);
	for (size_t i = 0; i < mesh->nmaterials; i++) {
		mesh->materials[i] = xstrdup(ch->materials.items[i].name);
		ch->material_of[i] = (int)i;
	}
	if (all_normals) {
		ch->corner_normals = xmalloc(sizeof(float) * 9 * mesh->ntriangles);
		for (size_t c = 0; c < 3 * mesh->ntriangles; c++) {
			float *o = ch->corner_normals + 3 * c;
			const float *n = mesh->normals + 3 * mesh->corners[c].v;
			float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
			for (int i = 0; i < 3; i++)
				o[i] = len > 0 ? n[i] / len : (i == 2);
		}
	} else
		ch->corner_normals = mesh_smooth_corner_normals(mesh, mesh->positions);

	/* the shapes: binds summed over the instances of their meshes */
	size_t nv = mesh->npositions;
	float *pos = xmalloc(sizeof(float) * 3 * nv), *vn = xmalloc(sizeof(float) * 3 * nv);
	float *cn = xmalloc(sizeof(float) * 9 * mesh->ntriangles);
	for (size_t s = 0; s < sizeof shape_names / sizeof shape_names[0]; s++) {
		const struct shape_name *sn = &shape_names[s];
		struct shape_binds b = { .n = 0 };
		binds_by_vrm(&g, sn->vrm1, sn->vrm0, &b);
		for (int k = 0; !b.n && sn->names[k]; k++)
			binds_by_target_name(&g, sn->names[k], &b);
		if (!b.n) {
			if (sn->required)
				die_input(path, 0, "no mouth shape for the vowel %s (a morph target or VRM expression named %s, %s or %s)",
				          sn->ours, sn->vrm1, sn->names[1], sn->ours);
			continue;
		}
		memcpy(pos, mesh->positions, sizeof(float) * 3 * nv);
		memset(vn, 0, sizeof(float) * 3 * nv);
		bool have_normals = true;
		for (int j = 0; j < b.n; j++)
			for (size_t k = 0; k < w.count; k++) {
				struct instance *in = &w.inst[k];
				if (in->mesh != b.b[j].mesh)
					continue;
				const struct jp_value *prims = jp_get(item(&g, "meshes", in->mesh), "primitives");
				size_t base = in->first_vertex;
				for (size_t p = 0; prims && p < prims->count; p++) {
					const struct jp_value *prim = jp_at(prims, p);
					if (jp_number(jp_get(prim, "mode"), 4) != 4 || !jp_get(jp_get(prim, "attributes"), "POSITION"))
						continue;
					size_t n, dn = 0;
					float *x = read_accessor(&g, jp_number(jp_get(jp_get(prim, "attributes"), "POSITION"), -1), 3, &n);
					free(x);
					const struct jp_value *target = jp_at(jp_get(prim, "targets"), (size_t)b.b[j].target);
					if (target && jp_get(target, "POSITION")) {
						float *d = read_accessor(&g, jp_number(jp_get(target, "POSITION"), -1), 3, &dn);
						float *dnrm = jp_get(target, "NORMAL") ? read_accessor(&g, jp_number(jp_get(target, "NORMAL"), -1), 3, &dn) : NULL;
						have_normals &= dnrm != NULL;
						const double *m = in->m;
						float wt = (float)b.b[j].weight;
						for (size_t v = 0; v < n && v < dn; v++)
							for (int r = 0; r < 3; r++) {
								pos[3 * (base + v) + r] += wt * (float)(m[r] * d[3 * v] + m[4 + r] * d[3 * v + 1] + m[8 + r] * d[3 * v + 2]);
								if (dnrm)
									vn[3 * (base + v) + r] += wt * (float)(m[r] * dnrm[3 * v] + m[4 + r] * dnrm[3 * v + 1] + m[8 + r] * dnrm[3 * v + 2]);
							}
						free(d);
						free(dnrm);
					}
					base += n;
				}
			}
		/* normals: the file's differences when it has them and the neutral's
		 * normals came from the file too, else smooth normals of the shape */
		const float *corner = all_normals ? ch->corner_normals : NULL;   /* unchanged normals */
		if (all_normals && have_normals) {
			for (size_t c = 0; c < 3 * mesh->ntriangles; c++)
				for (int i = 0; i < 3; i++)
					cn[3 * c + i] = ch->corner_normals[3 * c + i] + vn[3 * mesh->corners[c].v + i];
			corner = cn;
		}
		character_add_shape(ch, sn->ours, path, pos, nv, corner);
		if (sn->required)
			ch->nmouth = ch->nshapes;
	}
	free(pos); free(vn); free(cn);
	free(w.inst);
	close_gltf(&g);
}
