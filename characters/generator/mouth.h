/* mouth.h - how the mouth moves: the displacement of the skin around the
 * lips for a pose (jaw drop, upper lip, spread, pucker, smile), the cavity
 * behind the lips, and the teeth and tongue inside it. */
#ifndef MKCHAR_MOUTH_H
#define MKCHAR_MOUTH_H

#include "head.h"

/* Move a skin point P that lies at angular distance d from the lip edge, at
 * angle phi around the mouth (0 = right corner, pi/2 = upper lip). */
vec3 mouth_deform(const struct spec *s, const struct pose *p, const struct head_frame *f,
                  vec3 P, double d, double phi);
/* A point of the cavity at depth t (0 = lip edge E, 1 = back of the mouth). */
vec3 mouth_cavity(const struct spec *s, const struct pose *p, const struct head_frame *f,
                  vec3 E, double t, double phi);
void mouth_teeth_tongue(struct mesh *m, const struct spec *s, const struct pose *p,
                        const struct head_frame *f, int res);

#endif
