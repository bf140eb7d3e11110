/* minstat.h - minimum-statistics noise power tracking (after R. Martin,
 * 2001, simplified): per value (FFT bin or mel band), the power smoothed
 * over frames (alpha 0.85) and its minimum over the last ~1.5 s (8
 * sub-windows of 19 frames), times a bias factor of 1.5.  Used by the
 * log-MMSE baseline per bin and by the particle filter per mel band (as the
 * slow anchor of its transition). */
#ifndef IFACE_MINSTAT_H
#define IFACE_MINSTAT_H

enum { MINSTAT_SUBWIN = 8, MINSTAT_SUBLEN = 19 };

struct minstat {
	int n;
	int sub_pos, sub_idx, sublen;
	double *smooth, *cur, *submin;  /* n, n, n x MINSTAT_SUBWIN */
};

/* Start n trackers at the noise powers init[0..n); the minimum is searched
 * over MINSTAT_SUBWIN sub-windows of sublen frames (MINSTAT_SUBLEN: 1.5 s). */
void minstat_init(struct minstat *m, int n, const double *init, int sublen);
/* Feed one frame of powers p[0..n); the noise estimates go to noise[0..n). */
void minstat_update(struct minstat *m, const double *p, double *noise);
void minstat_free(struct minstat *m);

#endif
