/* mesh.c - triangle mesh and modelling primitives (see mesh.h). */
#include "mesh.h"

#include <stdlib.h>
#include <string.h>

#include "util/die.h"

void mesh_init(struct mesh *m, const struct mesh *reference)
{
	memset(m, 0, sizeof *m);
	if (reference) {
		m->ref_flips = reference->flips;
		m->ref_nparts = reference->nparts;
	}
}

void mesh_free(struct mesh *m)
{
	free(m->p);
	free(m->tri);
	free(m->mat);
	free(m->flips);
	memset(m, 0, sizeof *m);
}

int mesh_vertex(struct mesh *m, vec3 p)
{
	GROW(m->p, m->cap_v, 3 * (m->nv + 1));
	m->p[3 * m->nv] = p.x;
	m->p[3 * m->nv + 1] = p.y;
	m->p[3 * m->nv + 2] = p.z;
	return (int)m->nv++;
}

vec3 mesh_pos(const struct mesh *m, int v)
{
	return v3(m->p[3 * v], m->p[3 * v + 1], m->p[3 * v + 2]);
}

void mesh_tri(struct mesh *m, int a, int b, int c, enum mat mat)
{
	GROW(m->tri, m->cap_t, 3 * (m->nt + 1));
	GROW(m->mat, m->cap_m, m->nt + 1);
	m->tri[3 * m->nt] = a;
	m->tri[3 * m->nt + 1] = b;
	m->tri[3 * m->nt + 2] = c;
	m->mat[m->nt++] = (unsigned char)mat;
}

static vec3 tri_normal(const struct mesh *m, size_t t)  /* area-weighted, x2 */
{
	vec3 a = mesh_pos(m, m->tri[3 * t]), b = mesh_pos(m, m->tri[3 * t + 1]), c = mesh_pos(m, m->tri[3 * t + 2]);
	return vcross(vsub(b, a), vsub(c, a));
}

static vec3 tri_center(const struct mesh *m, size_t t)
{
	vec3 a = mesh_pos(m, m->tri[3 * t]), b = mesh_pos(m, m->tri[3 * t + 1]), c = mesh_pos(m, m->tri[3 * t + 2]);
	return vscale(vadd(vadd(a, b), c), 1.0 / 3);
}

/* Record (first build) or replay (later builds) whether a part is flipped. */
static void orient(struct mesh *m, size_t first, double score)
{
	unsigned char flip;
	if (m->ref_flips) {
		if (m->nparts >= m->ref_nparts)
			die("internal error: a pose built more parts than the neutral mesh");
		flip = m->ref_flips[m->nparts];
	} else
		flip = score < 0;
	GROW(m->flips, m->cap_parts, m->nparts + 1);
	m->flips[m->nparts++] = flip;
	if (flip)
		for (size_t t = first; t < m->nt; t++) {
			int tmp = m->tri[3 * t + 1];
			m->tri[3 * t + 1] = m->tri[3 * t + 2];
			m->tri[3 * t + 2] = tmp;
		}
}

void mesh_orient_closed(struct mesh *m, size_t first)
{
	double vol = 0;
	for (size_t t = first; t < m->nt; t++)
		vol += vdot(mesh_pos(m, m->tri[3 * t]), tri_normal(m, t));
	orient(m, first, vol);
}

void mesh_orient_along(struct mesh *m, size_t first, vec3 dir)
{
	double s = 0;
	for (size_t t = first; t < m->nt; t++)
		s += vdot(tri_normal(m, t), dir);
	orient(m, first, s);
}

void mesh_orient_away(struct mesh *m, size_t first, vec3 center)
{
	double s = 0;
	for (size_t t = first; t < m->nt; t++)
		s += vdot(tri_normal(m, t), vsub(tri_center(m, t), center));
	orient(m, first, s);
}

void mesh_ring_strip(struct mesh *m, int a, int b, int n, enum mat mat)
{
	for (int k = 0; k < n; k++) {
		int k1 = (k + 1) % n;
		mesh_tri(m, a + k, a + k1, b + k1, mat);
		mesh_tri(m, a + k, b + k1, b + k, mat);
	}
}

void mesh_ring_fan(struct mesh *m, int center, int a, int n, enum mat mat)
{
	for (int k = 0; k < n; k++)
		mesh_tri(m, center, a + (k + 1) % n, a + k, mat);
}

void mesh_grid(struct mesh *m, int start, int rows, int cols, enum mat mat)
{
	for (int r = 0; r + 1 < rows; r++)
		for (int c = 0; c + 1 < cols; c++) {
			int v = start + r * cols + c;
			mesh_tri(m, v, v + 1, v + cols + 1, mat);
			mesh_tri(m, v, v + cols + 1, v + cols, mat);
		}
}

void mesh_sweep(struct mesh *m, const vec3 *path, const vec3 *up, const double *sx,
                const double *sy, int n, const double (*prof)[2], int k,
                enum sweep_end start, enum sweep_end end, bool loop, enum mat mat)
{
	int rings = n;
	if (!loop && end == SWEEP_POINT)
		rings = n - 1;
	int first = (int)m->nv;
	for (int i = 0; i < rings; i++) {
		int ip = i > 0 ? i - 1 : loop ? n - 1 : 0;
		int in = i + 1 < n ? i + 1 : loop ? 0 : n - 1;
		vec3 t = vnorm(vsub(path[in], path[ip]));
		vec3 b = vnorm(vcross(up[i], t));
		vec3 u = vcross(t, b);
		for (int j = 0; j < k; j++)
			mesh_vertex(m, vadd(path[i], vadd(vscale(b, prof[j][0] * sx[i]), vscale(u, prof[j][1] * sy[i]))));
	}
	/* mesh_ring_strip(a, b) is counter-clockwise seen from outside when b
	 * follows a along the path (see mesh.h); orientation is checked anyway. */
	for (int i = 0; i + 1 < rings; i++)
		mesh_ring_strip(m, first + i * k, first + (i + 1) * k, k, mat);
	if (loop) {
		mesh_ring_strip(m, first + (rings - 1) * k, first, k, mat);
		return;
	}
	if (start == SWEEP_CAP || start == SWEEP_POINT) {
		int c = mesh_vertex(m, path[0]);
		mesh_ring_fan(m, c, first, k, mat);
	}
	if (end == SWEEP_CAP || end == SWEEP_POINT) {
		int c = mesh_vertex(m, path[n - 1]);
		int a = first + (rings - 1) * k;
		for (int j = 0; j < k; j++)
			mesh_tri(m, c, a + j, a + (j + 1) % k, mat);
	}
}

void profile_lens(double (*prof)[2], int k, double flat)
{
	for (int j = 0; j < k; j++) {
		double a = 2 * M_PI * j / k;
		double c = cos(a), s = sin(a);
		/* pointed at the edges like a lock of anime hair */
		prof[j][0] = c;
		prof[j][1] = flat * s * (0.35 + 0.65 * fabs(s));
	}
}

void profile_superellipse(double (*prof)[2], int k, double e)
{
	for (int j = 0; j < k; j++) {
		double a = 2 * M_PI * j / k;
		double c = cos(a), s = sin(a);
		prof[j][0] = copysign(pow(fabs(c), 2 / e), c);
		prof[j][1] = copysign(pow(fabs(s), 2 / e), s);
	}
}

void mesh_ellipsoid(struct mesh *m, vec3 c, vec3 r, double yaw, double pitch,
                    int segs, int rings, enum mat mat)
{
	size_t first_tri = m->nt;
	int top = mesh_vertex(m, vadd(c, roty(rotx(v3(0, r.y, 0), pitch), yaw)));
	int first = (int)m->nv;
	for (int i = 1; i < rings; i++) {
		double th = M_PI * i / rings;
		for (int j = 0; j < segs; j++) {
			double ph = 2 * M_PI * j / segs;
			vec3 p = v3(r.x * sin(th) * cos(ph), r.y * cos(th), r.z * sin(th) * sin(ph));
			mesh_vertex(m, vadd(c, roty(rotx(p, pitch), yaw)));
		}
	}
	int bottom = mesh_vertex(m, vadd(c, roty(rotx(v3(0, -r.y, 0), pitch), yaw)));
	mesh_ring_fan(m, top, first, segs, mat);
	for (int i = 0; i + 2 < rings; i++)
		mesh_ring_strip(m, first + i * segs, first + (i + 1) * segs, segs, mat);
	for (int j = 0; j < segs; j++)
		mesh_tri(m, bottom, first + (rings - 2) * segs + j, first + (rings - 2) * segs + (j + 1) % segs, mat);
	mesh_orient_closed(m, first_tri);
}

void mesh_lens(struct mesh *m, vec3 c, vec3 normal, double r, double thick, int k, enum mat mat)
{
	size_t first_tri = m->nt;
	vec3 n = vnorm(normal);
	vec3 a = vnorm(vcross(fabs(n.y) < 0.9 ? v3(0, 1, 0) : v3(1, 0, 0), n));
	vec3 b = vcross(n, a);
	int front = mesh_vertex(m, vmad(c, n, thick / 2));
	int first = (int)m->nv;
	for (int j = 0; j < k; j++) {
		double ph = 2 * M_PI * j / k;
		mesh_vertex(m, vadd(c, vadd(vscale(a, r * cos(ph)), vscale(b, r * sin(ph)))));
	}
	int back = mesh_vertex(m, vmad(c, n, -thick / 2));
	mesh_ring_fan(m, front, first, k, mat);
	for (int j = 0; j < k; j++)
		mesh_tri(m, back, first + j, first + (j + 1) % k, mat);
	/* translate to the origin for the volume test */
	mesh_orient_away(m, first_tri, c);
}

vec3 curve_at(const vec3 *ctrl, int n, double t)
{
	double f = clampd(t, 0, 1) * (n - 1);
	int i = (int)f;
	if (i >= n - 1)
		i = n - 2;
	double u = f - i;
	vec3 p0 = ctrl[i > 0 ? i - 1 : 0], p1 = ctrl[i], p2 = ctrl[i + 1], p3 = ctrl[i + 2 < n ? i + 2 : n - 1];
	double u2 = u * u, u3 = u2 * u;
	vec3 r = vscale(p1, 2);
	r = vmad(r, vsub(p2, p0), u);
	r = vmad(r, vadd(vsub(vscale(p0, 2), vscale(p1, 5)), vsub(vscale(p2, 4), p3)), u2);
	r = vmad(r, vadd(vsub(vscale(p1, 3), p0), vsub(p3, vscale(p2, 3))), u3);
	return vscale(r, 0.5);
}
