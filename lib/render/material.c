/* material.c - MTL materials (see material.h). */
#include "render/material.h"

#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/path.h"
#include "util/textin.h"

struct material *material_add(struct material_set *set, const char *name)
{
	GROW(set->items, set->cap, set->count + 1);
	struct material *m = &set->items[set->count++];
	memset(m, 0, sizeof *m);
	m->name = xstrdup(name);
	m->kd[0] = m->kd[1] = m->kd[2] = 0.8f;
	m->d = 1;
	return m;
}

int material_find(const struct material_set *set, const char *name)
{
	for (size_t i = 0; i < set->count; i++)
		if (!strcmp(set->items[i].name, name))
			return (int)i;
	return -1;
}

/* the most fields a statement may have: map_Kd takes options before its
 * file name (-s U V W -o U V W -bm B -clamp on ...) */
enum { MTL_FIELDS_MAX = 64 };

static float number(struct textin *in, const char *key, const char *tok, double min, double max)
{
	double v;
	if (!tok || !parse_double(tok, &v))
		die_input(in->name, in->line, "'%s' needs a number", key);
	if (v < min || v > max)
		die_input(in->name, in->line, "%s: %g is outside [%g, %g]", key, v, min, max);
	return (float)v;
}

void mtl_read(struct material_set *set, const char *path)
{
	struct textin in;
	textin_open(&in, path);
	char *dir = xstrdup(path);
	char *slash = strrchr(dir, '/');
	if (slash)
		*slash = '\0';
	else
		strcpy(dir, ".");
	struct material *m = NULL;
	char *line, *f[MTL_FIELDS_MAX];
	while ((line = textin_next(&in))) {
		int n = split_fields_uncommented(line, f, MTL_FIELDS_MAX);
		if (n <= 0)
			continue;
		/* (more than the array holds: f[n - 1] below must be a field) */
		if (n > MTL_FIELDS_MAX)
			die_input(in.name, in.line, "more than %d fields", MTL_FIELDS_MAX);
		if (!strcmp(f[0], "newmtl")) {
			if (n < 2)
				die_input(in.name, in.line, "'newmtl' names no material");
			m = material_add(set, f[1]);
			continue;
		}
		if (!m)
			continue;   /* statements before the first newmtl */
		if (!strcmp(f[0], "Kd")) {
			if (n != 4 && n != 2)
				die_input(in.name, in.line, "'Kd' needs 3 numbers");
			for (int i = 0; i < 3; i++)
				m->kd[i] = number(&in, "Kd", f[n == 4 ? i + 1 : 1], 0, 1);
		} else if (!strcmp(f[0], "d")) {
			m->d = number(&in, "d", n > 1 ? f[n - 1] : NULL, 0, 1);
		} else if (!strcmp(f[0], "Tr")) {
			m->d = 1 - number(&in, "Tr", n > 1 ? f[1] : NULL, 0, 1);
		} else if (!strcmp(f[0], "illum")) {
			m->unlit = number(&in, "illum", n > 1 ? f[1] : NULL, 0, 10) == 0;
		} else if (!strcmp(f[0], "map_Kd")) {
			if (n < 2)
				die_input(in.name, in.line, "'map_Kd' names no file");
			free(m->texture);
			/* options such as -s 1 1 1 come before the file name */
			m->texture = path_join(dir, f[n - 1]);
		}
	}
	textin_close(&in);
	free(dir);
}

void material_set_free(struct material_set *set)
{
	for (size_t i = 0; i < set->count; i++) {
		free(set->items[i].name);
		free(set->items[i].texture);
		free(set->items[i].texture_data);
	}
	free(set->items);
	memset(set, 0, sizeof *set);
}
