/* params.c - "--param SHAPE=NAME" maps (see params.h). */
#include "export/params.h"

#include <string.h>

#include "util/die.h"

void param_map_add(struct param_map *m, const char *spec)
{
	const char *eq = strchr(spec, '=');
	if (!eq || eq == spec || !eq[1])
		die_usage("--param '%s': expected SHAPE=NAME (e.g. A=ParamA)", spec);
	if (m->count == MAX_SHAPES)
		die_usage("--param: at most %d of them", MAX_SHAPES);
	size_t len = (size_t)(eq - spec);
	if (len >= SHAPE_NAME_MAX)
		die_usage("--param '%s': no shape has a name that long", spec);
	char shape[SHAPE_NAME_MAX];
	memcpy(shape, spec, len);
	shape[len] = '\0';
	if (param_map_name(m, shape))
		die_usage("--param '%s': shape %s is given twice", spec, shape);
	for (size_t i = 0; i < m->count; i++)
		if (!strcmp(m->name[i], eq + 1))
			die_usage("--param '%s': %s is given to shape %s already", spec, eq + 1, m->shape[i]);
	memcpy(m->shape[m->count], shape, SHAPE_NAME_MAX);
	m->name[m->count] = eq + 1;
	m->count++;
}

const char *param_map_name(const struct param_map *m, const char *shape)
{
	for (size_t i = 0; i < m->count; i++)
		if (!strcmp(m->shape[i], shape))
			return m->name[i];
	return NULL;
}

void param_map_check(const struct param_map *m, const struct key_seq *keys, const char *format)
{
	for (size_t i = 0; i < m->count; i++)
		if (keys_shape_index(keys, m->shape[i]) < 0)
			die_input(keys->source, 0,
			          "--param %s=%s: the key stream has no shape %s (--format %s)",
			          m->shape[i], m->name[i], m->shape[i], format);
}
