/* character.h - a character folder (characters/NAME/): character.conf, a
 * neutral mesh and one target mesh per mouth shape with the same vertices in
 * the same order (neutral.obj, a.obj i.obj u.obj e.obj o.obj by default).
 * Used by iface-stylize (the mouth-speed metric G, stylize defaults) and
 * iface-render (geometry, look).
 *
 * character.conf keys read here:
 *   name NAME                  shown in messages
 *   neutral FILE               default neutral.obj
 *   shapes A=a.obj I=i.obj ... mouth shapes, default the five vowels
 *   cut PCT  power PCT  decay PCT   stylize defaults (paper: 10 30 30)
 *   visemes FILE               a viseme table replacing the default one
 */
#ifndef IFACE_CHARACTER_H
#define IFACE_CHARACTER_H

#include "conf.h"
#include "keys.h"
#include "obj.h"

struct character {
	char *dir;
	char *name;
	struct conf conf;
	struct obj_mesh neutral;
	int nshapes;
	char shape_names[MAX_SHAPES][SHAPE_NAME_MAX];
	char *shape_paths[MAX_SHAPES];
	float *deltas[MAX_SHAPES];   /* target - neutral, xyz per vertex */
	double cut, power, decay;    /* percent */
	char *viseme_table;          /* full path, or NULL for the default */
};

/* Load dir; dies naming the file and the problem (a missing folder, an empty
 * mesh, vertex counts that differ between neutral and a shape). */
void character_load(struct character *ch, const char *dir);
void character_free(struct character *ch);
/* Index of the shape called name, or -1. */
int character_shape_index(const struct character *ch, const char *name);
/* G[i][j] = sum over vertices of d_i . d_j for the key stream's shapes, in
 * its order (G is nshapes x nshapes, row-major); dies if the character lacks
 * one of them. */
void character_gram(const struct character *ch, const struct key_seq *keys, double *G);
/* Join dir and a relative file name (absolute names are kept). */
char *path_join(const char *dir, const char *file);

#endif
