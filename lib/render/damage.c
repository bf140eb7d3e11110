/* damage.c - what a change of shape weights redraws (see damage.h). */
#include "render/damage.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

struct damage {
	const struct model *m;
	float vp[16];
	int width, height;
	double margin;
	unsigned **touched;     /* per shape: vertex indices */
	size_t *ntouched;
	unsigned *stamp;        /* per vertex: the call that last listed it */
	unsigned *moved;        /* the vertices moved_vertices listed */
	unsigned generation;
	float *base_xy;         /* the neutral's vertices in window pixels (NAN: behind the eye) */
	float *xy;              /* with the weights of the last damage_cull, where stamp says so */
};

/* The blended position of vertex v with weights w in window pixels;
 * false when it is behind the eye. */
static bool window_position(const struct damage *d, const float *w, size_t v, double *x, double *y)
{
	const struct model *m = d->m;
	size_t nv = m->nvertices;
	double p[3] = { m->position[3 * v], m->position[3 * v + 1], m->position[3 * v + 2] };
	for (int s = 0; w && s < m->nshapes; s++)
		if (w[s] != 0) {
			const float *dp = m->dposition + 3 * ((size_t)s * nv + v);
			for (int i = 0; i < 3; i++)
				p[i] += (double)w[s] * dp[i];
		}
	double c[4];
	for (int row = 0; row < 4; row++)
		c[row] = d->vp[row] * p[0] + d->vp[4 + row] * p[1] + d->vp[8 + row] * p[2] + d->vp[12 + row];
	if (!(c[3] > 1e-6))
		return false;
	*x = (c[0] / c[3] + 1) * 0.5 * d->width;
	*y = (c[1] / c[3] + 1) * 0.5 * d->height;
	return true;
}

struct damage *damage_new(const struct model *m, const float *vp, int width, int height, double margin)
{
	struct damage *d = xcalloc(1, sizeof *d);
	size_t nv = m->nvertices;
	int ns = m->nshapes;
	d->m = m;
	memcpy(d->vp, vp, sizeof d->vp);
	d->width = width;
	d->height = height;
	d->margin = margin;
	d->touched = xcalloc((size_t)ns + 1, sizeof *d->touched);
	d->ntouched = xcalloc((size_t)ns + 1, sizeof *d->ntouched);
	d->stamp = xcalloc(nv + 1, sizeof *d->stamp);
	d->moved = xmalloc((nv + 1) * sizeof *d->moved);
	d->base_xy = xmalloc((2 * nv + 1) * sizeof(float));
	d->xy = xmalloc((2 * nv + 1) * sizeof(float));
	for (size_t v = 0; v < nv; v++) {
		double x, y;
		bool ok = window_position(d, NULL, v, &x, &y);
		d->base_xy[2 * v] = ok ? (float)x : NAN;
		d->base_xy[2 * v + 1] = ok ? (float)y : NAN;
	}
	unsigned char *moved = xmalloc(nv + 1), *mark = xmalloc(nv + 1);
	for (int s = 0; s < ns; s++) {
		const float *dp = m->dposition + 3 * (size_t)s * nv, *dn = m->dnormal + 3 * (size_t)s * nv;
		for (size_t v = 0; v < nv; v++) {
			const float *p = dp + 3 * v, *n = dn + 3 * v;
			moved[v] = p[0] != 0 || p[1] != 0 || p[2] != 0 || n[0] != 0 || n[1] != 0 || n[2] != 0;
		}
		memset(mark, 0, nv);
		for (size_t t = 0; t + 2 < m->nindices; t += 3) {
			const unsigned *tri = m->indices + t;
			if (moved[tri[0]] || moved[tri[1]] || moved[tri[2]])
				mark[tri[0]] = mark[tri[1]] = mark[tri[2]] = 1;
		}
		size_t n = 0;
		for (size_t v = 0; v < nv; v++)
			n += mark[v];
		d->touched[s] = xmalloc((n + 1) * sizeof(unsigned));
		for (size_t v = 0; v < nv; v++)
			if (mark[v])
				d->touched[s][d->ntouched[s]++] = (unsigned)v;
	}
	free(moved);
	free(mark);
	return d;
}

/* A new stamp generation: no vertex is listed yet. */
static void next_generation(struct damage *d)
{
	if (++d->generation == 0) {   /* wrapped: forget every stamp */
		memset(d->stamp, 0, (d->m->nvertices + 1) * sizeof *d->stamp);
		d->generation = 1;
	}
}

/* The vertices of the shapes whose weight differs between a and b (b NULL:
 * all zeros), each once, into d->moved; they are stamped with a new
 * generation.  Returns their count. */
static size_t moved_vertices(struct damage *d, const float *a, const float *b)
{
	const struct model *m = d->m;
	next_generation(d);
	size_t n = 0;
	for (int s = 0; s < m->nshapes; s++) {
		if (a[s] == (b ? b[s] : 0))
			continue;
		for (size_t k = 0; k < d->ntouched[s]; k++) {
			unsigned v = d->touched[s][k];
			if (d->stamp[v] != d->generation) {
				d->stamp[v] = d->generation;
				d->moved[n++] = v;
			}
		}
	}
	return n;
}

enum damage_kind damage_rect(struct damage *d, const float *a, const float *b, int rect[4])
{
	double lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
	size_t n = moved_vertices(d, a, b);
	for (size_t k = 0; k < n; k++)
		for (int side = 0; side < 2; side++) {
			double x, y;
			if (!window_position(d, side ? b : a, d->moved[k], &x, &y))
				return DAMAGE_ALL;
			lo[0] = fmin(lo[0], x);
			hi[0] = fmax(hi[0], x);
			lo[1] = fmin(lo[1], y);
			hi[1] = fmax(hi[1], y);
		}
	if (lo[0] > hi[0])
		return DAMAGE_NONE;
	double x0 = floor(lo[0] - d->margin), y0 = floor(lo[1] - d->margin);
	double x1 = ceil(hi[0] + d->margin) + 1, y1 = ceil(hi[1] + d->margin) + 1;
	rect[0] = (int)fmax(0, fmin(d->width, x0));
	rect[1] = (int)fmax(0, fmin(d->height, y0));
	rect[2] = (int)fmax(0, fmin(d->width, x1));
	rect[3] = (int)fmax(0, fmin(d->height, y1));
	return rect[0] < rect[2] && rect[1] < rect[3] ? DAMAGE_RECT : DAMAGE_NONE;
}

size_t damage_cull(struct damage *d, const float *w, const int rect[4], unsigned *out, size_t *group_first,
                   size_t *group_count, size_t *outlined)
{
	const struct model *m = d->m;
	/* where the vertices that the weights move are now */
	size_t nmoved = moved_vertices(d, w, NULL);
	for (size_t k = 0; k < nmoved; k++) {
		unsigned v = d->moved[k];
		double x, y;
		bool ok = window_position(d, w, v, &x, &y);
		d->xy[2 * v] = ok ? (float)x : NAN;
		d->xy[2 * v + 1] = ok ? (float)y : NAN;
	}
	/* a triangle can draw into rect when its box grown by the margin meets it */
	float rx0 = (float)(rect[0] - d->margin - 1), ry0 = (float)(rect[1] - d->margin - 1);
	float rx1 = (float)(rect[2] + d->margin + 1), ry1 = (float)(rect[3] + d->margin + 1);
	size_t n = 0;
	*outlined = 0;
	for (size_t g = 0; g < m->ngroups; g++) {
		const struct model_group *gr = &m->groups[g];
		group_first[g] = n;
		for (size_t t = gr->first; t + 2 < gr->first + gr->count; t += 3) {
			const unsigned *tri = m->indices + t;
			float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
			bool keep = false;
			for (int k = 0; k < 3; k++) {
				unsigned v = tri[k];
				const float *p = d->stamp[v] == d->generation ? d->xy + 2 * v : d->base_xy + 2 * v;
				if (isnan(p[0])) {
					keep = true;   /* behind the eye: let the GPU clip it */
					break;
				}
				x0 = fminf(x0, p[0]);
				x1 = fmaxf(x1, p[0]);
				y0 = fminf(y0, p[1]);
				y1 = fmaxf(y1, p[1]);
			}
			if (!keep && (x1 < rx0 || x0 > rx1 || y1 < ry0 || y0 > ry1))
				continue;
			memcpy(out + n, tri, 3 * sizeof *tri);
			n += 3;
			if (t < m->outlined)
				*outlined += 3;
		}
		group_count[g] = n - group_first[g];
	}
	return n;
}

void damage_free(struct damage *d)
{
	if (!d)
		return;
	for (int s = 0; s < d->m->nshapes; s++)
		free(d->touched[s]);
	free(d->touched);
	free(d->moved);
	free(d->ntouched);
	free(d->stamp);
	free(d->base_xy);
	free(d->xy);
	free(d);
}
