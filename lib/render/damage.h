/* damage.h - which part of the picture can change between two frames of a
 * character, and which triangles can cover it: only the triangles that
 * touch a vertex moved (or re-lit) by a shape whose weight changed, so
 * iface-render redraws only the rectangle around their old and new places
 * (the mouth, the eyelids when blinking), keeps the rest of the previous
 * picture, which is the same pixel for pixel, and sends the GPU only the
 * triangles that reach into that rectangle.  Everything is computed on the
 * CPU from the model's differences and the camera.
 */
#ifndef IFACE_DAMAGE_H
#define IFACE_DAMAGE_H

#include <stddef.h>

#include "render/model.h"

struct damage;

enum damage_kind { DAMAGE_NONE, DAMAGE_RECT, DAMAGE_ALL };

/* Index, per shape, the vertices of every triangle that one of the shape's
 * non-zero differences (position or normal) touches, and project the
 * neutral through the column-major view-projection matrix vp onto a
 * width x height viewport.  margin: pixels that drawing may reach beyond a
 * triangle (the outlines' width, rounding). */
struct damage *damage_new(const struct model *m, const float *vp, int width, int height, double margin);
/* Where pictures drawn with weights a and b (m->nshapes each) can differ:
 * DAMAGE_NONE (nowhere), DAMAGE_RECT with rect = x0, y0, x1, y1 in window
 * pixels (origin bottom-left, x1 and y1 exclusive, grown by the margin), or
 * DAMAGE_ALL when a moved vertex is behind the eye. */
enum damage_kind damage_rect(struct damage *d, const float *a, const float *b, int rect[4]);
/* The triangles that can draw into rect with weights w, in the model's
 * order: their indices go to out (room for m->nindices); per material
 * group, where they start in out and how many (m->ngroups each); *outlined:
 * how many of them come from the model's outlined range.  Returns the
 * number of indices. */
size_t damage_cull(struct damage *d, const float *w, const int rect[4], unsigned *out, size_t *group_first,
                   size_t *group_count, size_t *outlined);
void damage_free(struct damage *d);

#endif
