/* eyes.c - eyes, brows and blush laid on the face (eyes.h). */
#include "eyes.h"

#include <stdlib.h>

#include "util/die.h"

struct lids { const struct spec *s; const struct pose *p; };

/* The lids of the right eye at t in [-1, 1] (inner to outer corner). */
static void lids_at(const struct lids *l, double t, double *lo, double *up)
{
	const struct spec *s = l->s;
	const struct pose *p = l->p;
	t = clampd(t, -1, 1);
	double w = pow(fmax(0, 1 - t * t), 0.62);
	double cy = s->eye_y + lerpd(s->eye_inner_y, s->eye_outer_y, (t + 1) / 2);
	double u0 = cy + s->eye_up * w * (1 + 0.12 * t) + p->eye_wide * 0.05 * w;
	double l0 = cy - s->eye_lo * pow(1 - t * t, 0.75) - p->eye_wide * 0.015 * w;
	if (p->lid_slant > 0)
		u0 -= p->lid_slant * s->eye_up * 0.45 * (1 - t) / 2 * w;
	else
		u0 += p->lid_slant * s->eye_up * 0.45 * (1 + t) / 2 * w;
	l0 += p->lower_lid * s->eye_lo * 0.6 * w;
	double close = lerpd(l0, u0, 0.3) + p->eye_bend * s->eye_up * 0.32 * w;
	*up = close + (u0 - close) * p->eye_open;
	*lo = close + (l0 - close) * p->eye_open;
}

/* One sheet: columns xs, each from lo to hi, rows vertices high; side is
 * +1 for the right half of the face, -1 for the mirrored left one. */
static void sheet(struct mesh *m, const struct facez *fz, const double *xs, const double *lo,
                  const double *hi, int cols, int rows, double layer, int side, enum mat mat)
{
	size_t first_tri = m->nt;
	int start = (int)m->nv;
	for (int r = 0; r < rows; r++)
		for (int c = 0; c < cols; c++) {
			double x = xs[c] * side, y = lo[c] + (hi[c] - lo[c]) * r / (rows - 1);
			double z = facez_at(fz, x, y);
			if (!isfinite(z))
				die("internal error: a face part at (%.3f, %.3f) is off the face", x, y);
			mesh_vertex(m, v3(x, y, z + layer));
		}
	mesh_grid(m, start, rows, cols, mat);
	mesh_orient_along(m, first_tri, v3(0, 0, 1));
}

/* Column positions from a to b, closer together at the ends. */
static void columns(double *xs, int n, double a, double b)
{
	for (int c = 0; c < n; c++)
		xs[c] = a + (b - a) * (1 - cos(M_PI * c / (n - 1))) / 2;
}

/* An ellipse (centre cx cy, radii rx ry) inside the eye's lids, and
 * optionally inside a second ellipse (clip). */
static void ellipse_in_eye(const struct lids *l, double *xs, double *lo, double *hi, int n,
                           double cx, double cy, double rx, double ry, const double *clip)
{
	const struct spec *s = l->s;
	columns(xs, n, cx - rx, cx + rx);
	for (int c = 0; c < n; c++) {
		double u = (xs[c] - cx) / rx;
		double h = ry * sqrt(fmax(0, 1 - u * u));
		double a = cy - h, b = cy + h;
		if (clip) {
			double v = (xs[c] - clip[0]) / clip[2];
			double hc = clip[3] * sqrt(fmax(0, 1 - v * v));
			a = fmax(a, clip[1] - hc);
			b = fmin(b, clip[1] + hc);
		}
		double ll, lu;
		lids_at(l, (xs[c] - s->eye_x) / s->eye_w, &ll, &lu);
		a = fmax(a, ll);
		b = fmin(b, lu);
		if (b < a || fabs(xs[c] - s->eye_x) > s->eye_w)
			a = b = clampd((a + b) / 2, ll, lu);
		lo[c] = a;
		hi[c] = b;
	}
}

static void one_eye(struct mesh *m, const struct spec *s, const struct pose *p,
                    const struct facez *fz, int side)
{
	struct lids l = { s, p };
	int n = s->eye_cols, rows = s->eye_rows;
	double *xs = xmalloc(sizeof(double) * n), *lo = xmalloc(sizeof(double) * n), *hi = xmalloc(sizeof(double) * n);
	/* the white */
	columns(xs, n, s->eye_x - s->eye_w, s->eye_x + s->eye_w);
	for (int c = 0; c < n; c++)
		lids_at(&l, (xs[c] - s->eye_x) / s->eye_w, &lo[c], &hi[c]);
	sheet(m, fz, xs, lo, hi, n, rows, 0.006, side, MAT_SCLERA);
	/* iris, its darker top, pupil */
	double ix = s->eye_x + s->iris_dx, iy = s->eye_y + s->iris_dy;
	double iris[4] = { ix, iy, s->iris_rx, s->iris_ry };
	ellipse_in_eye(&l, xs, lo, hi, n, ix, iy, s->iris_rx, s->iris_ry, NULL);
	sheet(m, fz, xs, lo, hi, n, rows, 0.009, side, MAT_IRIS);
	ellipse_in_eye(&l, xs, lo, hi, n, ix, iy + 0.42 * s->iris_ry, s->iris_rx * 1.05, s->iris_ry * 0.75, iris);
	sheet(m, fz, xs, lo, hi, n, rows, 0.011, side, MAT_IRIS_DARK);
	ellipse_in_eye(&l, xs, lo, hi, n, ix, iy + 0.05 * s->iris_ry, s->pupil_rx, s->pupil_ry, NULL);
	sheet(m, fz, xs, lo, hi, n, rows, 0.013, side, MAT_PUPIL);
	/* highlights: a big one up toward the light, a small one below */
	ellipse_in_eye(&l, xs, lo, hi, n / 2, ix - 0.38 * s->iris_rx, iy + 0.38 * s->iris_ry,
	               0.3 * s->iris_rx, 0.24 * s->iris_ry, NULL);
	sheet(m, fz, xs, lo, hi, n / 2, rows, 0.016, side, MAT_HIGHLIGHT);
	ellipse_in_eye(&l, xs, lo, hi, n / 2, ix + 0.4 * s->iris_rx, iy - 0.45 * s->iris_ry,
	               0.14 * s->iris_rx, 0.1 * s->iris_ry, NULL);
	sheet(m, fz, xs, lo, hi, n / 2, rows, 0.016, side, MAT_HIGHLIGHT);
	/* upper lash line: thicker toward the outer corner, with a flick */
	columns(xs, n, s->eye_x - 1.02 * s->eye_w, s->eye_x + 1.07 * s->eye_w);
	for (int c = 0; c < n; c++) {
		double t = (xs[c] - s->eye_x) / s->eye_w, ll, lu;
		lids_at(&l, t, &ll, &lu);
		double th = s->lash * (0.5 + 0.5 * smooth(-1, 0.9, t)) * (0.35 + 0.65 * smooth(-1.02, -0.75, t));
		double flick = 0.4 * s->lash * smooth(0.8, 1.07, t);
		lo[c] = lu - 0.3 * th + flick * 0.3;
		hi[c] = lu + 0.7 * th + flick;
	}
	sheet(m, fz, xs, lo, hi, n, 3, 0.019, side, MAT_LASH);
	/* lower lash: a short thin line at the outer half */
	columns(xs, n / 2, s->eye_x + 0.15 * s->eye_w, s->eye_x + 1.0 * s->eye_w);
	for (int c = 0; c < n / 2; c++) {
		double t = (xs[c] - s->eye_x) / s->eye_w, ll, lu;
		lids_at(&l, t, &ll, &lu);
		double th = 0.3 * s->lash * smooth(0.15, 0.6, t);
		lo[c] = ll - 0.7 * th;
		hi[c] = ll + 0.3 * th;
	}
	sheet(m, fz, xs, lo, hi, n / 2, 2, 0.018, side, MAT_LASH);
	/* brow: thick at the inner end, thinning out */
	columns(xs, n, s->brow_x0, s->brow_x1);
	for (int c = 0; c < n; c++) {
		double t = (xs[c] - s->brow_x0) / (s->brow_x1 - s->brow_x0);
		double y = s->brow_y + s->brow_arch * sin(M_PI * (0.15 + 0.8 * t)) - 0.03 * t;
		y += p->brow_raise * 0.09 + p->brow_angle * 0.07 * (1 - t) - fabs(p->brow_angle) * 0.01 * t;
		xs[c] -= p->brow_in * 0.04 * (1 - t);
		double th = s->brow_th * (1 - 0.75 * pow(t, 1.3)) * (0.7 + 0.3 * smooth(0, 0.15, t));
		lo[c] = y - th / 2;
		hi[c] = y + th / 2;
	}
	sheet(m, fz, xs, lo, hi, n, 3, 0.01, side, MAT_BROW);
	if (s->blush) {
		columns(xs, n / 2, 0.5 - 0.14, 0.5 + 0.14);
		for (int c = 0; c < n / 2; c++) {
			double u = (xs[c] - 0.5) / 0.14;
			double h = 0.045 * sqrt(fmax(0, 1 - u * u));
			lo[c] = -0.36 - h;
			hi[c] = -0.36 + h;
		}
		sheet(m, fz, xs, lo, hi, n / 2, 3, 0.012, side, MAT_BLUSH);
	}
	free(xs); free(lo); free(hi);
}

/* The nose as anime draws it: a small shadow beside and under its tip. */
static void nose(struct mesh *m, const struct spec *s, const struct facez *fz)
{
	enum { N = 12 };
	double xs[N], lo[N], hi[N];
	double cx = -0.015, cy = s->nose_y - 0.03, rx = 0.03, ry = 0.013;
	columns(xs, N, cx - rx, cx + rx);
	for (int c = 0; c < N; c++) {
		double u = (xs[c] - cx) / rx;
		double h = ry * sqrt(fmax(0, 1 - u * u));
		lo[c] = cy - h + 0.006 * u;
		hi[c] = cy + h + 0.006 * u;
	}
	sheet(m, fz, xs, lo, hi, N, 3, 0.006, 1, MAT_NOSE);
}

void eyes_build(struct mesh *m, const struct spec *s, const struct pose *p, const struct facez *fz)
{
	one_eye(m, s, p, fz, 1);
	one_eye(m, s, p, fz, -1);
	nose(m, s, fz);
}
