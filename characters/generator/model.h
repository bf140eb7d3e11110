/* model.h - a whole character in every pose: the parts put together, the
 * triangle count fitted exactly to the design's target, and the check that
 * every pose has the neutral mesh's vertices and triangles. */
#ifndef MKCHAR_MODEL_H
#define MKCHAR_MODEL_H

#include "design.h"
#include "mesh.h"

#define MAX_POSES 16

struct model {
	struct spec spec;            /* with the fitted extras */
	struct mesh mesh[MAX_POSES]; /* one per entry of poses[] */
};

void model_make(struct model *md, const struct spec *design);
void model_free(struct model *md);

#endif
