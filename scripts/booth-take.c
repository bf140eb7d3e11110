/* scripts/booth-take.c - a booth-shaped noisy take for scripts/bench-noise
 * (built by it against libiface.a): the clean line with LEAD seconds of
 * noise before it and TAIL after it, the noise over the whole take, at
 * each SNR of a list, the SNR measured over the speech only.
 *
 *   booth-take OUT CLEAN.wav SPEECH_FROM SPEECH_TO LEAD TAIL "SNRS" NOISE@OFFSET...
 *
 * CLEAN is read at 16 kHz; [SPEECH_FROM, SPEECH_TO) (seconds in CLEAN) is
 * where its speech is (from its clean alignment: the first phone after the
 * begin silence to the end silence).  The lead-in and tail hold CLEAN's own
 * background as well (its samples before SPEECH_FROM - 50 ms, played
 * forwards and backwards in turn), when it has at least 100 ms of it, so
 * that a recording's room tone does not stop where the line was cut.  Each NOISE is read from OFFSET
 * seconds on for the take's length (wrapping round at its end) and scaled
 * to unit RMS over that stretch; the NOISEs are summed (babble of N
 * talkers: N files at one level).  For each SNR (dB) of the list, the noise
 * is scaled so that the speech's power over its speech span is SNR dB over
 * the noise's power over the same samples of the take, added, and the take
 * written to OUT-SNR.wav (16-bit PCM; a take whose peak would pass 0.95 is
 * scaled down whole, speech and noise alike, so the SNR stays).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "audio/audio.h"
#include "util/die.h"

#define RATE 16000

static double number(const char *s, const char *what)
{
	char *end;
	double v = strtod(s, &end);
	if (end == s || *end || !isfinite(v))
		die_usage("booth-take: %s: not a number: %s", what, s);
	return v;
}

int main(int argc, char **argv)
{
	set_progname(argv[0]);
	if (argc < 9)
		die_usage("usage: booth-take OUT CLEAN SPEECH_FROM SPEECH_TO LEAD TAIL \"SNRS\" NOISE@OFFSET...");
	const char *out = argv[1];
	struct audio clean;
	audio_read(&clean, argv[2], RATE);
	double from = number(argv[3], "speech start"), to = number(argv[4], "speech end");
	size_t lead = (size_t)lround(number(argv[5], "lead") * RATE), tail = (size_t)lround(number(argv[6], "tail") * RATE);
	size_t n = lead + clean.count + tail;
	size_t s0 = (size_t)lround(from * RATE), s1 = (size_t)lround(to * RATE);
	if (s1 > clean.count)
		s1 = clean.count;
	if (s0 >= s1)
		die_usage("booth-take: empty speech span [%g, %g)", from, to);

	double *noise = calloc(n, sizeof *noise);
	if (!noise)
		die("out of memory");
	for (int k = 8; k < argc; k++) {
		char *at = strrchr(argv[k], '@');
		if (!at)
			die_usage("booth-take: %s: NOISE@OFFSET expected", argv[k]);
		*at = 0;
		struct audio a;
		audio_read(&a, argv[k], RATE);
		size_t off = (size_t)lround(number(at + 1, "offset") * RATE);
		if (a.count == 0)
			die_usage("booth-take: %s is empty", argv[k]);
		double e = 0;
		for (size_t i = 0; i < n; i++) {
			double v = a.samples[(off + i) % a.count];
			e += v * v;
		}
		double g = e > 0 ? 1 / sqrt(e / (double)n) : 0;
		for (size_t i = 0; i < n; i++)
			noise[i] += g * a.samples[(off + i) % a.count];
		audio_free(&a);
	}
	double ps = 0, pn = 0;
	for (size_t i = s0; i < s1; i++) {
		ps += (double)clean.samples[i] * clean.samples[i];
		pn += noise[lead + i] * noise[lead + i];
	}
	if (ps <= 0 || pn <= 0)
		die_usage("booth-take: no speech or no noise over the speech span");

	/* the recording's own background under the lead-in and tail */
	size_t bg = s0 > 800 ? s0 - 800 : 0;
	float *pad = calloc(n, sizeof *pad);
	if (!pad)
		die("out of memory");
	for (size_t i = 0; i < n && bg >= 1600; i++) {
		if (i >= lead && i < lead + clean.count)
			continue;
		size_t k = i % (2 * bg);
		pad[i] = clean.samples[k < bg ? k : 2 * bg - 1 - k];
	}

	struct audio take = { .samples = malloc(n * sizeof(float)), .count = n, .rate = RATE };
	if (!take.samples)
		die("out of memory");
	char *list = strdup(argv[7]);
	for (char *tok = strtok(list, " ,"); tok; tok = strtok(NULL, " ,")) {
		double snr = number(tok, "SNR");
		double g = sqrt(ps / (pn * pow(10, snr / 10))), peak = 0;
		for (size_t i = 0; i < n; i++) {
			double v = g * noise[i] + (i >= lead && i < lead + clean.count ? clean.samples[i - lead] : pad[i]);
			take.samples[i] = (float)v;
			peak = fmax(peak, fabs(v));
		}
		if (peak > 0.95)
			for (size_t i = 0; i < n; i++)
				take.samples[i] *= (float)(0.95 / peak);
		char path[4096];
		snprintf(path, sizeof path, "%s-%s.wav", out, tok);
		audio_write_wav(&take, path);
	}
	free(list);
	free(take.samples);
	free(noise);
	free(pad);
	audio_free(&clean);
	return 0;
}
