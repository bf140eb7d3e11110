/* hmmimage.h - the compiled image of an acoustic model (iface-mkmodel):
 * the in-memory set of hmm.h written out as it lies in memory, with its
 * logical names already sorted, so that iface-align maps the file instead
 * of parsing a binhmm and a text list (the segmentation kit's triphone
 * model: ~30 ms to parse its 2.9 MB binhmm and 21,424 logicalTri lines,
 * well under a millisecond to map; man/iface-mkmodel.1).
 *
 * Format (version 3, man/iface-formats.5): a header of fixed size (magic
 * "IFACEHMM", version, the byte order and type sizes of the machine that
 * wrote it, the set's scalars and counts, each section's offset and
 * length, the sources' names with their size and 64-bit hash, a hash of
 * the gaussians' parameters and one of the rest, the link base and the
 * tables' layout), then the sections, each aligned to 64 bytes: the
 * gaussians (gconst, blocked means and inverse variances), the states,
 * their components (a tied state whose components are its codebook's
 * gaussians points at the codebook's list: the triphone image is 3.6 MB,
 * not 4.2), the codebooks, the blocks each state and codebook computes,
 * the transition matrices, the HMMs, the logical names (name offset and
 * model, sorted by name) and a pool of NUL-terminated names.  Native byte
 * order and type sizes: an image from a machine of another kind is refused
 * (compile it there).
 *
 * The states, transition matrices and HMMs are hmm.h's structs as they lie
 * in memory, their pointers written for the image mapped at its link base
 * (an address of 4 GiB slots far above where Linux puts anything on its
 * own, picked by the model's hash).  Mapped there, the set uses them in
 * place: no table is built at start-up, so none of its ~100 fresh pages is
 * touched (on this project's virtual machine a first touch of a page costs
 * 5-20 us: building them was 1.2 of the 1.9 ms of the triphone load).
 * Mapped elsewhere (the address taken: two copies of one image), they are
 * copied with their pointers moved.  A new pointer field in those structs
 * must be linked in hmmimage_write and relinked in hmmimage_read; the
 * layout recorded (their sizes and offsets) refuses images of another.
 *
 * Reading checks the header, every section against the file, the hashes
 * (0.3 ms for the triphone image's 3.6 MB) and every index and name
 * offset against its table, so that a truncated or corrupt image is
 * refused with one line (exit 2) and never read out of bounds.  The sources' sizes, modification times and
 * hashes are recorded: at start-up an image whose source lies where it
 * was compiled from must still match it (size and time, the hash when the
 * time differs), or it is refused; hmmimage_check hashes them always
 * (iface-mkmodel --check, make models).
 */
#ifndef IFACE_HMMIMAGE_H
#define IFACE_HMMIMAGE_H

#include <stdbool.h>
#include <stdint.h>

/* The lowest link base (hmmimage.c: 1024 slots of 4 GiB from here); a
 * system whose address space does not reach it (a 39-bit AArch64 kernel)
 * always relocates. */
#define HMMIMAGE_LINK_REGION 0x200000000000ull

#include "asr/hmm.h"

#define HMMIMAGE_SUFFIX ".ifhmm"

/* True when the file starts with the image's magic. */
bool hmmimage_sniff(const char *path);
/* Write the finished set (read from model_path, its logical names from
 * list_path or NULL) as an image at out (atomically). */
void hmmimage_write(const struct hmm_set *set, const char *model_path, const char *list_path, const char *out);
/* Set the hashes in the header of an image of size bytes from its bytes,
 * the table's and the header's (the gaussians' is left as it is: only it
 * guards their values): the writer's last step, and how the fuzz harness
 * reaches the checks behind the hashes.  An image too short to have them
 * is left as it is. */
void hmmimage_seal(unsigned char *img, size_t size);
/* Map an image into set (dies with one line, exit 2, on a bad one). */
void hmmimage_read(struct hmm_set *set, const char *path);
/* Unmap a set's image, and free its tables when they were copied (not
 * used in place): hmm_free's part for a mapped set. */
void hmmimage_close(struct hmm_set *set);
/* Refuse (one line, exit 2) a mapped image whose sources, where they lie,
 * are no longer the files it was compiled from; with want_model, also one
 * compiled from another model than that (the image found beside it). */
void hmmimage_verify_sources(const struct hmm_set *set, const char *path, const char *want_model);
/* path with its extension (after the last '/') replaced by
 * HMMIMAGE_SUFFIX, malloc'd: where a model's compiled image lies. */
char *hmmimage_path_for(const char *model_path);
/* Whether the image's sources (found beside it, or at the names it
 * records) are still the files it was compiled from: true, or false with
 * why in msg (one line). */
bool hmmimage_check(const char *path, char *msg, size_t msg_size);

#endif
