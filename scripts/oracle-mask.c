/* scripts/oracle-mask.c - the ceilings of iface-denoise, for
 * scripts/bench-denoise (built by make bench-tools against libiface.a): a mix of known
 * clean speech and noise filtered by a gain that a real suppressor cannot
 * have, on the particle filter's own grid (pfdenoise.h: 24 mel bands, 10 ms
 * frames, the same STFT, interpolation to bins and overlap-add).
 *   oracle-mask irm|noise FLOOR_DB MIX.wav CLEAN.wav OUT.wav
 * The noise is MIX - CLEAN.  irm: the ideal Wiener ("ideal ratio") mask,
 * S / (S + N) with the true speech and noise band powers of each frame: what
 * a perfect speech estimate gives.  noise: the true noise power smoothed
 * over +-50 ms (what a perfect noise tracker could know) and the power-
 * subtraction Wiener gain max(Y - N, 0) / Y: what perfect noise tracking
 * alone gives, without a model of the speech.  Each gain is floored at
 * FLOOR_DB (pf keeps -16 dB near speech). */
#include <complex.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "audio/audio.h"
#include "audio/melbank.h"
#include "audio/stft.h"
#include "denoise/pfdenoise.h"
#include "util/die.h"

enum { SMOOTH = 5 };  /* frames each side for the noise mode */

static void band_power(const struct spectrogram *sg, const struct melbank *mb, size_t t, double *band)
{
	float pow[PF_NFFT / 2 + 1];
	const float complex *X = sg->X + t * (size_t)sg->nbins;
	for (int k = 0; k < sg->nbins; k++)
		pow[k] = crealf(X[k]) * crealf(X[k]) + cimagf(X[k]) * cimagf(X[k]);
	melbank_apply(mb, pow, band);
}

int main(int argc, char **argv)
{
	set_progname(argv[0]);
	if (argc != 6 || (strcmp(argv[1], "irm") != 0 && strcmp(argv[1], "noise") != 0))
		die_usage("usage: oracle-mask irm|noise FLOOR_DB MIX CLEAN OUT");
	const bool irm = strcmp(argv[1], "irm") == 0;
	const double gmin = pow(10.0, atof(argv[2]) / 20);
	struct audio mix, clean;
	audio_read(&mix, argv[3], PF_RATE);
	audio_read(&clean, argv[4], PF_RATE);
	size_t n = mix.count < clean.count ? mix.count : clean.count;
	float *noise = xmalloc(sizeof(float) * (n ? n : 1));
	for (size_t i = 0; i < n; i++)
		noise[i] = mix.samples[i] - clean.samples[i];
	struct stft s;
	struct melbank mb;
	struct spectrogram sy, sx, sn;
	stft_init(&s, PF_FRAME, PF_HOP, PF_NFFT);
	melbank_init(&mb, PF_NFFT, PF_RATE, PF_BANDS, -1, 0);
	stft_analyze(&s, mix.samples, n, &sy);
	stft_analyze(&s, clean.samples, n, &sx);
	stft_analyze(&s, noise, n, &sn);
	const size_t T = sy.nframes;
	double *N = xmalloc(sizeof(double) * PF_BANDS * (T ? T : 1));
	for (size_t t = 0; t < T; t++)
		band_power(&sn, &mb, t, N + t * PF_BANDS);
	float bins[PF_NFFT / 2 + 1];
	double X[PF_BANDS], Y[PF_BANDS], gain[PF_BANDS];
	for (size_t t = 0; t < T; t++) {
		band_power(&sx, &mb, t, X);
		band_power(&sy, &mb, t, Y);
		for (int d = 0; d < PF_BANDS; d++) {
			double g;
			if (irm) {
				g = X[d] / (X[d] + N[t * PF_BANDS + d] + 1e-30);
			} else {
				double sum = 0;
				int count = 0;
				for (size_t u = t > SMOOTH ? t - SMOOTH : 0; u < T && u <= t + SMOOTH; u++, count++)
					sum += N[u * PF_BANDS + d];
				g = fmax(Y[d] - sum / count, 0) / (Y[d] + 1e-30);
			}
			gain[d] = fmax(g, gmin);
		}
		melbank_to_bins(&mb, gain, bins);
		float complex *Z = sy.X + t * (size_t)sy.nbins;
		for (int k = 0; k < sy.nbins; k++)
			Z[k] *= bins[k];
	}
	stft_synthesize(&s, &sy, mix.samples, n);
	mix.count = n;
	audio_write_wav(&mix, argv[5]);
	free(noise);
	free(N);
	spectrogram_free(&sy);
	spectrogram_free(&sx);
	spectrogram_free(&sn);
	melbank_free(&mb);
	stft_free(&s);
	audio_free(&mix);
	audio_free(&clean);
	return 0;
}
