/* head.h - the head: a unit sphere deformed into a cartoon head (big
 * cranium, tapering jaw, small pointed chin, a little nose), meshed in rings
 * around the mouth so that the skin runs without a seam over the lips into
 * the mouth cavity; and a height field of the face for the parts laid on it
 * (eyes, brows, blush).  Head units: the cranium's radius is about 1. */
#ifndef MKCHAR_HEAD_H
#define MKCHAR_HEAD_H

#include <stddef.h>

#include "design.h"
#include "mesh.h"

struct head_frame {
	vec3 a, U, V;      /* mouth direction on the sphere, its right and up */
	vec3 M;            /* the closed mouth's centre on the face */
	double Wm;         /* the mouth's half width on the face */
};

void head_frame_init(struct head_frame *f, const struct spec *s);
/* Sphere direction at longitude lon (0 = front, +x = right) and latitude. */
vec3 head_dir(double lon, double lat);
/* The head surface in direction d (unit), nose included. */
vec3 head_point(const struct spec *s, vec3 d);
/* Head, lips and mouth cavity (one closed surface), teeth and tongue. */
void head_build(struct mesh *m, const struct spec *s, const struct pose *p,
                const struct head_frame *f);

/* Height of the face seen from the front: z of the surface at (x, y). */
struct facez {
	double x0, y0, cell;
	int n;
	int *start, *items;       /* triangles per cell */
	double *tri;              /* 9 doubles per triangle */
};
void facez_build(struct facez *fz, const struct mesh *m, size_t t0, size_t t1);
double facez_at(const struct facez *fz, double x, double y);
void facez_free(struct facez *fz);

#endif
