/* mediafile.c - the check of FFmpeg's output files before they are renamed
 * into place (render/mediafile.h): files made here box by box, whole and
 * cut in the places a full disk cuts them. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "render/mediafile.h"

static char path[] = "/tmp/iface-mediafile-XXXXXX";

static void put(const void *data, size_t n)
{
	FILE *f = fopen(path, "wb");
	fwrite(data, 1, n, f);
	fclose(f);
}

static size_t box(unsigned char *out, const char *type, size_t payload)
{
	size_t n = 8 + payload;
	out[0] = (unsigned char)(n >> 24), out[1] = (unsigned char)(n >> 16), out[2] = (unsigned char)(n >> 8), out[3] = (unsigned char)n;
	memcpy(out + 4, type, 4);
	memset(out + 8, 0, payload);
	return n;
}

int main(void)
{
	int fd = mkstemp(path);
	close(fd);
	unsigned char mp4[256];
	size_t n = box(mp4, "ftyp", 12);
	n += box(mp4 + n, "moov", 40);
	n += box(mp4 + n, "free", 0);
	size_t mdat = n;
	n += box(mp4 + n, "mdat", 100);
	put(mp4, n);
	CHECK("mediafile: whole mp4", mediafile_incomplete(path, "mp4") == NULL);
	put(mp4, n - 1);
	CHECK("mediafile: mp4 cut inside its mdat", mediafile_incomplete(path, "mp4") != NULL);
	put(mp4, mdat + 4);
	CHECK("mediafile: mp4 cut inside a box header", mediafile_incomplete(path, "mov") != NULL);
	unsigned char no_moov[256];
	size_t k = box(no_moov, "ftyp", 12);
	k += box(no_moov + k, "mdat", 100);
	put(no_moov, k);
	CHECK("mediafile: mp4 without its moov (the trailer)", mediafile_incomplete(path, "mp4") != NULL);
	put(mp4, 0);
	CHECK("mediafile: empty", mediafile_incomplete(path, "mp4") != NULL);

	/* EBML header (4 bytes of payload), Segment of 6 bytes */
	unsigned char mkv[] = { 0x1A, 0x45, 0xDF, 0xA3, 0x84, 1, 2, 3, 4, 0x18, 0x53, 0x80, 0x67, 0x86, 0, 0, 0, 0, 0, 0 };
	put(mkv, sizeof mkv);
	CHECK("mediafile: whole mkv", mediafile_incomplete(path, "matroska") == NULL);
	put(mkv, sizeof mkv - 2);
	CHECK("mediafile: mkv cut inside its Segment", mediafile_incomplete(path, "matroska") != NULL);
	mkv[13] = 0xFF;   /* the size FFmpeg writes until it seeks back at the end */
	put(mkv, sizeof mkv);
	CHECK("mediafile: mkv whose Segment size was never written", mediafile_incomplete(path, "matroska") != NULL);
	put(mp4, n);
	CHECK("mediafile: an mp4 is not a mkv", mediafile_incomplete(path, "matroska") != NULL);
	unlink(path);
	return CHECK_DONE();
}
