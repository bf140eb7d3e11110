/* phone_formats.h - writers of a phoneme alignment in the formats other
 * tools read: iFACe's own stream (phonemes.h), Julius segmentation-kit /
 * WaveSurfer .lab ("start end phone", seconds), HTK label files
 * ("start end phone [score]" in 100 ns units), Praat TextGrid (one
 * IntervalTier "phones") and JSON ({"meta":{...},"phones":[{...}]}).
 * Used by iface-align and iface-export.
 */
#ifndef IFACE_PHONE_FORMATS_H
#define IFACE_PHONE_FORMATS_H

#include <stdbool.h>
#include <stdio.h>

#include "phonemes.h"

enum phone_out_format { PHONE_OUT_NATIVE, PHONE_OUT_LAB, PHONE_OUT_TEXTGRID, PHONE_OUT_JSON, PHONE_OUT_HTK };

/* "native"/"phonemes", "lab", "textgrid", "json", "htk"; false if unknown. */
bool phone_format_parse(const char *name, enum phone_out_format *fmt);
/* Write seq in fmt.  total_end (seconds) closes the TextGrid (<= 0: the
 * last phone's end). */
void phone_format_write(FILE *out, const struct phone_seq *seq, enum phone_out_format fmt);

#endif
