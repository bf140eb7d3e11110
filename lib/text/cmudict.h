/* cmudict.h - English transcripts to ARPAbet phones through the CMU
 * pronouncing dictionary that Debian's pocketsphinx-en-us ships (the one its
 * English acoustic model was trained with), for iface-align --lang en.
 * Phones are ARPAbet without stress (AA AE AH ... ZH), in the same pron
 * structure as g2p.h, "|" for an optional pause.
 */
#ifndef IFACE_CMUDICT_H
#define IFACE_CMUDICT_H

#include <stddef.h>

#include "text/g2p.h"

#define CMUDICT_DEFAULT "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict"

struct cmudict;

/* Open a dictionary in CMUdict's text format ("word PH ON ES" a line,
 * sorted, variants as "word(2)", which are not used: the first
 * pronunciation is).  path NULL: $IFACE_CMUDICT, else CMUDICT_DEFAULT.  Dies with a clear
 * message when it is missing or malformed. */
struct cmudict *cmudict_load(const char *path);
void cmudict_free(struct cmudict *d);
/* The seconds loading took (for start-up reports). */
double cmudict_load_seconds(const struct cmudict *d);

/* The first pronunciation of word (len bytes, any case), as the file
 * writes it (phones separated by blanks, stress digits if the file has
 * them; *plen bytes, not NUL-terminated), or NULL. */
const char *cmudict_lookup(const struct cmudict *d, const char *word, size_t len, size_t *plen);

/* English text (UTF-8, may hold several lines) to ARPAbet, appended to out
 * with the pause rules of g2p_text.  Words are letters, digits and inner
 * apostrophes, hyphens and periods ("don't", "well-known", "u.s."); a
 * hyphenated word the dictionary lacks is read part by part, a number
 * without an entry as English number words (42 -> forty two, up to
 * 999,999,999).  Punctuation, blanks and line breaks are optional pauses.
 * A word not in the dictionary dies with
 * "prog: source:line:col: 'word' is not in the CMU pronouncing dictionary",
 * another character with "unknown character 'X'", exit 2. */
void cmudict_text(const struct cmudict *d, struct pron *out, const char *utf8,
                  const char *source_name, long first_line);

#endif
