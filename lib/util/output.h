/* output.h - all-or-nothing output: a stream is built in memory and reaches
 * its destination only when it is complete, so no program ever leaves a
 * half-valid stream on stdout or a half-written file under the user's name.
 * Files are written to a temporary name beside the target and renamed.
 */
#ifndef IFACE_OUTPUT_H
#define IFACE_OUTPUT_H

#include <stdio.h>

struct output {
	FILE *mem;      /* where the stream is built (open_memstream) */
	char *data;
	size_t size;
	char *path;     /* NULL for standard output */
};

/* path "-" or NULL is standard output. */
void output_open(struct output *out, const char *path);
/* Write everything built so far to the destination; dies on failure
 * (removing the temporary file). */
void output_commit(struct output *out);

/* Write a complete buffer to path atomically (temporary name + rename);
 * path "-" or NULL writes it to standard output. */
void write_file_atomic(const char *path, const void *data, size_t size);

#endif
