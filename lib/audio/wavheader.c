/* wavheader.c - a WAV's header lengths made true, and its header read
 * from memory (see wavheader.h). */
#include "audio/wavheader.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "util/die.h"
#include "util/reason.h"

static uint32_t get_u32le(const unsigned char *p)
{
	return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static unsigned get_u16le(const unsigned char *p)
{
	return (unsigned)p[0] | (unsigned)p[1] << 8;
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

bool wav_header_parse(const unsigned char *data, size_t size, struct wav_header *h, char *why, size_t why_size)
{
	memset(h, 0, sizeof *h);
	if (size < 12 || memcmp(data, "RIFF", 4) || memcmp(data + 8, "WAVE", 4))
		return reason(why, why_size, "not a WAV file: no RIFF/WAVE header");
	bool have_fmt = false;
	size_t pos = 12;
	while (pos + 8 <= size) {
		const unsigned char *c = data + pos;
		uint32_t len = get_u32le(c + 4);
		size_t body = pos + 8, left = size - body;
		if (!memcmp(c, "fmt ", 4)) {
			if (len < 16)
				return reason(why, why_size, "malformed WAV: its fmt chunk is %u bytes, not 16 or more", (unsigned)len);
			if (left < 16)
				return reason(why, why_size, "malformed WAV: the file ends inside its fmt chunk");
			h->format = (int)get_u16le(c + 8);
			h->channels = (int)get_u16le(c + 10);
			h->rate = (int)get_u32le(c + 12);
			h->bits = (int)get_u16le(c + 22);
			/* WAVE_FORMAT_EXTENSIBLE: the sub-format GUID's first two bytes */
			if (h->format == 0xFFFE && len >= 40 && left >= 40)
				h->format = (int)get_u16le(c + 32);
			have_fmt = true;
		} else if (!memcmp(c, "data", 4)) {
			if (!have_fmt)
				return reason(why, why_size, "malformed WAV: the data chunk comes before the fmt chunk");
			if (h->channels < 1 || h->bits < 8 || h->rate < 1)
				return reason(why, why_size, "malformed WAV: %d channels of %d bits at %d Hz",
				            h->channels, h->bits, h->rate);
			size_t n = len == 0 || len > left ? left : len;   /* a streamed WAV: to the end */
			size_t frame = (size_t)h->channels * (size_t)((h->bits + 7) / 8);
			h->data_offset = body;
			h->data_size = n / frame * frame;
			h->seconds = (double)(h->data_size / frame) / h->rate;
			return true;
		}
		if (len > left)
			break;
		pos = body + len + (len & 1);
	}
	return reason(why, why_size, have_fmt ? "malformed WAV: no data chunk" : "malformed WAV: no fmt chunk");
}
