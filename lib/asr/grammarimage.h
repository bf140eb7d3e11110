/* grammarimage.h - the compiled image of free mode's grammar (iface-mkmodel
 * MORA-BIGRAM): the phone_grammar that phonegrammar.h builds from a mora
 * n-gram file, written out as it lies in memory, so that iface-align
 * --free maps it instead of parsing the 3.9 MB text and building the
 * grammar at every start (~130 ms of CPU, the most of free mode's
 * start-up; man/iface-mkmodel.1).
 *
 * Format (man/iface-formats.5, "Grammar image"): a header of fixed size
 * (magic "IFACEGRM", version, the byte order and type sizes of the machine
 * that wrote it, the id of the grammar builder that made it, the
 * grammar's scalars and counts, each section's offset and length, the
 * source's name, size, time and hash, a hash of the sections and one of
 * the header), then the sections, each aligned to 64 bytes: the units,
 * the log-probabilities, the probabilities, the start probabilities, and
 * with a trigram the pair table, the pairs, their followers and the
 * followers' probabilities.  Native byte order and type sizes.
 *
 * The builder's id (phone_grammar_builder_id) changes with the source of
 * the builder, so an image made by another version of iface-mkmodel is
 * refused rather than read as if this one had built it.  Reading checks
 * the header, every section against the file, the hashes, every index
 * against its table and every probability for NaN, so that a truncated
 * or corrupt image is refused with one line (exit 2) and never read out
 * of bounds; an image whose source lies where it was compiled from must
 * still match it (size and time, the hash when the time differs).
 */
#ifndef IFACE_GRAMMARIMAGE_H
#define IFACE_GRAMMARIMAGE_H

#include <stdbool.h>
#include <stddef.h>

#include "asr/phonegrammar.h"

#define GRAMMARIMAGE_SUFFIX ".ifgram"

/* True when the file starts with the grammar image's magic. */
bool grammarimage_sniff(const char *path);
/* Parse the mora n-gram file at source, build its grammar and write it as
 * an image at out (atomically). */
void grammarimage_compile(const char *source, const char *out);
/* Set the hashes in the header of an image of size bytes from its bytes
 * (the content's, then the header's): the writer's last step, and how the
 * fuzz harness reaches the checks behind the hashes.  An image too short
 * to have them is left as it is. */
void grammarimage_seal(unsigned char *img, size_t size);
/* Free mode's grammar from path: a grammar image; else the image beside
 * the n-gram file path (GRAMMARIMAGE_SUFFIX) when there is one, which must
 * have been compiled from it; else the file parsed and built.  Dies with
 * one line, exit 2, on a bad file or image. */
void grammarimage_load(struct phone_grammar *g, const char *path);
/* Whether the image's source (found beside it, or at the name it
 * records) is still the file it was compiled from, hashed: true, or false
 * with why in msg (one line).  Dies on a bad image. */
bool grammarimage_check(const char *path, char *msg, size_t msg_size);

#endif
