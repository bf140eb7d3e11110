/* character_load.c - loading a character: a folder with character.conf and
 * OBJ meshes, or one glTF/VRM file (see character_load.h). */
#include "render/character_load.h"

#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include <math.h>

#include "render/gltf.h"
#include "util/datadir.h"
#include "util/die.h"
#include "util/path.h"
#include "util/textin.h"

static void load_mesh(struct obj_mesh *m, const char *path, bool faces)
{
	if (faces)
		obj_read(m, path);
	else
		obj_read_vertices(m, path);
	if (!m->npositions || !m->ntriangles)
		die_input(path, 0, "empty mesh: %zu vertices, %zu faces", m->npositions, m->ntriangles);
}

static int cmp_edge(const void *a, const void *b)
{
	const unsigned long long *x = a, *y = b;
	return *x < *y ? -1 : *x > *y;
}

/* An edge shared by more than two faces cannot be drawn with one outline and
 * one inside: reject it (open borders and separate parts are fine). */
static void check_manifold(const struct obj_mesh *m)
{
	size_t n = 3 * m->ntriangles;
	unsigned long long *e = xmalloc(n * sizeof *e);
	for (size_t t = 0; t < m->ntriangles; t++)
		for (int k = 0; k < 3; k++) {
			unsigned long long a = (unsigned)m->corners[3 * t + k].v;
			unsigned long long b = (unsigned)m->corners[3 * t + (k + 1) % 3].v;
			e[3 * t + k] = a < b ? a << 32 | b : b << 32 | a;
		}
	qsort(e, n, sizeof *e, cmp_edge);
	for (size_t i = 0; i < n;) {
		size_t j = i;
		while (j < n && e[j] == e[i])
			j++;
		if (j - i > 2)
			die_input(m->path, 0, "non-manifold mesh: the edge between vertices %llu and %llu belongs to %zu faces",
			          (e[i] >> 32) + 1, (e[i] & 0xffffffffu) + 1, j - i);
		i = j;
	}
	free(e);
}

/* The mesh's own normals per corner when every corner has one, else NULL. */
static float *obj_corner_normals(const struct obj_mesh *m)
{
	for (size_t c = 0; c < 3 * m->ntriangles; c++)
		if (m->corners[c].vn < 0)
			return NULL;
	float *cn = xmalloc(sizeof(float) * 9 * m->ntriangles);
	for (size_t c = 0; c < 3 * m->ntriangles; c++) {
		const float *n = m->normals + 3 * m->corners[c].vn;
		float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
		for (int i = 0; i < 3; i++)
			cn[3 * c + i] = len > 0 ? n[i] / len : (i == 2);
	}
	return cn;
}

/* A blendshape target to load: NAME=FILE of character.conf. */
struct shape_file {
	char *name, *path;
	struct obj_mesh mesh;
};

struct shape_loads {
	struct shape_file *files;
	int n, next;
	bool faces;
	pthread_mutex_t lock;
};

/* Parse target files until none is left (several threads at once). */
static void *parse_targets(void *arg)
{
	struct shape_loads *j = arg;
	for (;;) {
		pthread_mutex_lock(&j->lock);
		int i = j->next++;
		pthread_mutex_unlock(&j->lock);
		if (i >= j->n)
			return NULL;
		load_mesh(&j->files[i].mesh, j->files[i].path, j->faces);
	}
}

/* Parse the targets in two threads (the OBJ text is most of a character's
 * load time), then add them in the order of character.conf. */
static void add_shapes(struct character *ch, struct shape_file *files, int n)
{
	/* a target's faces matter only for its own normals (the neutral has
	 * "vn"); else its normals come from the neutral's faces */
	struct shape_loads j = { files, n, 0, ch->neutral.nnormals > 0, PTHREAD_MUTEX_INITIALIZER };
	pthread_t helper;
	bool helped = n > 1 && pthread_create(&helper, NULL, parse_targets, &j) == 0;
	parse_targets(&j);
	if (helped)
		pthread_join(helper, NULL);
	for (int i = 0; i < n; i++) {
		struct obj_mesh *target = &files[i].mesh;
		float *cn = NULL;
		if (target->ntriangles == ch->neutral.ntriangles && ch->neutral.nnormals)
			cn = obj_corner_normals(target);
		character_add_shape(ch, files[i].name, files[i].path, target->positions, target->npositions, cn);
		free(cn);
		obj_free(target);
		free(files[i].name);
		free(files[i].path);
	}
}

/* "NAME=FILE NAME=FILE ...": append to files[*n] (room for MAX_SHAPES). */
static void add_shape_list(struct character *ch, const char *key, const char *value, struct shape_file *files,
                           int *nfiles)
{
	char *list = xstrdup(value);
	char *f[MAX_SHAPES + 2];
	int n = split_fields(list, f, MAX_SHAPES + 1);
	if (n > MAX_SHAPES || *nfiles + n > MAX_SHAPES)
		die_input(ch->conf.path, 0, "more than %d shapes", MAX_SHAPES);
	for (int i = 0; i < n; i++) {
		char *eq = strchr(f[i], '=');
		if (!eq || eq == f[i] || !eq[1])
			die_input(ch->conf.path, 0, "%s: '%s' is not NAME=FILE", key, f[i]);
		*eq = '\0';
		struct shape_file *sf = &files[(*nfiles)++];
		sf->name = xstrdup(f[i]);
		sf->path = path_join(ch->dir, eq + 1);
	}
	free(list);
}

/* Materials of the neutral OBJ, from its mtllib; unknown ones get the
 * default grey with a warning. */
static void load_materials(struct character *ch)
{
	struct obj_mesh *m = &ch->neutral;
	if (m->mtllib) {
		char *dir = path_dirname(m->path);
		char *mtl = path_join(dir, m->mtllib);
		if (access(mtl, R_OK) == 0)
			mtl_read(&ch->materials, mtl);
		else
			warn("%s: cannot read the material library %s: %s; using plain colours", m->path, mtl, strerror(errno));
		free(mtl);
		free(dir);
	}
	ch->material_of = xmalloc(sizeof(int) * (m->nmaterials + 1));
	for (size_t i = 0; i < m->nmaterials; i++) {
		int k = material_find(&ch->materials, m->materials[i]);
		if (k < 0) {
			if (m->mtllib)
				warn("%s: material '%s' is not in %s; using grey", m->path, m->materials[i], m->mtllib);
			material_add(&ch->materials, m->materials[i]);
			k = (int)ch->materials.count - 1;
		}
		ch->material_of[i] = k;
	}
}

static bool is_gltf_name(const char *path)
{
	const char *dot = strrchr(path, '.');
	return dot && (!strcasecmp(dot, ".glb") || !strcasecmp(dot, ".gltf") || !strcasecmp(dot, ".vrm"));
}

static void get_vector(struct conf *c, const char *key, double *out, int n, const double *fallback)
{
	if (!conf_get_doubles(c, key, out, n))
		memcpy(out, fallback, sizeof(double) * n);
}

static void check_range(struct conf *c, const char *key, const double *v, int n, double min, double max)
{
	for (int i = 0; i < n; i++)
		if (!(v[i] >= min && v[i] <= max))
			die_input(c->path, 0, "%s: %g is outside [%g, %g]", key, v[i], min, max);
}

static void read_look(struct character *ch)
{
	struct character_look *l = &ch->look;
	struct conf *c = &ch->conf;
	double cam[7];
	l->has_camera = conf_get_doubles(c, "camera", cam, 7);
	if (l->has_camera) {
		memcpy(l->eye, cam, sizeof l->eye);
		memcpy(l->target, cam + 3, sizeof l->target);
		l->fovy = cam[6];
		check_range(c, "camera field of view", &l->fovy, 1, 1, 170);
		if (l->eye[0] == l->target[0] && l->eye[1] == l->target[1] && l->eye[2] == l->target[2])
			die_input(c->path, 0, "camera: the eye is at the target");
	}
	get_vector(c, "light", l->light, 3, (const double[]){ 0.4, 0.6, 1 });
	if (!l->light[0] && !l->light[1] && !l->light[2])
		die_input(c->path, 0, "light: the direction is zero");
	get_vector(c, "toon", l->toon, 2, (const double[]){ 0.35, 0.65 });
	check_range(c, "toon", l->toon, 2, 0, 1);
	if (l->toon[0] > l->toon[1])
		die_input(c->path, 0, "toon: T1 %g is above T2 %g", l->toon[0], l->toon[1]);
	get_vector(c, "tones", l->tones, 3, (const double[]){ 0.62, 0.86, 1 });
	check_range(c, "tones", l->tones, 3, 0, 4);
	double ol[4];
	get_vector(c, "outline", ol, 4, (const double[]){ 2, 0.16, 0.1, 0.1 });
	check_range(c, "outline width", ol, 1, 0, 100);
	check_range(c, "outline colour", ol + 1, 3, 0, 1);
	l->outline_width = ol[0];
	memcpy(l->outline_rgb, ol + 1, sizeof l->outline_rgb);
	get_vector(c, "background", l->background, 3, (const double[]){ 0.86, 0.9, 0.96 });
	check_range(c, "background", l->background, 3, 0, 1);
	const char *cull = conf_get(c, "cull");
	l->cull = !cull || !strcmp(cull, "on");
	if (cull && strcmp(cull, "on") && strcmp(cull, "off"))
		die_input(c->path, 0, "cull: '%s' is not on or off", cull);
}

static void load_obj_character(struct character *ch, const char *neutral_path, bool with_expressions)
{
	load_mesh(&ch->neutral, neutral_path, true);
	check_manifold(&ch->neutral);
	ch->corner_normals = obj_corner_normals(&ch->neutral);
	if (!ch->corner_normals)
		ch->corner_normals = mesh_smooth_corner_normals(&ch->neutral, ch->neutral.positions);
	load_materials(ch);
	const char *shapes = conf_get(&ch->conf, "shapes");
	struct shape_file files[MAX_SHAPES];
	int n = 0;
	add_shape_list(ch, "shapes", shapes ? shapes : "A=a.obj I=i.obj U=u.obj E=e.obj O=o.obj", files, &n);
	int nmouth = n;
	const char *expressions = with_expressions ? conf_get(&ch->conf, "expressions") : NULL;
	if (expressions)
		add_shape_list(ch, "expressions", expressions, files, &n);
	add_shapes(ch, files, n);
	ch->nmouth = nmouth;
}

/* A bare name that is not a folder here ("woman") names an installed
 * character: characters/NAME in the data directory. */
static const char *resolve_name(const char *dir, char **installed)
{
	*installed = NULL;
	struct stat st;
	if (stat(dir, &st) == 0 || strchr(dir, '/') || !*dir)
		return dir;
	size_t n = strlen("characters/") + strlen(dir) + 1;
	char *rel = xmalloc(n);
	snprintf(rel, n, "characters/%s", dir);
	*installed = data_path(rel);
	free(rel);
	return *installed ? *installed : dir;
}

/* character.conf and the settings read from it; *single_file: dir is a
 * lone glTF/VRM file.  Returns the resolved path (to be freed with
 * *installed). */
static const char *load_settings(struct character *ch, const char *name_or_dir, char **installed, bool *single_file_out)
{
	memset(ch, 0, sizeof *ch);
	const char *dir = resolve_name(name_or_dir, installed);
	struct stat st;
	if (stat(dir, &st) != 0)
		die_input(dir, 0, "no such character folder%s: %s",
		          strchr(dir, '/') ? "" : " (nor an installed character of that name)", strerror(errno));
	bool single_file = S_ISREG(st.st_mode) && is_gltf_name(dir);
	if (!S_ISDIR(st.st_mode) && !single_file)
		die_input(dir, 0, "not a character folder (a character is a directory with character.conf and OBJ meshes, or a .glb/.gltf/.vrm file)");
	char *conf_path;
	if (single_file) {
		ch->dir = path_dirname(dir);
		conf_path = path_join(ch->dir, "character.conf");
		/* a lone model file has no configuration of its own */
		conf_read(&ch->conf, conf_path, true);
		conf_free(&ch->conf);
		ch->conf.path = xstrdup(dir);
	} else {
		ch->dir = xstrdup(dir);
		conf_path = path_join(dir, "character.conf");
		conf_read(&ch->conf, conf_path, true);
	}
	free(conf_path);

	const char *name = conf_get(&ch->conf, "name");
	if (name)
		ch->name = xstrdup(name);
	else {
		const char *base = single_file ? dir : ch->dir;
		size_t len = strlen(base);
		while (len > 1 && base[len - 1] == '/')
			len--;
		const char *slash = memrchr(base, '/', len - 1);
		const char *start = slash ? slash + 1 : base;
		ch->name = strndup(start, (size_t)(base + len - start));
	}
	ch->cut = conf_get_double(&ch->conf, "cut", NAN, 0, 100);
	ch->power = conf_get_double(&ch->conf, "power", NAN, 0, 100);
	ch->decay = conf_get_double(&ch->conf, "decay", NAN, 0, 100);
	ch->lead = conf_get_double(&ch->conf, "lead", NAN, 0, 1000);
	ch->release = conf_get_double(&ch->conf, "release", NAN, 0, 1000);
	const char *table = conf_get(&ch->conf, "visemes");
	if (table)
		ch->viseme_table = path_join(ch->dir, table);
	*single_file_out = single_file;
	return dir;
}

static void load(struct character *ch, const char *name_or_dir, bool with_expressions)
{
	char *installed;
	bool single_file;
	const char *dir = load_settings(ch, name_or_dir, &installed, &single_file);
	const char *neutral = conf_get(&ch->conf, "neutral");
	char *neutral_path = single_file ? xstrdup(dir) : path_join(dir, neutral ? neutral : "neutral.obj");
	if (is_gltf_name(neutral_path))
		gltf_load_character(ch, neutral_path);
	else
		load_obj_character(ch, neutral_path, with_expressions);
	free(neutral_path);
	read_look(ch);
	free(installed);
}

void character_load_settings(struct character *ch, const char *dir)
{
	char *installed;
	bool single_file;
	load_settings(ch, dir, &installed, &single_file);
	free(installed);
}

void character_load(struct character *ch, const char *dir) { load(ch, dir, true); }

void character_load_mouth(struct character *ch, const char *dir) { load(ch, dir, false); }

