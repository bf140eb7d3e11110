/* hair.c - hair cap and locks (hair.h). */
#include "hair.h"

#include <stdlib.h>

#include "util/die.h"
#include "head.h"

/* A point off the skull: longitude, latitude, height above the skin. */
static vec3 hp(const struct spec *s, double lon, double lat, double off)
{
	vec3 d = head_dir(lon, lat);
	return vmad(head_point(s, d), d, off);
}

/* One lock through ctrl[0..n-1]: half width w at the root, flatness flat;
 * where it crosses the height band shine[0..1] its outer side is lighter
 * (together the locks draw anime hair's ring of light). */
static void lock(struct mesh *m, const struct spec *s, const vec3 *ctrl, int nctrl, double w, double flat,
                 const double *shine)
{
	int n = s->lock_n, k = s->lock_k;
	vec3 *path = xmalloc(sizeof(vec3) * n), *up = xmalloc(sizeof(vec3) * n);
	double *sx = xmalloc(sizeof(double) * n), *sy = xmalloc(sizeof(double) * n);
	double (*prof)[2] = xmalloc(sizeof(double[2]) * k);
	profile_lens(prof, k, flat);
	for (int i = 0; i < n; i++) {
		double t = (double)i / (n - 1);
		path[i] = curve_at(ctrl, nctrl, t);
		vec3 q = path[i];
		/* the flat side faces away from the head, or from the body's axis
		 * once the lock hangs below the head */
		up[i] = vnorm(v3(q.x, q.y * smooth(-1.3, -0.4, q.y), q.z + 0.1));
		sx[i] = sy[i] = w * pow(1 - t, 0.7) * (0.6 + 0.4 * smooth(0, 0.3, t));
	}
	size_t first_tri = m->nt;
	mesh_sweep(m, path, up, sx, sy, n, prof, k, SWEEP_CAP, SWEEP_POINT, false, MAT_HAIR);
	/* the sweep's strips come first: 2k triangles per ring, 2 per profile edge */
	for (int i = 0; shine && i + 2 < n; i++)
		if (path[i].y > shine[0] && path[i].y < shine[1])
			for (int j = 0; j < k; j++)
				if (prof[j][1] + prof[(j + 1) % k][1] > 0.1 * flat) {
					m->mat[first_tri + (size_t)(2 * k * i + 2 * j)] = MAT_SHINE;
					m->mat[first_tri + (size_t)(2 * k * i + 2 * j + 1)] = MAT_SHINE;
				}
	mesh_orient_closed(m, first_tri);
	free(path); free(up); free(sx); free(sy); free(prof);
}

static double hairline(double lon, double front, double side, double back)
{
	double c = cos(lon);
	return c >= 0 ? lerpd(side, front, c * c) : lerpd(side, back, c * c);
}

static void cap(struct mesh *m, const struct spec *s, double front, double side, double back, double off)
{
	size_t first_tri = m->nt;
	int n = s->cap_seg, R = s->cap_rings;
	int top = mesh_vertex(m, hp(s, 0, M_PI / 2, off));
	int first = (int)m->nv;
	for (int i = 1; i <= R; i++) {
		double f = (double)i / R;
		double o = off * (1 - smooth(0.55, 1, f)) - 0.02 * smooth(0.85, 1, f);
		for (int j = 0; j < n; j++) {
			double lon = 2 * M_PI * j / n;
			double lat = M_PI / 2 - (M_PI / 2 - hairline(lon, front, side, back)) * f;
			mesh_vertex(m, hp(s, lon, lat, o));
		}
	}
	mesh_ring_fan(m, top, first, n, MAT_HAIR);
	for (int i = 0; i + 1 < R; i++)
		mesh_ring_strip(m, first + i * n, first + (i + 1) * n, n, MAT_HAIR);
	mesh_orient_away(m, first_tri, v3(0, 0, 0));
}

/* A small deterministic wobble so that locks are not all alike. */
static double wobble(int i, double amount)
{
	return amount * sin(i * 2.399 + 0.7);
}

static void bangs(struct mesh *m, const struct spec *s, double spread, double tip_lat, double w, double lift)
{
	int nb = s->nbangs;
	for (int i = 0; i < nb; i++) {
		double u = nb > 1 ? -1 + 2.0 * i / (nb - 1) : 0;
		double lon = spread * u;
		double curl = 0.08 * u;
		double tl = tip_lat + wobble(i, 0.07) + 0.1 * u * u;
		vec3 c[4] = {
			hp(s, lon * 0.45, 1.25, 0.04),
			hp(s, lon * 0.8, 0.85, 0.06 + lift),
			hp(s, lon * 0.95 + curl, 0.5, 0.07 + lift),
			hp(s, lon + curl * 1.8, tl, 0.03 + lift * 0.5),
		};
		double band[2] = { 0.5 + wobble(i, 0.05), 0.66 + wobble(i + 5, 0.05) };
		lock(m, s, c, 4, w * (1 + wobble(i + 3, 0.15)), 0.42, band);
	}
}

static void ahoge(struct mesh *m, const struct spec *s, double size)
{
	vec3 r = hp(s, 0.25, 1.3, 0.0);
	vec3 c[4] = { r, vadd(r, v3(0.06 * size, 0.3 * size, 0.1 * size)), vadd(r, v3(0.2 * size, 0.42 * size, 0.3 * size)),
	               vadd(r, v3(0.3 * size, 0.3 * size, 0.42 * size)) };
	lock(m, s, c, 4, 0.05 * size, 0.5, NULL);
}

static void long_hair(struct mesh *m, const struct spec *s)
{
	cap(m, s, 0.55, -0.15, -0.8, 0.06);
	bangs(m, s, 0.9, 0.2, 0.13, 0.02);
	/* side locks framing the face, falling in front of the shoulders */
	for (int side = -1; side <= 1; side += 2)
		for (int j = 0; j < 2; j++) {
			double lon = side * (1.0 + 0.22 * j);
			vec3 q = hp(s, lon, -0.25, 0.12);
			vec3 c[6] = {
				hp(s, lon * 0.85, 1.05, 0.05), hp(s, lon * 0.97, 0.45, 0.09), q,
				v3(q.x * 0.95, -1.25, q.z + 0.2), v3(q.x * 0.9, -2.0, q.z + 0.32 - 0.08 * j),
				v3(q.x * 0.86 + side * 0.05, -2.55 + 0.2 * j, q.z + 0.3 - 0.08 * j),
			};
			double band[2] = { 0.45 + 0.04 * j, 0.6 + 0.03 * j };
			lock(m, s, c, 6, 0.14 - 0.02 * j, 0.45, band);
		}
	/* long back hair, behind the shoulders */
	int n = s->nlocks;
	for (int i = 0; i < n; i++) {
		double lon = M_PI * (0.42 + 1.16 * i / (n - 1));
		vec3 q = hp(s, lon, -0.55, 0.13);
		double zz = fmin(q.z - 0.05, -0.68 - 0.05 * fabs(q.x));
		double len = 2.75 + wobble(i, 0.18);
		vec3 c[7] = {
			hp(s, lon, 1.2, 0.04), hp(s, lon, 0.55, 0.09), hp(s, lon, -0.05, 0.12), q,
			v3(q.x * 1.02, -1.4, zz), v3(q.x * 0.98, -2.1, zz - 0.06),
			v3(q.x * 0.9, -len, zz - 0.1),
		};
		double band[2] = { 0.5 + wobble(i, 0.05), 0.66 + wobble(i + 2, 0.05) };
		lock(m, s, c, 7, 0.24, 0.4, band);
	}
	ahoge(m, s, 1.0);
}

static void spiky_hair(struct mesh *m, const struct spec *s)
{
	cap(m, s, 0.6, 0.05, -0.55, 0.07);
	bangs(m, s, 0.75, 0.32, 0.17, 0.06);
	/* spikes standing off the top and back */
	int n = s->nlocks;
	for (int i = 0; i < n; i++) {
		int row = i % 3;
		double lat = 1.05 - 0.5 * row;
		double lon = M_PI * (0.28 + 1.44 * ((double)i / (n - 1))) + wobble(i, 0.08);
		vec3 c[4] = { hp(s, lon, lat + 0.3, 0.02), hp(s, lon, lat, 0.11),
		              hp(s, lon, lat - 0.3, 0.2), hp(s, lon, lat - 0.55, 0.3 + wobble(i + 1, 0.06)) };
		double band[2] = { 0.55 + wobble(i, 0.06), 0.72 + wobble(i + 4, 0.05) };
		lock(m, s, c, 4, 0.24, 0.45, band);
	}
	for (int side = -1; side <= 1; side += 2) {
		double lon = side * 1.32;
		vec3 c[3] = { hp(s, lon, 0.45, 0.05), hp(s, lon * 1.02, 0.05, 0.06), hp(s, lon * 1.04, -0.22, 0.03) };
		lock(m, s, c, 3, 0.08, 0.5, NULL);
	}
	ahoge(m, s, 0.8);
}

void hair_build(struct mesh *m, const struct spec *s)
{
	if (s->hair == HAIR_LONG)
		long_hair(m, s);
	else
		spiky_hair(m, s);
}
