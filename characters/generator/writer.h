/* writer.h - a character folder on disk: one OBJ per pose (same vertices,
 * same faces), the material library, and character.conf (the keys that
 * lib/character.h and iface-render read). */
#ifndef MKCHAR_WRITER_H
#define MKCHAR_WRITER_H

#include "figure.h"

/* Write dir/neutral.obj, the shapes, the expressions, dir/NAME.mtl and
 * dir/character.conf, each atomically; dir is created if missing. */
void writer_character(const char *dir, const struct figure *md);

#endif
