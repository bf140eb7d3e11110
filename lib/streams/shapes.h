/* shapes.h - the limits on blendshapes that every layer shares: a key
 * stream carries at most MAX_SHAPES weights (keys.h), a character has at
 * most MAX_SHAPES targets (character.h), and a shape's name (A, I, joy,
 * blink, ...) is shorter than SHAPE_NAME_MAX bytes. */
#ifndef IFACE_SHAPES_H
#define IFACE_SHAPES_H

#define MAX_SHAPES 16
#define SHAPE_NAME_MAX 16

#endif
