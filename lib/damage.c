/* damage.c - the rectangle a change of shape weights redraws (see damage.h). */
#include "damage.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "die.h"

struct damage {
	const struct model *m;
	unsigned **touched;     /* per shape: vertex indices */
	size_t *ntouched;
	unsigned *stamp;        /* per vertex: the call that last listed it */
	unsigned generation;
};

struct damage *damage_new(const struct model *m)
{
	struct damage *d = xcalloc(1, sizeof *d);
	size_t nv = m->nvertices;
	int ns = m->nshapes;
	d->m = m;
	d->touched = xcalloc((size_t)ns + 1, sizeof *d->touched);
	d->ntouched = xcalloc((size_t)ns + 1, sizeof *d->ntouched);
	d->stamp = xcalloc(nv + 1, sizeof *d->stamp);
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

/* The blended position of vertex v with weights w, in clip space. */
static void clip_position(const struct model *m, const float *vp, const float *w, size_t v, double *c)
{
	size_t nv = m->nvertices;
	double p[3] = { m->position[3 * v], m->position[3 * v + 1], m->position[3 * v + 2] };
	for (int s = 0; s < m->nshapes; s++)
		if (w[s] != 0) {
			const float *dp = m->dposition + 3 * ((size_t)s * nv + v);
			for (int i = 0; i < 3; i++)
				p[i] += (double)w[s] * dp[i];
		}
	for (int row = 0; row < 4; row++)
		c[row] = vp[row] * p[0] + vp[4 + row] * p[1] + vp[8 + row] * p[2] + vp[12 + row];
}

enum damage_kind damage_rect(struct damage *d, const float *vp, int width, int height, double margin,
                             const float *a, const float *b, int rect[4])
{
	const struct model *m = d->m;
	if (++d->generation == 0) {   /* wrapped: forget every stamp */
		memset(d->stamp, 0, (m->nvertices + 1) * sizeof *d->stamp);
		d->generation = 1;
	}
	double lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
	bool any = false;
	for (int s = 0; s < m->nshapes; s++) {
		if (a[s] == b[s])
			continue;
		any = true;
		for (size_t k = 0; k < d->ntouched[s]; k++) {
			unsigned v = d->touched[s][k];
			if (d->stamp[v] == d->generation)
				continue;
			d->stamp[v] = d->generation;
			for (int side = 0; side < 2; side++) {
				double c[4];
				clip_position(m, vp, side ? b : a, v, c);
				if (c[3] < 1e-6)
					return DAMAGE_ALL;
				double x = (c[0] / c[3] + 1) * 0.5 * width, y = (c[1] / c[3] + 1) * 0.5 * height;
				lo[0] = fmin(lo[0], x);
				hi[0] = fmax(hi[0], x);
				lo[1] = fmin(lo[1], y);
				hi[1] = fmax(hi[1], y);
			}
		}
	}
	if (!any || lo[0] > hi[0])
		return DAMAGE_NONE;
	double x0 = floor(lo[0] - margin), y0 = floor(lo[1] - margin);
	double x1 = ceil(hi[0] + margin) + 1, y1 = ceil(hi[1] + margin) + 1;
	rect[0] = (int)fmax(0, fmin(width, x0));
	rect[1] = (int)fmax(0, fmin(height, y0));
	rect[2] = (int)fmax(0, fmin(width, x1));
	rect[3] = (int)fmax(0, fmin(height, y1));
	return rect[0] < rect[2] && rect[1] < rect[3] ? DAMAGE_RECT : DAMAGE_NONE;
}

void damage_free(struct damage *d)
{
	if (!d)
		return;
	for (int s = 0; s < d->m->nshapes; s++)
		free(d->touched[s]);
	free(d->touched);
	free(d->ntouched);
	free(d->stamp);
	free(d);
}
