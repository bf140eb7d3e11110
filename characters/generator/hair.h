/* hair.h - anime hair: a cap over the cranium down to a hairline, and
 * locks (flat pointed tubes swept along curves that follow the skull and
 * then fall with gravity): bangs, side locks, long back hair or short
 * spikes, and an "ahoge" strand on top. */
#ifndef MKCHAR_HAIR_H
#define MKCHAR_HAIR_H

#include "design.h"
#include "mesh.h"

void hair_build(struct mesh *m, const struct spec *s);

#endif
