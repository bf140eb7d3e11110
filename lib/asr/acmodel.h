/* acmodel.h - load an acoustic model from any file the readers know:
 * Julius binary HMM (binhmm.h), HTK MMF text (htkmmf.h) or a CMU Sphinx
 * model directory (sphinxmodel.h), with its list
 * of logical names (Julius' "logicalTri", HTK's HMMList: "logical
 * [physical]" per line) when one lies beside it or is named, or from its
 * compiled image (hmmimage.h: X.ifhmm, named or found beside X.binhmm
 * when no list is named; make models compiles the installed ones).  The one
 * place that chooses a reader, so iface-align and the benchmarks load
 * models the same way.
 */
#ifndef IFACE_ACMODEL_H
#define IFACE_ACMODEL_H

#include "asr/hmm.h"

/* Load path into set (dies with one line, exit 2, on a bad file).
 * list: the logical-name list, or NULL to use "logicalTri" beside the
 * model when the model's names have contexts ("a-k+i"). */
void acmodel_load(struct hmm_set *set, const char *path, const char *list);
/* The model file itself (.binhmm or HTK MMF, never its image) and its
 * list, as acmodel_load would read them without an image: returns the
 * list read (malloc'd; list or the logicalTri found), or NULL for none. */
char *acmodel_load_source(struct hmm_set *set, const char *path, const char *list);
/* Read a logical list into a loaded set (before hmm_finish's sort is
 * relied on: calls hmm_finish again). */
void acmodel_read_list(struct hmm_set *set, const char *list);

#endif
