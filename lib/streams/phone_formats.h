/* phone_formats.h - writers of a phoneme alignment in the formats other
 * tools read: iFACe's own stream (phonemes.h), Julius segmentation-kit /
 * WaveSurfer .lab ("start end phone", seconds), HTK label files
 * ("start end phone [score]" in 100 ns units), Praat TextGrid (an
 * IntervalTier "words" when the stream has words, then "phones") and JSON
 * ({"meta":{...},"words":[...] only with words,"phones":[{...}]}).
 * Used by iface-align and iface-export; man/iface-export.1 documents them.
 */
#ifndef IFACE_PHONE_FORMATS_H
#define IFACE_PHONE_FORMATS_H

#include <stdbool.h>
#include <stdio.h>

#include "streams/phonemes.h"

enum phone_out_format { PHONE_OUT_NATIVE, PHONE_OUT_LAB, PHONE_OUT_TEXTGRID, PHONE_OUT_JSON, PHONE_OUT_HTK };

/* "native"/"phonemes", "lab", "textgrid", "json", "htk"; false if unknown. */
bool phone_format_parse(const char *name, enum phone_out_format *fmt);
/* Write seq in fmt.  The TextGrid spans the first phone's start to the
 * last phone's end; time no word covers is an empty words interval. */
void phone_format_write(FILE *out, const struct phone_seq *seq, enum phone_out_format fmt);
/* The same by name; an unknown name dies as a usage error. */
void phone_formats_write(FILE *out, const struct phone_seq *seq, const char *format);

#endif
