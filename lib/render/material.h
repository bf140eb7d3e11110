/* material.h - surface materials of a character: the Wavefront MTL file an
 * OBJ names with mtllib (newmtl, Kd, d, map_Kd, illum), or glTF's
 * pbrMetallicRoughness base colour.  The renderer uses the diffuse colour
 * (times the texture when there is one), the opacity, and illum 0 ("colour
 * only": no light ramp, e.g. eye highlights).
 */
#ifndef IFACE_MATERIAL_H
#define IFACE_MATERIAL_H

#include <stdbool.h>
#include <stddef.h>

struct material {
	char *name;
	float kd[3];          /* diffuse colour, linear 0..1 (default 0.8) */
	float d;              /* opacity (default 1) */
	bool unlit;           /* illum 0 */
	char *texture;        /* full path of map_Kd, or NULL */
	/* an embedded texture (glTF): encoded image bytes, or NULL */
	unsigned char *texture_data;
	size_t texture_size;
};

struct material_set {
	struct material *items;
	size_t count, cap;
};

/* Read an MTL file into set (appending); texture paths are made relative to
 * the MTL's folder.  Dies with file:line on malformed lines. */
void mtl_read(struct material_set *set, const char *path);
/* Index of the material called name, or -1. */
int material_find(const struct material_set *set, const char *name);
/* Append a material with the defaults; returns it. */
struct material *material_add(struct material_set *set, const char *name);
void material_set_free(struct material_set *set);

#endif
