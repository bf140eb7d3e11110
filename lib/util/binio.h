/* binio.h - little-endian binary fields for the binary exports (VMD, GLB),
 * written byte by byte so that the files are the same on every host.
 */
#ifndef IFACE_BINIO_H
#define IFACE_BINIO_H

#include <stdint.h>
#include <stdio.h>

void put_u32le(FILE *out, uint32_t v);
void put_f32le(FILE *out, float v);
/* n bytes of s, zero-padded (or cut) to exactly size bytes. */
void put_padded(FILE *out, const void *s, size_t n, size_t size);

#endif
