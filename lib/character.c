/* character.c - loading character folders (see character.h). */
#include "character.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "die.h"
#include "textin.h"

char *path_join(const char *dir, const char *file)
{
	if (file[0] == '/')
		return xstrdup(file);
	size_t n = strlen(dir) + strlen(file) + 2;
	char *p = xmalloc(n);
	snprintf(p, n, "%s/%s", dir, file);
	return p;
}

static void load_mesh(struct obj_mesh *m, const char *path)
{
	obj_read(m, path);
	if (!m->npositions || !m->ntriangles)
		die_input(path, 0, "empty mesh: %zu vertices, %zu faces", m->npositions, m->ntriangles);
}

static void add_shape(struct character *ch, const char *name, const char *file)
{
	if (ch->nshapes == MAX_SHAPES)
		die_input(ch->conf.path, 0, "more than %d shapes", MAX_SHAPES);
	if (strlen(name) >= SHAPE_NAME_MAX || !*name)
		die_input(ch->conf.path, 0, "bad shape name '%s'", name);
	if (character_shape_index(ch, name) >= 0)
		die_input(ch->conf.path, 0, "shape '%s' is named twice", name);
	int s = ch->nshapes++;
	strcpy(ch->shape_names[s], name);
	ch->shape_paths[s] = path_join(ch->dir, file);
	struct obj_mesh target;
	load_mesh(&target, ch->shape_paths[s]);
	if (target.npositions != ch->neutral.npositions)
		die_input(ch->shape_paths[s], 0, "%zu vertices, but %s has %zu: a shape must have the neutral mesh's vertices in the same order",
		          target.npositions, ch->neutral.path, ch->neutral.npositions);
	size_t n = 3 * target.npositions;
	ch->deltas[s] = xmalloc(sizeof(float) * n);
	for (size_t i = 0; i < n; i++)
		ch->deltas[s][i] = target.positions[i] - ch->neutral.positions[i];
	obj_free(&target);
}

void character_load(struct character *ch, const char *dir)
{
	memset(ch, 0, sizeof *ch);
	struct stat st;
	if (stat(dir, &st) != 0)
		die_input(dir, 0, "no such character folder: %s", strerror(errno));
	if (!S_ISDIR(st.st_mode))
		die_input(dir, 0, "not a character folder (a character is a directory with character.conf and OBJ meshes)");
	ch->dir = xstrdup(dir);
	char *conf_path = path_join(dir, "character.conf");
	conf_read(&ch->conf, conf_path, true);
	free(conf_path);

	const char *name = conf_get(&ch->conf, "name");
	if (name)
		ch->name = xstrdup(name);
	else {
		const char *slash = strrchr(dir, '/');
		ch->name = xstrdup(slash && slash[1] ? slash + 1 : dir);
	}
	const char *neutral = conf_get(&ch->conf, "neutral");
	char *neutral_path = path_join(dir, neutral ? neutral : "neutral.obj");
	load_mesh(&ch->neutral, neutral_path);
	free(neutral_path);

	const char *shapes = conf_get(&ch->conf, "shapes");
	char *list = xstrdup(shapes ? shapes : "A=a.obj I=i.obj U=u.obj E=e.obj O=o.obj");
	char *f[MAX_SHAPES + 2];
	int n = split_fields(list, f, MAX_SHAPES + 1);
	if (n > MAX_SHAPES)
		die_input(ch->conf.path, 0, "more than %d shapes", MAX_SHAPES);
	for (int i = 0; i < n; i++) {
		char *eq = strchr(f[i], '=');
		if (!eq || eq == f[i] || !eq[1])
			die_input(ch->conf.path, 0, "shapes: '%s' is not NAME=FILE", f[i]);
		*eq = '\0';
		add_shape(ch, f[i], eq + 1);
	}
	free(list);

	ch->cut = conf_get_double(&ch->conf, "cut", 10, 0, 100);
	ch->power = conf_get_double(&ch->conf, "power", 30, 0, 100);
	ch->decay = conf_get_double(&ch->conf, "decay", 30, 0, 100);
	const char *table = conf_get(&ch->conf, "visemes");
	if (table)
		ch->viseme_table = path_join(dir, table);
}

void character_free(struct character *ch)
{
	for (int s = 0; s < ch->nshapes; s++) {
		free(ch->deltas[s]);
		free(ch->shape_paths[s]);
	}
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

void character_gram(const struct character *ch, const struct key_seq *keys, double *G)
{
	int n = keys->nshapes;
	int idx[MAX_SHAPES];
	for (int i = 0; i < n; i++) {
		idx[i] = character_shape_index(ch, keys->shapes[i]);
		if (idx[i] < 0)
			die_input(ch->dir, 0, "character '%s' has no shape '%s' (the key stream's shapes must all be in character.conf's 'shapes')",
			          ch->name, keys->shapes[i]);
	}
	size_t nv = ch->neutral.npositions;
	for (int i = 0; i < n; i++)
		for (int j = i; j < n; j++) {
			const float *a = ch->deltas[idx[i]], *b = ch->deltas[idx[j]];
			double sum = 0;
			for (size_t v = 0; v < 3 * nv; v++)
				sum += (double)a[v] * b[v];
			G[i * n + j] = G[j * n + i] = sum;
		}
}
