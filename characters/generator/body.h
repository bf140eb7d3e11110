/* body.h - everything below and beside the face: ears, neck, shoulders and
 * chest in clothes (a collar, a ribbon bow, buttons). */
#ifndef MKCHAR_BODY_H
#define MKCHAR_BODY_H

#include "design.h"
#include "mesh.h"

void body_build(struct mesh *m, const struct spec *s);

#endif
