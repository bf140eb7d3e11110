/* output.h - all-or-nothing output: a stream is built in memory and reaches
 * its destination only when it is complete, so no program ever leaves a
 * half-valid stream on stdout or a half-written file under the user's name.
 * Files are written to a temporary name beside the target and renamed.
 * Outputs too large for memory are built in a spool file instead.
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

/* For an output too large to build in memory (an hour of audio): a spool,
 * an unlinked temporary file in $TMPDIR (else /tmp), open for reading and
 * writing (dies, exit 1, when none can be made); once it is complete,
 * write_spool_atomic writes its bytes from the start to path as
 * write_file_atomic does.  The spool vanishes when it is closed or the
 * program ends. */
int spool_open(void);
void write_spool_atomic(const char *path, int fd);

#endif
