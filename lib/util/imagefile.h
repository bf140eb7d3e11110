/* imagefile.h - what the compiled images share (the acoustic model's,
 * asr/hmmimage.h, and the free-mode grammar's, asr/grammarimage.h): the
 * hash that guards them and their sources, the record of each source
 * they were compiled from (size, modification time, hash) and the check
 * that a source is still that file, where an image lies beside its
 * source, and the bounds check of a section of a mapped image.
 */
#ifndef IFACE_IMAGEFILE_H
#define IFACE_IMAGEFILE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* A source as an image records it (the layout is part of both formats,
 * man/iface-formats.5). */
struct image_source {
	uint64_t size, hash;
	int64_t mtime_sec, mtime_nsec;   /* when it was compiled: the same size and time need no hash */
	uint32_t name;       /* where the image keeps its name (relative to the image's folder when beside it) */
	uint32_t pad;
};

/* How every image begins. */
struct image_prefix {
	char magic[8];
	uint32_t version, byte_order;   /* byte_order: IMAGE_BYTE_ORDER as the writer's machine stores it */
};
#define IMAGE_BYTE_ORDER 0x01020304u

struct mapfile;
/* Map the image at path (whole, its pages read in) and copy its header
 * (header_size bytes, beginning with an image_prefix, its own 64-bit hash
 * at hash_at, taken as 0 when hashed) into header.  Dies with one line,
 * exit 2, naming the kind ("model", "grammar") when the file cannot be
 * read, is shorter than the header, lacks the magic, its header does not
 * match its hash, or it has another version or byte order.  at: the
 * address to map it at when that is free (mapfile_open_at), 0 anywhere. */
struct mapfile *image_open(const char *path, const char *kind, const char *magic, uint32_t version, void *header,
                           size_t header_size, size_t hash_at, uintptr_t at);
/* "corrupt or truncated KIND image (why): run 'make models' or
 * iface-mkmodel again", exit 2. */
_Noreturn void image_bad(const char *path, const char *kind, const char *why);

/* Refuse the image (image_bad: "WHAT not a number") when v[0..n) holds a
 * NaN. */
void image_check_numbers(const float *v, size_t n, const char *path, const char *kind, const char *what);

/* The 64-bit hash of the images and their sources' bytes: XXH3-64 of
 * libxxhash (the field's fast non-cryptographic hash, vectorised).
 * Detects damage, not tampering. */
uint64_t image_hash(const void *data, size_t n);

/* Record the file at path (read whole and hashed; dies with one line,
 * exit 2, when it cannot be read) for an image to be written at out;
 * returns the name to keep (malloc'd): its base name when it lies in
 * out's folder, else path as given.  src->name is left for the caller. */
char *image_source_record(struct image_source *src, const char *path, const char *out);
/* How a recorded source compares with the file at path: 0 the same, 1
 * another file, -1 unreadable (errno set).  Without thorough, a file of
 * the recorded size and modification time is taken as the same (no hash:
 * start-up stays short); otherwise its bytes are hashed. */
int image_source_differs(const struct image_source *src, const char *path, bool thorough);
/* A recorded source name as a path from here (malloc'd): as recorded
 * when absolute, else in image_path's folder. */
char *image_source_path(const char *name, const char *image_path);

/* path with its extension (after the last '/') replaced by suffix
 * (".ifhmm"), malloc'd: where a source's compiled image lies. */
char *image_path_beside(const char *path, const char *suffix);

/* Whether a section at off of len bytes lies inside an image of size
 * bytes, starts at a multiple of align and, when elem is not 0, holds
 * exactly n entries of elem bytes. */
bool image_section_fits(uint64_t off, uint64_t len, size_t size, size_t align, size_t n, size_t elem);

#endif
