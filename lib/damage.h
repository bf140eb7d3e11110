/* damage.h - which part of the picture can change between two frames of a
 * character: only the triangles that touch a vertex moved (or re-lit) by a
 * shape whose weight changed, so iface-render redraws only the rectangle
 * around their old and new places (the mouth, the eyelids when blinking)
 * and keeps the rest of the previous picture, which is the same pixel for
 * pixel.  Everything is computed on the CPU from the model's differences.
 */
#ifndef IFACE_DAMAGE_H
#define IFACE_DAMAGE_H

#include "model.h"

struct damage;

enum damage_kind { DAMAGE_NONE, DAMAGE_RECT, DAMAGE_ALL };

/* Index, per shape, the vertices of every triangle that one of the shape's
 * non-zero differences (position or normal) touches. */
struct damage *damage_new(const struct model *m);
/* Where pictures drawn with weights a and b (m->nshapes each) can differ,
 * through the column-major view-projection matrix vp onto a width x height
 * viewport: DAMAGE_NONE (nowhere), DAMAGE_RECT with rect = x0, y0, x1, y1
 * in window pixels (origin bottom-left, x1 and y1 exclusive, grown by
 * margin pixels for outlines and rounding), or DAMAGE_ALL when a moved
 * vertex is behind the eye. */
enum damage_kind damage_rect(struct damage *d, const float *vp, int width, int height, double margin,
                             const float *a, const float *b, int rect[4]);
void damage_free(struct damage *d);

#endif
