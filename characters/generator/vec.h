/* vec.h - the small 3-vector and interpolation helpers every part of the
 * character generator uses (header only: all static inline). */
#ifndef MKCHAR_VEC_H
#define MKCHAR_VEC_H

#include <math.h>

typedef struct { double x, y, z; } vec3;

static inline vec3 v3(double x, double y, double z) { vec3 r = { x, y, z }; return r; }
static inline vec3 vadd(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline vec3 vsub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline vec3 vscale(vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline vec3 vmad(vec3 a, vec3 b, double s) { return v3(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s); }
static inline double vdot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline vec3 vcross(vec3 a, vec3 b)
{
	return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline double vlen(vec3 a) { return sqrt(vdot(a, a)); }
static inline vec3 vnorm(vec3 a)
{
	double l = vlen(a);
	return l > 1e-12 ? vscale(a, 1 / l) : v3(0, 0, 1);
}
static inline vec3 vlerp(vec3 a, vec3 b, double t) { return vmad(a, vsub(b, a), t); }

static inline double clampd(double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; }
static inline double lerpd(double a, double b, double t) { return a + (b - a) * t; }
/* 0 at e0, 1 at e1 (e1 < e0 allowed), Hermite in between. */
static inline double smooth(double e0, double e1, double x)
{
	double t = clampd((x - e0) / (e1 - e0), 0, 1);
	return t * t * (3 - 2 * t);
}
/* Rotate p about the y axis by a (radians). */
static inline vec3 roty(vec3 p, double a)
{
	double c = cos(a), s = sin(a);
	return v3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
}
static inline vec3 rotz(vec3 p, double a)
{
	double c = cos(a), s = sin(a);
	return v3(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
}
static inline vec3 rotx(vec3 p, double a)
{
	double c = cos(a), s = sin(a);
	return v3(p.x, c * p.y - s * p.z, s * p.y + c * p.z);
}

#endif
