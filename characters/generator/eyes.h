/* eyes.h - the parts drawn on the face: anime eyes (white, iris with a
 * darker top, pupil, two highlights, a thick upper lash line and a short
 * lower one), brows, cheek blush and the nose's shadow.  Each is a thin sheet laid just above
 * the face (facez), shaped column by column between two curves, so that
 * closing an eye (blink, joy's ^^) only moves the curves: every column
 * collapses onto the line the lids meet on, and the vertex count stays. */
#ifndef MKCHAR_EYES_H
#define MKCHAR_EYES_H

#include "design.h"
#include "head.h"
#include "mesh.h"

void eyes_build(struct mesh *m, const struct spec *s, const struct pose *p, const struct facez *fz);

#endif
