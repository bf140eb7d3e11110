/* wavheader.c - a streamed WAV's header lengths made true (see wavheader.h). */
#include "audio/wavheader.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "util/die.h"

static uint32_t get_u32le(const unsigned char *p)
{
	return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static void put_u32le_at(FILE *f, const char *path, long offset, uint32_t v)
{
	unsigned char b[4] = { (unsigned char)v, (unsigned char)(v >> 8), (unsigned char)(v >> 16), (unsigned char)(v >> 24) };
	if (fseek(f, offset, SEEK_SET) != 0 || fwrite(b, 1, 4, f) != 4)
		die_errno("%s: cannot write the WAV header", path);
}

bool wav_fix_length(const char *path)
{
	FILE *f = fopen(path, "r+b");
	if (!f)
		die_errno("%s: cannot open", path);
	if (fseek(f, 0, SEEK_END) != 0)
		die_errno("%s: cannot seek", path);
	long size = ftell(f);
	unsigned char head[12];
	bool fixed = false;
	if (size < 0)
		die_errno("%s: cannot seek", path);
	rewind(f);
	if (size > (long)UINT32_MAX + 8 || fread(head, 1, sizeof head, f) != sizeof head ||
	    memcmp(head, "RIFF", 4) != 0 || memcmp(head + 8, "WAVE", 4) != 0)
		goto done;
	/* the chunks: 4-byte id, 4-byte length, the body padded to even */
	for (long pos = 12; pos + 8 <= size;) {
		unsigned char chunk[8];
		if (fseek(f, pos, SEEK_SET) != 0 || fread(chunk, 1, sizeof chunk, f) != sizeof chunk)
			break;
		uint32_t len = get_u32le(chunk + 4);
		if (memcmp(chunk, "data", 4) == 0) {
			if ((long long)len > (long long)size - pos - 8) {
				put_u32le_at(f, path, pos + 4, (uint32_t)(size - pos - 8));
				put_u32le_at(f, path, 4, (uint32_t)(size - 8));
				fixed = true;
			}
			break;
		}
		pos += 8 + (long)len + (long)(len & 1);
	}
done:
	if (ferror(f))
		die_errno("%s: cannot read", path);
	if (fclose(f) != 0)
		die_errno("%s: cannot write", path);
	return fixed;
}
