/* params.h - "--param SHAPE=NAME": the name that another tool gives a key
 * stream shape's weight (a Live2D parameter id, an After Effects slider,
 * a Spine slot), shared by the exports that key weights one by one. */
#ifndef IFACE_PARAMS_H
#define IFACE_PARAMS_H

#include <stddef.h>

#include "streams/keys.h"

struct param_map {
	char shape[MAX_SHAPES][SHAPE_NAME_MAX];
	const char *name[MAX_SHAPES];     /* into the caller's spec */
	size_t count;
};

/* Add "SHAPE=NAME" (spec must outlive the map: an argv string); dies (exit
 * 2) on a malformed one, a shape name too long to be a shape, a repeated
 * shape or name, or too many. */
void param_map_add(struct param_map *m, const char *spec);
/* The name given to shape, or NULL. */
const char *param_map_name(const struct param_map *m, const char *shape);
/* Dies (exit 2) when a mapped shape is not in the key stream (a typo would
 * otherwise go unnoticed); format names the format in the message. */
void param_map_check(const struct param_map *m, const struct key_seq *keys, const char *format);

#endif
