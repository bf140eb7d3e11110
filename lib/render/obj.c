/* obj.c - Wavefront OBJ reader (see obj.h). */
#include "render/obj.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/textin.h"

static void read_floats(struct textin *in, char **f, int n, int want, int optional, float *out, const char *what)
{
	if (n - 1 < want || n - 1 > want + optional)
		die_input(in->name, in->line, "'%s' needs %d numbers, got %d", what, want, n - 1);
	for (int i = 0; i < want; i++) {
		double d;
		if (!parse_double(f[i + 1], &d))
			die_input(in->name, in->line, "'%s' has a bad number '%s'", what, f[i + 1]);
		if (!(fabs(d) <= MESH_COORD_MAX))
			die_input(in->name, in->line, "'%s': %s is beyond the largest coordinate, %g", what, f[i + 1], MESH_COORD_MAX);
		out[i] = (float)d;
	}
}

/* One index of a face corner: 1-based, or negative counting from the end. */
static int resolve_index(struct textin *in, const char *tok, size_t count, const char *what)
{
	long v;
	if (!parse_long(tok, &v) || v == 0)
		die_input(in->name, in->line, "bad %s index '%s' in a face", what, tok);
	long idx = v > 0 ? v - 1 : (long)count + v;
	if (idx < 0 || (size_t)idx >= count)
		die_input(in->name, in->line, "face refers to %s %ld, but only %zu are defined so far", what, v, count);
	return (int)idx;
}

static struct obj_corner parse_corner(struct textin *in, struct obj_mesh *m, char *tok)
{
	struct obj_corner c = { -1, -1, -1 };
	char *parts[3] = { tok, NULL, NULL };
	char *s1 = strchr(tok, '/');
	if (s1) {
		*s1 = '\0';
		parts[1] = s1 + 1;
		char *s2 = strchr(parts[1], '/');
		if (s2) {
			*s2 = '\0';
			parts[2] = s2 + 1;
		}
	}
	c.v = resolve_index(in, parts[0], m->npositions, "vertex");
	if (parts[1] && *parts[1])
		c.vt = resolve_index(in, parts[1], m->ntexcoords, "texture coordinate");
	if (parts[2] && *parts[2])
		c.vn = resolve_index(in, parts[2], m->nnormals, "normal");
	return c;
}

static int material_index(struct obj_mesh *m, const char *name)
{
	for (size_t i = 0; i < m->nmaterials; i++)
		if (!strcmp(m->materials[i], name))
			return (int)i;
	GROW(m->materials, m->cap_mat, m->nmaterials + 1);
	m->materials[m->nmaterials] = xstrdup(name);
	return (int)m->nmaterials++;
}

static void read_obj(struct obj_mesh *m, const char *path, bool faces)
{
	memset(m, 0, sizeof *m);
	m->path = xstrdup(path);
	struct textin in;
	textin_open(&in, path);
	int material = -1;
	char *line;
	char *f[64];
	struct obj_corner poly[61];
	while ((line = textin_next(&in))) {
		int n = split_fields_uncommented(line, f, 63);
		if (n <= 0)
			continue;
		if (!strcmp(f[0], "v")) {
			GROW(m->positions, m->cap_p, 3 * (m->npositions + 1));
			/* "v x y z [w]" or with vertex colours "v x y z r g b" */
			if (n == 7)
				n = 4;
			read_floats(&in, f, n, 3, 1, m->positions + 3 * m->npositions, "v");
			m->npositions++;
		} else if (!strcmp(f[0], "vt")) {
			GROW(m->texcoords, m->cap_t, 2 * (m->ntexcoords + 1));
			read_floats(&in, f, n, n == 2 ? 1 : 2, 1, m->texcoords + 2 * m->ntexcoords, "vt");
			if (n == 2)
				m->texcoords[2 * m->ntexcoords + 1] = 0;
			m->ntexcoords++;
		} else if (!strcmp(f[0], "vn")) {
			GROW(m->normals, m->cap_n, 3 * (m->nnormals + 1));
			read_floats(&in, f, n, 3, 0, m->normals + 3 * m->nnormals, "vn");
			m->nnormals++;
		} else if (!strcmp(f[0], "f") && !faces) {
			if (n < 4)
				die_input(in.name, in.line, "a face needs at least 3 corners, got %d", n - 1);
			m->ntriangles += (size_t)n - 3;
		} else if (!strcmp(f[0], "f")) {
			if (n < 4)
				die_input(in.name, in.line, "a face needs at least 3 corners, got %d", n - 1);
			if (n > 61)
				die_input(in.name, in.line, "a face with more than 60 corners");
			for (int i = 1; i < n; i++)
				poly[i - 1] = parse_corner(&in, m, f[i]);
			for (int i = 1; i + 1 < n - 1; i++) {
				GROW(m->corners, m->cap_c, 3 * (m->ntriangles + 1));
				GROW(m->tri_material, m->cap_m, m->ntriangles + 1);
				m->corners[3 * m->ntriangles] = poly[0];
				m->corners[3 * m->ntriangles + 1] = poly[i];
				m->corners[3 * m->ntriangles + 2] = poly[i + 1];
				m->tri_material[m->ntriangles++] = material;
			}
		} else if (!strcmp(f[0], "usemtl")) {
			if (n < 2)
				die_input(in.name, in.line, "'usemtl' names no material");
			material = material_index(m, f[1]);
		} else if (!strcmp(f[0], "mtllib")) {
			if (n < 2)
				die_input(in.name, in.line, "'mtllib' names no file");
			if (!m->mtllib)
				m->mtllib = xstrdup(f[1]);
		}
		/* o, g, s, l, p and the rest do not change the geometry we use */
	}
	textin_close(&in);
}

void obj_read(struct obj_mesh *m, const char *path)
{
	read_obj(m, path, true);
}

void obj_read_vertices(struct obj_mesh *m, const char *path)
{
	read_obj(m, path, false);
}

void obj_free(struct obj_mesh *m)
{
	free(m->path);
	free(m->positions);
	free(m->texcoords);
	free(m->normals);
	free(m->corners);
	free(m->tri_material);
	for (size_t i = 0; i < m->nmaterials; i++)
		free(m->materials[i]);
	free(m->materials);
	free(m->mtllib);
	memset(m, 0, sizeof *m);
}
