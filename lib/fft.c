/* fft.c - real FFT of a power-of-two size (see fft.h). */
#include "fft.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "die.h"

typedef float v4f __attribute__((vector_size(16)));

void rfft_init(struct rfft *f, int n)
{
	memset(f, 0, sizeof *f);
	if (n < 4 || (n & (n - 1)))
		die("rfft: size %d is not a power of two >= 4", n);
	int m = n / 2, bits = 0;
	while ((1 << bits) < m)
		bits++;
	f->n = n;
	f->m = m;
	f->rev = xmalloc(sizeof(int) * (size_t)m);
	for (int k = 0; k < m; k++) {
		int r = 0;
		for (int b = 0; b < bits; b++)
			if (k & (1 << b))
				r |= 1 << (bits - 1 - b);
		f->rev[k] = r;
	}
	f->twr = xmalloc(sizeof(float) * (size_t)m);
	f->twi = xmalloc(sizeof(float) * (size_t)m);
	for (int h = 1; h < m; h *= 2)
		for (int j = 0; j < h; j++) {
			double a = -M_PI * j / h;
			f->twr[h + j] = (float)cos(a);
			f->twi[h + j] = (float)sin(a);
		}
	f->pr = xmalloc(sizeof(float) * (size_t)(m + 1));
	f->pi = xmalloc(sizeof(float) * (size_t)(m + 1));
	for (int k = 0; k <= m; k++) {
		double a = -2 * M_PI * k / n;
		f->pr[k] = (float)cos(a);
		f->pi[k] = (float)sin(a);
	}
	f->re = xmalloc(sizeof(float) * (size_t)m);
	f->im = xmalloc(sizeof(float) * (size_t)m);
}

void rfft_free(struct rfft *f)
{
	free(f->rev);
	free(f->twr);
	free(f->twi);
	free(f->pr);
	free(f->pi);
	free(f->re);
	free(f->im);
	memset(f, 0, sizeof *f);
}

#if defined(__x86_64__) && defined(__GNUC__)
typedef float v8f __attribute__((vector_size(32)));
/* The stages of half-size 8 and up, eight butterflies at a time (the
 * same arithmetic as the 4-wide loop); returns the next half-size.  The
 * stage of half-size 4 stays 4-wide. */
__attribute__((target("avx")))
static int stages_avx(const struct rfft *f, float *re, float *im)
{
	int m = f->m, h = 4;
	for (int g = 0; g < m && h < m; g += 2 * h) {
		v4f ar, ai, br, bi, wr, wi;
		memcpy(&ar, re + g, sizeof ar);
		memcpy(&ai, im + g, sizeof ai);
		memcpy(&br, re + g + h, sizeof br);
		memcpy(&bi, im + g + h, sizeof bi);
		memcpy(&wr, f->twr + h, sizeof wr);
		memcpy(&wi, f->twi + h, sizeof wi);
		v4f tr = br * wr - bi * wi, ti = br * wi + bi * wr;
		v4f s0 = ar + tr, s1 = ai + ti, d0 = ar - tr, d1 = ai - ti;
		memcpy(re + g, &s0, sizeof s0);
		memcpy(im + g, &s1, sizeof s1);
		memcpy(re + g + h, &d0, sizeof d0);
		memcpy(im + g + h, &d1, sizeof d1);
	}
	for (h = 8; h < m; h *= 2)
		for (int g = 0; g < m; g += 2 * h)
			for (int j = 0; j < h; j += 8) {
				v8f ar, ai, br, bi, wr, wi;
				memcpy(&ar, re + g + j, sizeof ar);
				memcpy(&ai, im + g + j, sizeof ai);
				memcpy(&br, re + g + h + j, sizeof br);
				memcpy(&bi, im + g + h + j, sizeof bi);
				memcpy(&wr, f->twr + h + j, sizeof wr);
				memcpy(&wi, f->twi + h + j, sizeof wi);
				v8f tr = br * wr - bi * wi, ti = br * wi + bi * wr;
				v8f s0 = ar + tr, s1 = ai + ti, d0 = ar - tr, d1 = ai - ti;
				memcpy(re + g + j, &s0, sizeof s0);
				memcpy(im + g + j, &s1, sizeof s1);
				memcpy(re + g + h + j, &d0, sizeof d0);
				memcpy(im + g + h + j, &d1, sizeof d1);
			}
	return h;
}
static bool have_avx;
__attribute__((constructor)) static void fft_cpu_init(void) { have_avx = __builtin_cpu_supports("avx"); }
#endif

void rfft_forward(const struct rfft *f, const float *x, float (*out)[2])
{
	int m = f->m;
	float *re = f->re, *im = f->im;
	/* z[t] = x[2t] + i x[2t+1], in bit-reversed order */
	for (int t = 0; t < m; t++) {
		re[f->rev[t]] = x[2 * t];
		im[f->rev[t]] = x[2 * t + 1];
	}
	/* the first two stages together (twiddles 1 and -i) */
	for (int g = 0; g + 3 < m; g += 4) {
		float ar = re[g] + re[g + 1], ai = im[g] + im[g + 1];
		float br = re[g] - re[g + 1], bi = im[g] - im[g + 1];
		float cr = re[g + 2] + re[g + 3], ci = im[g + 2] + im[g + 3];
		float dr = re[g + 2] - re[g + 3], di = im[g + 2] - im[g + 3];
		re[g] = ar + cr; im[g] = ai + ci;
		re[g + 2] = ar - cr; im[g + 2] = ai - ci;
		/* d * -i = (di, -dr) */
		re[g + 1] = br + di; im[g + 1] = bi - dr;
		re[g + 3] = br - di; im[g + 3] = bi + dr;
	}
	if (m == 2) {
		float ar = re[0], ai = im[0];
		re[0] = ar + re[1]; im[0] = ai + im[1];
		re[1] = ar - re[1]; im[1] = ai - im[1];
	}
	int h = 4;
#if defined(__x86_64__) && defined(__GNUC__)
	if (have_avx)
		h = stages_avx(f, re, im);
#endif
	for (; h < m; h *= 2)
		for (int g = 0; g < m; g += 2 * h)
			for (int j = 0; j < h; j += 4) {
				v4f ar, ai, br, bi, wr, wi;
				memcpy(&ar, re + g + j, sizeof ar);
				memcpy(&ai, im + g + j, sizeof ai);
				memcpy(&br, re + g + h + j, sizeof br);
				memcpy(&bi, im + g + h + j, sizeof bi);
				memcpy(&wr, f->twr + h + j, sizeof wr);
				memcpy(&wi, f->twi + h + j, sizeof wi);
				v4f tr = br * wr - bi * wi, ti = br * wi + bi * wr;
				v4f s0 = ar + tr, s1 = ai + ti, d0 = ar - tr, d1 = ai - ti;
				memcpy(re + g + j, &s0, sizeof s0);
				memcpy(im + g + j, &s1, sizeof s1);
				memcpy(re + g + h + j, &d0, sizeof d0);
				memcpy(im + g + h + j, &d1, sizeof d1);
			}
	/* X[k] = E[k] + exp(-2 pi i k/n) O[k], with E = (Z[k] + conj Z[m-k]) / 2
	 * and O = (Z[k] - conj Z[m-k]) / 2i; Z[m] = Z[0] */
	out[0][0] = re[0] + im[0];
	out[0][1] = 0;
	out[m][0] = re[0] - im[0];
	out[m][1] = 0;
	int k = 1;
	for (; k + 4 <= m; k += 4) {
		/* Z[m-k-3 .. m-k] reversed, lane l = Z[m-k-l] */
		v4f zr, zi, cr, ci, pr, pim;
		memcpy(&zr, re + k, sizeof zr);
		memcpy(&zi, im + k, sizeof zi);
		memcpy(&cr, re + m - k - 3, sizeof cr);
		memcpy(&ci, im + m - k - 3, sizeof ci);
		const __attribute__((vector_size(16))) int rev4 = { 3, 2, 1, 0 };
		cr = __builtin_shuffle(cr, rev4);
		ci = -__builtin_shuffle(ci, rev4);
		memcpy(&pr, f->pr + k, sizeof pr);
		memcpy(&pim, f->pi + k, sizeof pim);
		v4f er = 0.5f * (zr + cr), ei = 0.5f * (zi + ci);
		v4f or_ = 0.5f * (zi - ci), oi = -0.5f * (zr - cr);
		v4f xr = er + pr * or_ - pim * oi, xi = ei + pr * oi + pim * or_;
		for (int l = 0; l < 4; l++) {
			out[k + l][0] = xr[l];
			out[k + l][1] = xi[l];
		}
	}
	for (; k < m; k++) {
		float zr = re[k], zi = im[k], cr = re[m - k], ci = -im[m - k];
		float er = 0.5f * (zr + cr), ei = 0.5f * (zi + ci);
		/* O = (d / i) = (di, -dr), d = (Z - conj Z') / 2 */
		float or_ = 0.5f * (zi - ci), oi = -0.5f * (zr - cr);
		out[k][0] = er + f->pr[k] * or_ - f->pi[k] * oi;
		out[k][1] = ei + f->pr[k] * oi + f->pi[k] * or_;
	}
}
