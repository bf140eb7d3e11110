/* binread.c - a bounds-checked cursor over a binary file (see binread.h). */
#include "util/binread.h"

#include <stdlib.h>
#include <string.h>

#include "util/die.h"

void binread_init(struct binread *r, const void *data, size_t size, const char *path, bool big_endian)
{
	memset(r, 0, sizeof *r);
	r->data = data;
	r->size = size;
	r->path = path;
	r->big_endian = big_endian;
}

bool binread_host_big_endian(void)
{
	const uint16_t one = 1;
	unsigned char first;
	memcpy(&first, &one, 1);
	return first == 0;
}

size_t binread_left(const struct binread *r) { return r->size - r->pos; }

void binread_corrupt(const struct binread *r, const char *why)
{
	if (r->fail)
		r->fail(r, why);
	die_input(r->path, 0, "truncated or corrupt file (%s)", why);
}

const unsigned char *binread_bytes(struct binread *r, size_t n)
{
	if (binread_left(r) < n)
		binread_corrupt(r, "unexpected end of file");
	const unsigned char *p = r->data + r->pos;
	r->pos += n;
	return p;
}

uint16_t binread_u16(struct binread *r)
{
	const unsigned char *p = binread_bytes(r, 2);
	return r->big_endian ? (uint16_t)(p[0] << 8 | p[1]) : (uint16_t)(p[1] << 8 | p[0]);
}

uint32_t binread_u32(struct binread *r)
{
	const unsigned char *p = binread_bytes(r, 4);
	if (r->big_endian)
		return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
	return (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
}

float binread_f32(struct binread *r)
{
	uint32_t u = binread_u32(r);
	float f;
	memcpy(&f, &u, sizeof f);
	return f;
}
