/* figure.h - a whole character in every pose: the parts put together, the
 * triangle count fitted exactly to the design's target, and the check that
 * every pose has the neutral mesh's vertices and triangles. */
#ifndef MKCHAR_FIGURE_H
#define MKCHAR_FIGURE_H

#include "design.h"
#include "mesh.h"

#define MAX_POSES 16

struct figure {
	struct spec spec;            /* with the fitted extras */
	struct mesh mesh[MAX_POSES]; /* one per entry of poses[] */
};

void figure_make(struct figure *md, const struct spec *design);
void figure_free(struct figure *md);

#endif
