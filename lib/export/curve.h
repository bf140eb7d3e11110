/* curve.h - a key stream as the samples of a curve that an animation
 * format interpolates linearly (glTF samplers, Live2D motion segments,
 * Spine timelines): times strictly increasing from 0 to the duration, the
 * curve the same as keys_at draws.
 *
 * The samples are the keys themselves (keys interpolate linearly, so
 * nothing is lost), plus a sample at 0 with the first key's weights when
 * the first key is later, and one at the duration (keys_at there) when the
 * last key is earlier; keys after the duration are cut off.  Keys at one
 * time (a jump) keep the last one at that time and put the first `jump`
 * seconds earlier, since sample times must increase.
 */
#ifndef IFACE_CURVE_H
#define IFACE_CURVE_H

#include <stddef.h>

#include "streams/keys.h"

struct curve {
	double *t;          /* count times */
	double *w;          /* count * nshapes weights, sample by sample */
	size_t count;
	int nshapes;
};

void curve_from_keys(struct curve *c, const struct key_seq *keys, double duration, double jump);
void curve_free(struct curve *c);

#endif
