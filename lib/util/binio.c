/* binio.c - little-endian writers (see binio.h). */
#include "util/binio.h"

#include <string.h>

void put_u32le(FILE *out, uint32_t v)
{
	unsigned char b[4] = { v & 0xff, (v >> 8) & 0xff, (v >> 16) & 0xff, v >> 24 };
	fwrite(b, 1, 4, out);
}

void put_f32le(FILE *out, float v)
{
	uint32_t u;
	memcpy(&u, &v, 4);
	put_u32le(out, u);
}

void put_padded(FILE *out, const void *s, size_t n, size_t size)
{
	if (n > size)
		n = size;
	fwrite(s, 1, n, out);
	for (; n < size; n++)
		fputc(0, out);
}
