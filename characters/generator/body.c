/* body.c - ears, neck, torso and clothes (body.h). */
#include "body.h"

#include <stdlib.h>

#include "util/die.h"
#include "head.h"

#define TORSO_TOP (-1.32)
#define TORSO_BOTTOM (-4.4)
#define TORSO_Z (-0.05)

/* Half width and half depth of the torso at height y. */
static void torso_size(const struct spec *s, double y, double *a, double *b)
{
	double yy = TORSO_TOP - y;
	*a = lerpd(s->neck_r * 1.1, s->shoulder_w, sqrt(smooth(0, 0.62, yy))) * (1 - 0.08 * smooth(1.0, 2.6, yy));
	*b = lerpd(s->neck_r * 1.1, s->chest_d, sqrt(smooth(0, 0.5, yy)));
}

static void tube(struct mesh *m, const vec3 *path, const vec3 *up, const double *sx, const double *sy,
                 int n, int k, double e, bool loop, enum mat mat)
{
	double (*prof)[2] = xmalloc(sizeof(double[2]) * k);
	profile_superellipse(prof, k, e);
	size_t first_tri = m->nt;
	mesh_sweep(m, path, up, sx, sy, n, prof, k, SWEEP_CAP, SWEEP_CAP, loop, mat);
	mesh_orient_closed(m, first_tri);
	free(prof);
}

static void torso(struct mesh *m, const struct spec *s)
{
	int n = s->torso_n + s->torso_extra, k = s->torso_k;
	vec3 *path = xmalloc(sizeof(vec3) * n), *up = xmalloc(sizeof(vec3) * n);
	double *sx = xmalloc(sizeof(double) * n), *sy = xmalloc(sizeof(double) * n);
	for (int i = 0; i < n; i++) {
		double y = TORSO_TOP - (TORSO_TOP - TORSO_BOTTOM) * pow((double)i / (n - 1), 1.5);
		path[i] = v3(0, y, TORSO_Z);
		up[i] = v3(0, 0, 1);
		torso_size(s, y, &sx[i], &sy[i]);
	}
	tube(m, path, up, sx, sy, n, k, 2.6, false, MAT_CLOTH);
	free(path); free(up); free(sx); free(sy);
}

static void neck(struct mesh *m, const struct spec *s)
{
	int n = s->neck_n, k = s->neck_k;
	vec3 *path = xmalloc(sizeof(vec3) * n), *up = xmalloc(sizeof(vec3) * n);
	double *sx = xmalloc(sizeof(double) * n), *sy = xmalloc(sizeof(double) * n);
	for (int i = 0; i < n; i++) {
		double t = (double)i / (n - 1);
		path[i] = v3(0, -0.4 - s->neck_len * t, -0.12 + 0.06 * t);
		up[i] = v3(0, 0, 1);
		sx[i] = s->neck_r * (1 + 0.25 * smooth(0.75, 1, t));
		sy[i] = s->neck_r * 0.95 * (1 + 0.15 * smooth(0.75, 1, t));
	}
	tube(m, path, up, sx, sy, n, k, 2, false, MAT_SKIN);
	/* the collar round the neck's base */
	int nc = k;
	vec3 *cp = xmalloc(sizeof(vec3) * nc), *cu = xmalloc(sizeof(vec3) * nc);
	double *cx = xmalloc(sizeof(double) * nc), *cy = xmalloc(sizeof(double) * nc);
	double yc = -0.4 - s->neck_len + 0.12;
	for (int i = 0; i < nc; i++) {
		double a = -2 * M_PI * i / nc;
		cp[i] = v3(1.18 * s->neck_r * sin(a), yc + 0.03 * cos(a), -0.06 + 1.12 * s->neck_r * cos(a));
		cu[i] = v3(0, 1, 0);
		cx[i] = 0.045;
		cy[i] = 0.11;
	}
	tube(m, cp, cu, cx, cy, nc, 12, 2.5, true, MAT_CLOTH2);
	free(path); free(up); free(sx); free(sy);
	free(cp); free(cu); free(cx); free(cy);
}

static void ears(struct mesh *m, const struct spec *s)
{
	for (int side = -1; side <= 1; side += 2) {
		vec3 d = head_dir(side * M_PI / 2, -0.15);
		vec3 c = vmad(head_point(s, d), d, 0.015);
		c.z -= 0.05;
		mesh_ellipsoid(m, c, v3(0.05, 0.19, 0.12), side * 0.45, 0.1, 20, 12, MAT_SKIN);
		vec3 ci = vmad(c, v3(side, 0, 0.35), 0.035);
		mesh_ellipsoid(m, ci, v3(0.02, 0.12, 0.06), side * 0.45, 0.1, 16, 8, MAT_LIP);
	}
}

static void bow(struct mesh *m, const struct spec *s, double y)
{
	double a, b;
	torso_size(s, y, &a, &b);
	vec3 c = v3(0, y, TORSO_Z + b + 0.05);
	for (int side = -1; side <= 1; side += 2) {
		mesh_ellipsoid(m, vadd(c, v3(side * 0.17, 0.02, -0.01)), v3(0.16, 0.085, 0.045), 0, 0, 20, 10, MAT_ACCENT);
		mesh_ellipsoid(m, vadd(c, v3(side * 0.075, -0.19, -0.02)), v3(0.055, 0.17, 0.025), side * 0.2, 0, 16, 10, MAT_ACCENT);
	}
	mesh_ellipsoid(m, vadd(c, v3(0, 0, 0.03)), v3(0.06, 0.07, 0.05), 0, 0, 16, 8, MAT_ACCENT);
}

void body_build(struct mesh *m, const struct spec *s)
{
	if (s->ears)
		ears(m, s);
	neck(m, s);
	torso(m, s);
	if (s->bow)
		bow(m, s, -1.78);
	/* buttons down the front; button_extra rim vertices fit the triangle count */
	for (int i = 0; i < s->buttons; i++) {
		double y = (s->bow ? -2.3 : -2.0) - 0.45 * i, a, b;
		torso_size(s, y, &a, &b);
		int k = 12 + s->button_extra / s->buttons + (i < s->button_extra % s->buttons);
		mesh_lens(m, v3(0, y, TORSO_Z + b + 0.005), v3(0, 0, 1), 0.05, 0.035, k, MAT_BUTTON);
	}
}
