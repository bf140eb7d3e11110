/* head.c - the cartoon head surface and the face height field (head.h). */
#include "head.h"

#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "mouth.h"

vec3 head_dir(double lon, double lat)
{
	return v3(cos(lat) * sin(lon), sin(lat), cos(lat) * cos(lon));
}

vec3 head_point(const struct spec *s, vec3 d)
{
	double x = d.x * s->head_w, y = d.y * s->head_h, z = d.z * s->head_d;
	/* lower face: the jaw narrows to a small chin, more at the front */
	double low = smooth(0.1, -1.0, d.y);
	double front = smooth(-0.5, 0.7, d.z);
	x *= 1 - s->jaw_taper * pow(low, 1.7) * (0.4 + 0.6 * front);
	z += s->chin_fwd * low * low * front;
	y -= s->chin_drop * low * low * front;
	/* cheeks: a little fullness beside the mouth */
	double ch = exp(-pow((d.y + 0.35) / 0.25, 2)) * front;
	x *= 1 + s->cheek * ch;
	/* flatter face front */
	z -= 0.06 * front * (1 - low) * smooth(0.4, 1.0, d.z);
	/* nose: a small pointed bump, sharper below the tip */
	double dy = y - s->nose_y;
	double sy = dy < 0 ? 0.05 : 0.17;
	double bump = exp(-pow(fabs(x) / s->nose_w, 1.6) - dy * dy / (sy * sy));
	z += s->nose_h * bump * smooth(0.5, 0.9, d.z);
	return v3(x, y, z);
}

void head_frame_init(struct head_frame *f, const struct spec *s)
{
	double y = -s->mouth_dir_y;
	f->a = v3(0, y, sqrt(1 - y * y));
	f->U = v3(1, 0, 0);
	f->V = vcross(f->a, f->U);
	f->M = head_point(s, f->a);
	/* the slit's corner on the face */
	vec3 c = head_point(s, vadd(vscale(f->a, cos(s->mouth_aw)), vscale(f->U, sin(s->mouth_aw))));
	f->Wm = c.x;
}

/* The surface point of ring parameter g (0 = lip edge, 1 = back of the
 * head) at angle phi around the mouth, before the mouth moves. */
static vec3 ring_point(const struct spec *s, const struct head_frame *f, double g, double phi, double *dist)
{
	double A = s->mouth_aw + (M_PI - s->mouth_aw) * g;
	double B = s->mouth_bh + (M_PI - s->mouth_bh) * g;
	double u = A * cos(phi), v = B * sin(phi);
	double th = sqrt(u * u + v * v);
	vec3 d = f->a;
	if (th > 1e-12)
		d = vadd(vscale(f->a, cos(th)), vscale(vadd(vscale(f->U, u / th), vscale(f->V, v / th)), sin(th)));
	*dist = (B - s->mouth_bh);
	vec3 P = head_point(s, d);
	double glip = s->lip_band / (M_PI - s->mouth_bh);
	if (g < glip) {
		/* lips: a soft roll forward, fuller on the lower lip */
		double t = g / glip;
		double full = sin(phi) < 0 ? 1.15 : 0.85;
		P = vmad(P, d, s->lip_bulge * full * pow(sin(M_PI * t), 0.8) * (1 - 0.5 * pow(fabs(cos(phi)), 6)));
	}
	return P;
}

void head_build(struct mesh *m, const struct spec *s, const struct pose *p, const struct head_frame *f)
{
	size_t first_tri = m->nt;
	int n = s->head_seg;
	int L = s->lip_rings, K = s->skin_rings, I = s->inner_rings;
	double glip = s->lip_band / (M_PI - s->mouth_bh);
	/* rings from the back of the head to the lip edge, then into the cavity */
	int back = mesh_vertex(m, mouth_deform(s, p, f, head_point(s, vscale(f->a, -1)), M_PI, 0));
	int first = (int)m->nv;
	int nrings = 0;
	for (int j = K - 1; j >= 1; j--, nrings++) {
		double g = glip + (1 - glip) * pow((double)j / K, 2.0);
		for (int k = 0; k < n; k++) {
			double phi = 2 * M_PI * k / n, d;
			vec3 P = ring_point(s, f, g, phi, &d);
			mesh_vertex(m, mouth_deform(s, p, f, P, d, phi));
		}
	}
	int lips_from = nrings;
	int edge = 0;
	for (int j = L; j >= 0; j--, nrings++) {
		double g = glip * j / L;
		if (j == 0)
			edge = (int)m->nv;
		for (int k = 0; k < n; k++) {
			double phi = 2 * M_PI * k / n, d;
			vec3 P = ring_point(s, f, g, phi, &d);
			mesh_vertex(m, mouth_deform(s, p, f, P, d, phi));
		}
	}
	int inner_from = nrings;
	for (int j = 1; j < I; j++, nrings++) {
		double t = (double)j / I;
		t = t * t * (1.5 - 0.5 * t);  /* finer near the lips */
		for (int k = 0; k < n; k++) {
			double phi = 2 * M_PI * k / n;
			mesh_vertex(m, mouth_cavity(s, p, f, mesh_pos(m, edge + k), t, phi));
		}
	}
	int pole = mesh_vertex(m, mouth_cavity(s, p, f, mesh_pos(m, edge), 1, 0));

	mesh_ring_fan(m, back, first, n, MAT_SKIN);
	int lip_inner = inner_from + I / 5;
	for (int r = 0; r + 1 < nrings; r++) {
		enum mat mat = r < lips_from - 1 ? MAT_SKIN : r < lip_inner ? MAT_LIP : MAT_MOUTH;
		mesh_ring_strip(m, first + r * n, first + (r + 1) * n, n, mat);
	}
	for (int k = 0; k < n; k++)
		mesh_tri(m, pole, first + (nrings - 1) * n + k, first + (nrings - 1) * n + (k + 1) % n, MAT_MOUTH);
	mesh_orient_closed(m, first_tri);
	mouth_teeth_tongue(m, s, p, f, n);
}

/* ---- face height field ---- */

void facez_build(struct facez *fz, const struct mesh *m, size_t t0, size_t t1)
{
	memset(fz, 0, sizeof *fz);
	fz->n = 128;
	fz->x0 = -1.6;
	fz->y0 = -1.9;
	fz->cell = 3.2 / fz->n;
	int n = fz->n;
	size_t ntri = t1 - t0;
	fz->tri = xmalloc(sizeof(double) * 9 * ntri);
	int *count = xcalloc((size_t)n * n + 1, sizeof(int));
	/* two passes: count, then fill */
	for (int pass = 0; pass < 2; pass++) {
		for (size_t t = t0; t < t1; t++) {
			vec3 a = mesh_pos(m, m->tri[3 * t]), b = mesh_pos(m, m->tri[3 * t + 1]), c = mesh_pos(m, m->tri[3 * t + 2]);
			if (vcross(vsub(b, a), vsub(c, a)).z <= 0)
				continue;
			size_t id = t - t0;
			if (pass == 0) {
				double *q = fz->tri + 9 * id;
				q[0] = a.x; q[1] = a.y; q[2] = a.z; q[3] = b.x; q[4] = b.y; q[5] = b.z; q[6] = c.x; q[7] = c.y; q[8] = c.z;
			}
			int cx0 = (int)floor((fmin(a.x, fmin(b.x, c.x)) - fz->x0) / fz->cell);
			int cx1 = (int)floor((fmax(a.x, fmax(b.x, c.x)) - fz->x0) / fz->cell);
			int cy0 = (int)floor((fmin(a.y, fmin(b.y, c.y)) - fz->y0) / fz->cell);
			int cy1 = (int)floor((fmax(a.y, fmax(b.y, c.y)) - fz->y0) / fz->cell);
			for (int cy = cy0 < 0 ? 0 : cy0; cy <= cy1 && cy < n; cy++)
				for (int cx = cx0 < 0 ? 0 : cx0; cx <= cx1 && cx < n; cx++) {
					if (pass == 0)
						count[cy * n + cx]++;
					else
						fz->items[fz->start[cy * n + cx] + --count[cy * n + cx]] = (int)id;
				}
		}
		if (pass == 0) {
			fz->start = xmalloc(sizeof(int) * ((size_t)n * n + 1));
			int sum = 0;
			for (int i = 0; i < n * n; i++) {
				fz->start[i] = sum;
				sum += count[i];
			}
			fz->start[n * n] = sum;
			fz->items = xmalloc(sizeof(int) * (size_t)(sum + 1));
			for (int i = 0; i < n * n; i++)
				count[i] = fz->start[i + 1] - fz->start[i];
		}
	}
	free(count);
}

double facez_at(const struct facez *fz, double x, double y)
{
	int cx = (int)floor((x - fz->x0) / fz->cell), cy = (int)floor((y - fz->y0) / fz->cell);
	if (cx < 0 || cy < 0 || cx >= fz->n || cy >= fz->n)
		return NAN;
	double best = -INFINITY;
	int c = cy * fz->n + cx;
	for (int i = fz->start[c]; i < fz->start[c + 1]; i++) {
		const double *q = fz->tri + 9 * fz->items[i];
		double d = (q[4] - q[7]) * (q[0] - q[6]) + (q[6] - q[3]) * (q[1] - q[7]);
		if (fabs(d) < 1e-15)
			continue;
		double l1 = ((q[4] - q[7]) * (x - q[6]) + (q[6] - q[3]) * (y - q[7])) / d;
		double l2 = ((q[7] - q[1]) * (x - q[6]) + (q[0] - q[6]) * (y - q[7])) / d;
		double l3 = 1 - l1 - l2;
		if (l1 < -1e-9 || l2 < -1e-9 || l3 < -1e-9)
			continue;
		double z = l1 * q[2] + l2 * q[5] + l3 * q[8];
		if (z > best)
			best = z;
	}
	return best;
}

void facez_free(struct facez *fz)
{
	free(fz->start);
	free(fz->items);
	free(fz->tri);
	memset(fz, 0, sizeof *fz);
}
