/* mapfile.h - a whole file in memory, read-only, for readers of binary
 * model files: mapped when it can be (no copy, and no first touch of
 * fresh memory, which costs more than the parsing on some machines),
 * read into a buffer otherwise (pipes, special files).
 */
#ifndef IFACE_MAPFILE_H
#define IFACE_MAPFILE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

struct mapfile {
	const unsigned char *data;
	size_t size;
	bool mapped;         /* munmap, not free, in mapfile_close */
};

/* False (errno set) when path cannot be opened or read.  A mapped file's
 * pages are read in at once (the reader goes through all of it). */
bool mapfile_open(struct mapfile *m, const char *path);
/* The same for a file of which a reader touches a few places (a bisected
 * dictionary): a mapped file's pages are read only when touched. */
bool mapfile_open_sparse(struct mapfile *m, const char *path);
/* The same as mapfile_open, asking for the mapping at address at (0: none):
 * a compiled image whose pointers were written for that address is used
 * as it lies there (asr/hmmimage.h).  Never replaces a mapping that is
 * there already; m->data says where it went. */
bool mapfile_open_at(struct mapfile *m, const char *path, uintptr_t at);
void mapfile_close(struct mapfile *m);
/* Whether the file at path begins with the n bytes of magic (false when
 * it cannot be read): how the model readers recognise their files. */
bool file_has_magic(const char *path, const char *magic, size_t n);
/* The first n bytes of the file at path into buf: false when it cannot be
 * read or is shorter. */
bool file_read_head(const char *path, void *buf, size_t n);

#endif
