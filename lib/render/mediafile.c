/* mediafile.c - completeness of FFmpeg's output files (see mediafile.h). */
#include "render/mediafile.h"

#include <fcntl.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static uint64_t be(const unsigned char *p, int n)
{
	uint64_t v = 0;
	for (int i = 0; i < n; i++)
		v = v << 8 | p[i];
	return v;
}

static const char *isobmff(int fd, uint64_t size)
{
	bool moov = false, mdat = false;
	for (uint64_t off = 0; off < size;) {
		unsigned char h[16];
		if (size - off < 8 || pread(fd, h, 8, (off_t)off) != 8)
			return "a box is cut off";
		uint64_t len = be(h, 4), head = 8;
		if (len == 1) {
			if (size - off < 16 || pread(fd, h + 8, 8, (off_t)off + 8) != 8)
				return "a box is cut off";
			len = be(h + 8, 8);
			head = 16;
		} else if (len == 0)
			len = size - off;
		if (len < head || len > size - off)
			return "a box runs past the end of the file";
		moov |= !memcmp(h + 4, "moov", 4);
		mdat |= !memcmp(h + 4, "mdat", 4);
		off += len;
	}
	return !moov ? "it has no moov box (the index written last)" : !mdat ? "it has no media data" : NULL;
}

/* An EBML variable-length number at *off (its length marker kept when
 * id): false when it is cut off or malformed. */
static bool vint(int fd, uint64_t size, uint64_t *off, bool id, uint64_t *value, bool *unknown)
{
	unsigned char b[8];
	if (*off >= size || pread(fd, b, 1, (off_t)*off) != 1 || !b[0])
		return false;
	int n = 1;
	while (!(b[0] & (0x80 >> (n - 1))))
		n++;
	if ((uint64_t)n > size - *off || (n > 1 && pread(fd, b + 1, (size_t)n - 1, (off_t)*off + 1) != n - 1))
		return false;
	uint64_t v = id ? b[0] : b[0] & (0xffu >> n);
	bool ones = v == (0xffu >> n);
	for (int i = 1; i < n; i++) {
		v = v << 8 | b[i];
		ones &= b[i] == 0xff;
	}
	*off += (uint64_t)n;
	*value = v;
	if (unknown)
		*unknown = !id && ones;
	return true;
}

static const char *matroska(int fd, uint64_t size)
{
	uint64_t off = 0, id, len;
	bool unknown;
	if (!vint(fd, size, &off, true, &id, NULL) || id != 0x1A45DFA3 || !vint(fd, size, &off, false, &len, &unknown) ||
	    unknown || len > size - off)
		return "it does not start with an EBML header";
	off += len;
	if (!vint(fd, size, &off, true, &id, NULL) || id != 0x18538067 || !vint(fd, size, &off, false, &len, &unknown))
		return "it has no Segment";
	if (unknown)
		return "the Segment's size was never written";
	return len == size - off ? NULL : "the Segment's size is not the rest of the file";
}

const char *mediafile_incomplete(const char *path, const char *format)
{
	int fd = open(path, O_RDONLY);
	struct stat st;
	if (fd < 0 || fstat(fd, &st) != 0) {
		if (fd >= 0)
			close(fd);
		return "it cannot be read back";
	}
	const char *why = st.st_size == 0 ? "it is empty"
	                : !strcmp(format, "matroska") ? matroska(fd, (uint64_t)st.st_size)
	                : isobmff(fd, (uint64_t)st.st_size);
	close(fd);
	return why;
}
