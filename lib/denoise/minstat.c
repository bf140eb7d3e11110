/* minstat.c - minimum-statistics noise tracking (minstat.h). */
#include "denoise/minstat.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

static const double ALPHA_S = 0.85;   /* periodogram smoothing */
static const double BIAS = 1.5;       /* bias compensation of the minimum */

void minstat_init(struct minstat *m, int n, const double *init, int sublen)
{
	memset(m, 0, sizeof *m);
	m->sublen = sublen > 0 ? sublen : 1;
	m->n = n;
	m->smooth = xmalloc(sizeof(double) * (size_t)n);
	m->cur = xmalloc(sizeof(double) * (size_t)n);
	m->submin = xmalloc(sizeof(double) * (size_t)n * MINSTAT_SUBWIN);
	for (int k = 0; k < n; k++) {
		double v = fmax(init[k], 1e-20) / BIAS;
		m->smooth[k] = m->cur[k] = v;
		for (int u = 0; u < MINSTAT_SUBWIN; u++)
			m->submin[u * n + k] = v;
	}
}

void minstat_update(struct minstat *m, const double *p, double *noise)
{
	const int n = m->n;
	for (int k = 0; k < n; k++) {
		m->smooth[k] = ALPHA_S * m->smooth[k] + (1 - ALPHA_S) * p[k];
		if (m->smooth[k] < m->cur[k])
			m->cur[k] = m->smooth[k];
		double lo = m->cur[k];
		for (int u = 0; u < MINSTAT_SUBWIN; u++)
			if (m->submin[u * n + k] < lo)
				lo = m->submin[u * n + k];
		noise[k] = fmax(BIAS * lo, 1e-20);
	}
	if (++m->sub_pos == m->sublen) {
		/* close the sub-window: remember its minimum, start a new one */
		for (int k = 0; k < n; k++) {
			m->submin[m->sub_idx * n + k] = m->cur[k];
			m->cur[k] = m->smooth[k];
		}
		m->sub_idx = (m->sub_idx + 1) % MINSTAT_SUBWIN;
		m->sub_pos = 0;
	}
}

void minstat_free(struct minstat *m)
{
	free(m->smooth);
	free(m->cur);
	free(m->submin);
	memset(m, 0, sizeof *m);
}
