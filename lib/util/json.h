/* json.h - the little JSON writing that iFACe's exports share (keys and
 * phoneme JSON, the glTF JSON chunk, documents read by jsonparse.h written
 * back): strings escaped per RFC 8259, and numbers printed so that golden
 * files diff cleanly.
 */
#ifndef IFACE_JSON_H
#define IFACE_JSON_H

#include <stdio.h>

/* s as a quoted JSON string (UTF-8 kept, controls, quote and backslash
 * escaped). */
void json_string(FILE *out, const char *s);
/* A fixed-point number with 3 decimals, never "-0.000" (stream precision). */
void json_fixed3(FILE *out, double v);
/* A float32 value exactly (%.9g round-trips it); glTF min/max need this. */
void json_float(FILE *out, float v);

struct jp_value;
/* A double in the fewest digits that read back to it exactly (integers
 * without a point): numbers of a document read by jsonparse.h written back
 * unchanged. */
void json_number(FILE *out, double v);
/* A value read by jsonparse.h, compact (no spaces), members in their
 * order. */
void json_value(FILE *out, const struct jp_value *v);

#endif
