/* htkmmf.h - reader of HTK master macro files (MMF, text form; HTK book
 * ch. 7), into the in-memory set of hmm.h.
 *
 * Understood: ~o global options (<VECSIZE>, the parameter kind such as
 * <MFCC_E_D_N_Z>, <DIAGC>, <STREAMINFO> with one stream, <NULLD>), ~v
 * variance, ~u mean, ~m mixture component (a gaussian), ~s state, ~t
 * transition matrix and ~h HMM macros, and inside an HMM <BEGINHMM>
 * <NUMSTATES> n, <STATE> i with [<NUMMIXES> m] then <MIXTURE> k w and a
 * gaussian (<MEAN> n ..., <VARIANCE> n ... or ~v/~u references, optional
 * <GCONST>) or a single gaussian without <MIXTURE>, or a ~s/~m reference;
 * <TRANSP> n (linear probabilities) or ~t; <ENDHMM>.  Keywords are
 * case-insensitive.  Not supported (an error naming the line): full or
 * other covariances, several streams, tied mixtures (<TMIX>), duration
 * models, binary MMFs.
 */
#ifndef IFACE_HTKMMF_H
#define IFACE_HTKMMF_H

#include <stdio.h>

#include "asr/hmm.h"

/* Read path into set (hmm_init'ed here, hmm_finish'ed); dies with
 * "prog: path:line: what is wrong" (exit 2). */
void htkmmf_read(struct hmm_set *set, const char *path);
/* Write set as an MMF (one ~o, a ~t per matrix, a ~s per state, a ~h per
 * physical HMM): converts Julius binhmm models for HTK, and lets the tests
 * read back what a binhmm holds. */
void htkmmf_write(const struct hmm_set *set, FILE *out);

#endif
