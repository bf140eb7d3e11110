/* logmmse.c - log-MMSE spectral amplitude estimator with minimum-statistics
 * noise tracking (logmmse.h). */
#include "denoise/logmmse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "audio/stft.h"
#include "denoise/minstat.h"
#include "util/die.h"

enum { FRAME = 480, HOP = 160, NFFT = 512 };
static const double ALPHA_DD = 0.98;   /* decision-directed smoothing */
static const double XI_MIN = 0.003162; /* -25 dB a priori SNR floor */

void logmmse_default_options(struct logmmse_options *o)
{
	o->floor_db = -25;
}

double expint_e1(double x)
{
	if (x <= 0)
		return INFINITY;
	if (x < 1) {
		/* power series: -gamma - ln x + sum (-1)^(k+1) x^k / (k k!) */
		double sum = 0, term = 1;
		for (int k = 1; k < 40; k++) {
			term *= -x / k;
			sum -= term / k;
			if (fabs(term) < 1e-16)
				break;
		}
		return -0.57721566490153286 - log(x) + sum;
	}
	/* continued fraction (modified Lentz), converges fast for x >= 1 */
	double b = x + 1, c = 1e300, d = 1 / b, h = d;
	for (int i = 1; i < 200; i++) {
		double a = -(double)i * i;
		b += 2;
		d = 1 / (a * d + b);
		c = b + a / c;
		double del = c * d;
		h *= del;
		if (fabs(del - 1) < 1e-15)
			break;
	}
	return h * exp(-x);
}

void logmmse_denoise(float *x, size_t count, const struct logmmse_options *o)
{
	struct stft s;
	struct spectrogram sg;
	stft_init(&s, FRAME, HOP, NFFT);
	stft_analyze(&s, x, count, &sg);
	const int nb = sg.nbins;
	double *noise = xmalloc(sizeof(double) * (size_t)nb);
	double *power = xmalloc(sizeof(double) * (size_t)nb);
	double *prev_amp2 = xmalloc(sizeof(double) * (size_t)nb);  /* |A^|^2 of the previous frame */
	double gmin = pow(10.0, o->floor_db / 20.0);
	/* start from the quietest frames, as the particle filter does */
	spectrogram_quiet_power(&sg, 0.1, noise);
	struct minstat ms;
	minstat_init(&ms, nb, noise, MINSTAT_SUBLEN);
	memcpy(prev_amp2, noise, sizeof(double) * (size_t)nb);
	for (size_t t = 0; t < sg.nframes; t++) {
		float complex *X = sg.X + t * (size_t)nb;
		for (int k = 0; k < nb; k++)
			power[k] = (double)crealf(X[k]) * crealf(X[k]) + (double)cimagf(X[k]) * cimagf(X[k]);
		minstat_update(&ms, power, noise);
		for (int k = 0; k < nb; k++) {
			double p = power[k];
			double gamma = fmin(p / noise[k], 1e6);
			double xi = ALPHA_DD * prev_amp2[k] / noise[k] + (1 - ALPHA_DD) * fmax(gamma - 1, 0);
			if (xi < XI_MIN)
				xi = XI_MIN;
			double v = xi * gamma / (1 + xi);
			double g = xi / (1 + xi) * exp(0.5 * expint_e1(fmax(v, 1e-10)));
			if (g > 1)
				g = 1;
			prev_amp2[k] = g * g * p;
			if (g < gmin)
				g = gmin;
			X[k] *= (float)g;
		}
	}
	stft_synthesize(&s, &sg, x, count);
	minstat_free(&ms);
	free(noise);
	free(power);
	free(prev_amp2);
	spectrogram_free(&sg);
	stft_free(&s);
}
