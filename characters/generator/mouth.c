/* mouth.c - mouth motion, cavity, teeth and tongue (mouth.h). */
#include "mouth.h"

#include <stdlib.h>

#include "util/die.h"

/* Into the head: level, whatever the mouth's direction on the sphere. */
static const vec3 back = { 0, 0, -1 };

vec3 mouth_deform(const struct spec *s, const struct pose *p, const struct head_frame *f,
                  vec3 P, double d, double phi)
{
	double sp = sin(phi), cp = cos(phi);
	double drop = p->jaw * s->jaw_max;
	/* the jaw: the lower lip and the chin go down (and a little back);
	 * at the lip edge the weight is the lower half of an ellipse, farther
	 * out it widens round the corners and fades toward the neck */
	double k = 0.35 * smooth(0, 0.35, d);
	double lower = clampd((-sp + k) / (1 + k), 0, 1);
	double fj = 1 - smooth(0.35, 1.1, d);
	P = vmad(P, v3(0, -1, -0.2), drop * pow(lower, 0.9) * fj);
	/* the upper lip lifts (teeth show) */
	P.y += p->upper * s->upper_max * fmax(0, sp) * (1 - smooth(0, 0.25, d));
	/* spread (i, e) and pucker (u, o) around the mouth's centre line */
	double fw = 1 - smooth(0, 0.5, d);
	double fp = 1 - smooth(0, 0.4, d);
	double x = P.x - f->M.x;
	x *= (1 + p->spread * s->spread_max * fw) * (1 - 0.45 * p->pucker * fp);
	P.x = f->M.x + x;
	P.z += p->pucker * s->pucker_fwd * fp * (1 - 0.3 * smooth(0, 0.05, d));
	/* pucker also gathers the lips vertically toward a round opening */
	P.y = f->M.y + (P.y - f->M.y) * (1 - 0.15 * p->pucker * fp);
	/* smile (+) and frown (-): the corners go up or down */
	double fs = 1 - smooth(0.05, 0.5, d);
	P.y += p->smile * 0.07 * cp * cp * fs;
	P.x += p->smile * 0.02 * cp * fabs(cp) * fs;
	return P;
}

vec3 mouth_cavity(const struct spec *s, const struct pose *p, const struct head_frame *f,
                  vec3 E, double t, double phi)
{
	double drop = p->jaw * s->jaw_max, up = p->upper * s->upper_max;
	double depth = 0.06 + 0.32 * t;
	vec3 C = vmad(f->M, back, depth);
	C.y -= 0.02 + 0.45 * drop;
	double wx = 0.95 * f->Wm * (1 + 0.3 * p->spread - 0.35 * p->pucker);
	double hs = 0.06;
	double h = sin(phi) > 0 ? hs + 0.45 * drop + up : hs + 0.55 * drop;
	double r = sqrt(fmax(0, 1 - t * t));
	vec3 S = v3(C.x + wx * r * cos(phi), C.y + h * r * sin(phi), C.z);
	return vlerp(E, S, smooth(0, 0.35, t));
}

/* A curved row of teeth: half width w, centre height y, half height h. */
static void teeth_row(struct mesh *m, const struct head_frame *f, double w, double y,
                      double h, double depth, int n, enum mat mat)
{
	size_t first_tri = m->nt;
	vec3 *path = xmalloc(sizeof(vec3) * n), *up = xmalloc(sizeof(vec3) * n);
	double *sx = xmalloc(sizeof(double) * n), *sy = xmalloc(sizeof(double) * n);
	double prof[16][2];
	profile_superellipse(prof, 16, 5);
	for (int i = 0; i < n; i++) {
		double u = -1 + 2.0 * i / (n - 1);
		path[i] = vmad(v3(f->M.x + w * u, f->M.y + y, f->M.z), back, depth + 0.05 * u * u);
		up[i] = v3(0, 1, 0);
		sx[i] = 0.014;
		sy[i] = h * (1 - 0.1 * u * u);
	}
	mesh_sweep(m, path, up, sx, sy, n, prof, 16, SWEEP_CAP, SWEEP_CAP, false, mat);
	mesh_orient_closed(m, first_tri);
	free(path); free(up); free(sx); free(sy);
}

void mouth_teeth_tongue(struct mesh *m, const struct spec *s, const struct pose *p,
                        const struct head_frame *f, int res)
{
	double drop = p->jaw * s->jaw_max;
	int n = res / 6 < 12 ? 12 : res / 6;
	/* the upper teeth hide behind the closed lips and come down into view
	 * as the upper lip lifts; the lower ones stay behind the lower lip */
	teeth_row(m, f, 0.8 * f->Wm, 0.034 - 0.06 * p->upper, 0.026, 0.06, n, MAT_TEETH);
	teeth_row(m, f, 0.62 * f->Wm, -0.05 - 0.95 * drop, 0.018, 0.1 + 0.2 * drop, n, MAT_TEETH);
	/* the tongue lies on the floor of the mouth, its tip showing when open */
	vec3 c = vmad(f->M, back, 0.22);
	c.y -= 0.09 + 0.6 * drop;
	mesh_ellipsoid(m, c, v3(0.75 * f->Wm, 0.035, 0.13), 0, -0.1, n, n / 2, MAT_TONGUE);
}
