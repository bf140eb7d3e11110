/* binread.h - reading a binary file held in memory (util/mapfile.h): a
 * cursor that checks every read against the end of the data and composes
 * numbers in the file's byte order, whatever the host's.  Readers of binary
 * model files (asr/sphinxmodel; asr/binhmm and render/gltf can take it up)
 * share it instead of each counting bytes its own way.  What a short read
 * says is the format's own: the reader gives its message function, which
 * must not return.
 */
#ifndef IFACE_BINREAD_H
#define IFACE_BINREAD_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

struct binread;
/* Dies (never returns) saying why the file cannot be read at r's position. */
typedef void binread_fail_fn(const struct binread *r, const char *why);

struct binread {
	const unsigned char *data;
	size_t size, pos;
	const char *path;          /* for messages */
	bool big_endian;           /* the file's byte order */
	binread_fail_fn *fail;     /* NULL: "PATH: truncated or corrupt file (WHY)", exit 2 */
	void *ctx;                 /* the reader's, for fail */
};

void binread_init(struct binread *r, const void *data, size_t size, const char *path, bool big_endian);
/* True on a big-endian host (a file in that order can be used in place). */
bool binread_host_big_endian(void);
/* Bytes left after the position. */
size_t binread_left(const struct binread *r);
/* Fail with why ("unexpected end of file", ...) at the position. */
_Noreturn void binread_corrupt(const struct binread *r, const char *why);
/* The next n bytes (fails unless there are n), the position moved past them. */
const unsigned char *binread_bytes(struct binread *r, size_t n);
uint16_t binread_u16(struct binread *r);
uint32_t binread_u32(struct binread *r);
/* An IEEE single in the file's byte order. */
float binread_f32(struct binread *r);

#endif
