/* binhmm.h - reader of Julius' binary HMM files (.binhmm, made by Julius'
 * mkbinhmm), into the in-memory set of hmm.h.
 *
 * The format, as Julius 4 writes it (libsent/src/hmminfo/write_binhmm.c):
 * all numbers big-endian; strings NUL-terminated; the header "JBINHMM\n"
 * (version 1) or "JBINHMMV2" followed by a qualifier string ("_P" embedded
 * analysis parameters, "_V" variances stored inverted, "_M" mixture PDFs
 * stored as macros); then the options (stream count, 50 stream sizes,
 * vector size, covariance, duration and parameter kinds: shorts), the
 * tied-mixture flag (1 byte) and the largest mixture count (int), then the
 * tables in this order, each "count (uint32), entries": transition
 * matrices (name, n, n*n log10 floats), variances (name, len, floats),
 * gaussians (name, len, mean floats, variance id, gconst), stream weights
 * (only with several streams), tied-mixture codebooks (name, size, gaussian
 * ids), mixture PDFs (macro form only), states (name, per stream a PDF:
 * count (short, -1 = a codebook id follows) and gaussian ids, then the
 * natural-log weights), and finally the HMMs (name, n, state ids, trans id).
 * An id equal to the table's size means "none" (a pruned component).
 */
#ifndef IFACE_BINHMM_H
#define IFACE_BINHMM_H

#include <stdbool.h>

#include "asr/hmm.h"

/* True if the file starts like a binhmm (for choosing a reader). */
bool binhmm_sniff(const char *path);
/* Read path into set (hmm_init'ed here, hmm_finish'ed).  A file that is
 * not a binhmm, truncated or inconsistent dies with one line, exit 2. */
void binhmm_read(struct hmm_set *set, const char *path);

#endif
