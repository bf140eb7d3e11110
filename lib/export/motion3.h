/* motion3.h - key streams as Live2D Cubism motions (.motion3.json, the
 * format Cubism Editor exports and the Cubism SDKs play), for 2D models
 * rigged with Cubism's standard mouth parameters.
 *
 * Curves (Target "Parameter", linear segments only, one point per curve
 * sample of curve.h, jumps MOTION3_JUMP seconds wide):
 *   ParamMouthOpenY = clamp(sum of w(v) * open(v), 0, 1)
 *   ParamMouthForm  = clamp(sum of w(v) * form(v), -1, 1)
 * over the vowel shapes v with the table motion3_vowels (A wide open, I and
 * U nearly closed, spread and pursed, E half open and spread, O open and
 * rounded); both are linear in the weights, so the curve between samples is
 * the one the keys draw.  Each shape given a parameter (--param SHAPE=ID:
 * per-vowel parameters such as ParamA, expression keys such as joy) gets
 * one more curve of its weight (0-1) under that id.  A shape that is not a
 * vowel and has no parameter is an error: the model would not show it.
 * Meta: Duration, Fps, Loop false, AreBeziersRestricted true, CurveCount,
 * TotalSegmentCount, TotalPointCount (the first point of each curve and one
 * per linear segment, as the SDK counts them), no user data, FadeInTime and
 * FadeOutTime 0 (the mouth follows the sound from the first frame).
 */
#ifndef IFACE_MOTION3_H
#define IFACE_MOTION3_H

#include <stdio.h>

#include "export/params.h"
#include "streams/keys.h"

#define MOTION3_JUMP 0.001
#define MOTION3_FPS 30       /* Cubism Editor's default frame rate */

struct motion3_vowel { const char *shape; double open, form; };
extern const struct motion3_vowel motion3_vowels[5];

void motion3_write(FILE *out, const struct key_seq *keys, const struct param_map *params, double duration, double fps);

#endif
