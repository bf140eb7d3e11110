/* mapfile.h - a whole file in memory, read-only, for readers of binary
 * model files: mapped when it can be (no copy, and no first touch of
 * fresh memory, which costs more than the parsing on some machines),
 * read into a buffer otherwise (pipes, special files).
 */
#ifndef IFACE_MAPFILE_H
#define IFACE_MAPFILE_H

#include <stdbool.h>
#include <stddef.h>

struct mapfile {
	const unsigned char *data;
	size_t size;
	bool mapped;         /* munmap, not free, in mapfile_close */
};

/* False (errno set) when path cannot be opened or read. */
bool mapfile_open(struct mapfile *m, const char *path);
void mapfile_close(struct mapfile *m);

#endif
