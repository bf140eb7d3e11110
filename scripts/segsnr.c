/* scripts/segsnr.c - segmental SNR of a processed signal against its clean
 * reference, for scripts/bench-denoise (built by make bench-tools against libiface.a).
 *   segsnr CLEAN.wav TEST.wav  ->  "SEGSNR_DB"
 * 30 ms frames every 15 ms at 16 kHz; frames whose clean energy is 40 dB
 * under the loudest are left out; each frame's SNR clamped to [-10, 35] dB
 * (the usual definition, e.g. Loizou 2007, ch. 10). */
#include <math.h>
#include <stdio.h>

#include "audio/audio.h"
#include "util/die.h"

int main(int argc, char **argv)
{
	set_progname(argv[0]);
	if (argc != 3)
		die_usage("usage: segsnr CLEAN TEST");
	struct audio c, t;
	audio_read(&c, argv[1], 16000);
	audio_read(&t, argv[2], 16000);
	size_t n = c.count < t.count ? c.count : t.count, len = 480, hop = 240;
	double top = 0;
	for (size_t s = 0; s + len <= n; s += hop) {
		double e = 0;
		for (size_t i = s; i < s + len; i++)
			e += (double)c.samples[i] * c.samples[i];
		if (e > top)
			top = e;
	}
	double sum = 0;
	size_t frames = 0;
	for (size_t s = 0; s + len <= n; s += hop) {
		double e = 0, r = 0;
		for (size_t i = s; i < s + len; i++) {
			double d = (double)c.samples[i] - t.samples[i];
			e += (double)c.samples[i] * c.samples[i];
			r += d * d;
		}
		if (e < top * 1e-4)
			continue;
		double snr = 10 * log10((e + 1e-20) / (r + 1e-20));
		sum += fmin(fmax(snr, -10), 35);
		frames++;
	}
	printf("%.2f\n", frames ? sum / (double)frames : 0.0);
	return 0;
}
