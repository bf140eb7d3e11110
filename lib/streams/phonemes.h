/* phonemes.h - the phoneme stream "# iface-phonemes 1" (iface-align's output,
 * iface-visemes' input), documented in man/iface-formats.5.
 *
 *   # iface-phonemes 1
 *   # model=monophone warp=1.00 loglik=-1234.5
 *   0.000 0.240 silB -12.34
 *
 * The reader also takes Julius segmentation-kit / WaveSurfer .lab files,
 * Audacity label tracks (tab-separated; spectral "\" lines skipped) and HTK
 * label files (times as integers in 100 ns units), all "start end phone".
 */
#ifndef IFACE_PHONEMES_H
#define IFACE_PHONEMES_H

#include <stdbool.h>
#include <stdio.h>

#include "streams/meta.h"

#define PHONE_NAME_MAX 16

struct phone {
	double start, end;        /* seconds */
	char name[PHONE_NAME_MAX];
	double score;             /* per-phone score; valid when has_score */
	bool has_score;
	long line;                /* line of the input it came from (0: made up) */
};

/* A word of the transcript over the phones that say it.  In the stream, a
 * comment line "# word START END TEXT" (seconds; TEXT is the rest of the
 * line), written before the word's first phone; readers that know nothing
 * of words skip it as a comment. */
struct word {
	double start, end;
	char *text;
	long line;
};

struct phone_seq {
	struct phone *phones;
	size_t count, cap;
	struct word *words;       /* in time order, not overlapping; may be none */
	size_t word_count, word_cap;
	char **meta;              /* "key=value" provenance lines, in order */
	size_t meta_count, meta_cap;
	char *source;             /* name of the input, for messages */
};

/* Read a phoneme stream in any accepted format; dies with file:line on
 * malformed input (empty, decreasing or overlapping times, bad numbers). */
void phonemes_read(struct phone_seq *seq, const char *path);
/* Write "# iface-phonemes 1", the meta lines, and one line per phone, each
 * word line before the first phone that starts at or after the word. */
void phonemes_write(FILE *out, const struct phone_seq *seq);

void phonemes_init(struct phone_seq *seq);
void phonemes_add(struct phone_seq *seq, double start, double end, const char *name);
void phonemes_add_meta(struct phone_seq *seq, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
void phonemes_add_word(struct phone_seq *seq, double start, double end, const char *text);
void phonemes_free(struct phone_seq *seq);

#endif
