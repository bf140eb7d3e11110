/* scripts/booth-take.c - a booth-shaped noisy take for scripts/bench-noise
 * (built by it against libiface.a): the clean line with LEAD seconds of
 * noise before it and TAIL after it, the noise over the whole take, at
 * each SNR of a list, the SNR measured over the speech only.
 *
 *   booth-take OUT CLEAN.wav SPEECH_FROM SPEECH_TO LEAD TAIL "SNRS" NOISE@OFFSET...
 *
 * CLEAN is read at 16 kHz; [SPEECH_FROM, SPEECH_TO) (seconds in CLEAN) is
 * where its speech is (from its clean alignment: the first phone after the
 * begin silence to the end silence).  LEAD and TAIL are measured from the
 * speech: CLEAN's own silence before and after it is part of them (cut
 * where it is longer; before 2026-12-18 a Common Voice clip's second of
 * silence came on top of LEAD).  The lead-in and tail hold CLEAN's own
 * background as well (its samples before SPEECH_FROM - 50 ms, played
 * forwards and backwards in turn), when it has at least 100 ms of it, so
 * that a recording's room tone does not stop where the line was cut.  Each NOISE is read from OFFSET
 * seconds on for the take's length (wrapping round at its end) and scaled
 * to unit RMS over that stretch; the NOISEs are summed (babble of N
 * talkers: N files at one level).  For each SNR (dB) of the list, the noise
 * is scaled so that the speech's power over its speech span is SNR dB over
 * the noise's long-term power (over the whole take; BOOTH_NOISE_LEVEL=speech:
 * over the speech span's samples only, as before 2026-12-18; BOOTH_VERBOSE=1
 * prints how far the two differ), added, and the take
 * written to OUT-SNR.wav (16-bit PCM; a take whose peak would pass 0.95 is
 * scaled down whole, speech and noise alike, so the SNR stays).  OUT-clean.wav
 * is the same take without the added noise (the line with its room tone
 * before and after it): the clean reference is aligned on it, so that the
 * reference and the noisy take have the same lead-in and length.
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
	size_t s0 = (size_t)lround(from * RATE), s1 = (size_t)lround(to * RATE);
	if (s1 > clean.count)
		s1 = clean.count;
	if (s0 >= s1)
		die_usage("booth-take: empty speech span [%g, %g)", from, to);
	/* LEAD and TAIL are the noise before and after the speech itself: the
	 * recording's own silence counts in them (it is cut where longer, and
	 * room tone added where shorter).  CLEAN's samples [c0, c1) lie at
	 * [pre, pre + c1 - c0) of the take, its speech at [lead, lead + s1 - s0). */
	size_t c0 = s0 > lead ? s0 - lead : 0, c1 = s1 + tail < clean.count ? s1 + tail : clean.count;
	size_t pre = lead - (s0 - c0), n = lead + (s1 - s0) + tail;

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
	/* the speech's power over its span; the noise's at its long-term level,
	 * over the whole take (a hall's noise does not follow the line), or with
	 * BOOTH_NOISE_LEVEL=speech over the same samples as the speech (what
	 * the figures before 2026-12-18 used: a noise that happens to be quiet
	 * under the line is then made loud everywhere else) */
	const char *level = getenv("BOOTH_NOISE_LEVEL");
	double ps = 0, pn_speech = 0, pn_take = 0;
	for (size_t i = s0; i < s1; i++) {
		ps += (double)clean.samples[i] * clean.samples[i];
		pn_speech += noise[pre - c0 + i] * noise[pre - c0 + i];
	}
	for (size_t i = 0; i < n; i++)
		pn_take += noise[i] * noise[i];
	pn_take *= (double)(s1 - s0) / (double)n;
	double pn = level && !strcmp(level, "speech") ? pn_speech : pn_take;
	if (getenv("BOOTH_VERBOSE") && pn_speech > 0 && pn_take > 0)
		fprintf(stderr, "booth-take: %s: noise under the speech %+.1f dB from its level over the take\n", out,
		        10 * log10(pn_speech / pn_take));
	if (ps <= 0 || pn <= 0)
		die_usage("booth-take: no speech or no noise over the speech span");

	/* the recording's own background under the lead-in and tail */
	size_t bg = s0 > 800 ? s0 - 800 : 0;
	float *pad = calloc(n, sizeof *pad);
	if (!pad)
		die("out of memory");
	for (size_t i = 0; i < n && bg >= 1600; i++) {
		if (i >= pre && i < pre + (c1 - c0))
			continue;
		size_t k = i % (2 * bg);
		pad[i] = clean.samples[k < bg ? k : 2 * bg - 1 - k];
	}

	struct audio take = { .samples = malloc(n * sizeof(float)), .count = n, .rate = RATE };
	if (!take.samples)
		die("out of memory");
	char path[4096];
	for (size_t i = 0; i < n; i++)
		take.samples[i] = i >= pre && i < pre + (c1 - c0) ? clean.samples[c0 + i - pre] : pad[i];
	snprintf(path, sizeof path, "%s-clean.wav", out);
	audio_write_wav(&take, path);
	char *list = strdup(argv[7]);
	for (char *tok = strtok(list, " ,"); tok; tok = strtok(NULL, " ,")) {
		double snr = number(tok, "SNR");
		double g = sqrt(ps / (pn * pow(10, snr / 10))), peak = 0;
		for (size_t i = 0; i < n; i++) {
			double v = g * noise[i] + (i >= pre && i < pre + (c1 - c0) ? clean.samples[c0 + i - pre] : pad[i]);
			take.samples[i] = (float)v;
			peak = fmax(peak, fabs(v));
		}
		if (peak > 0.95)
			for (size_t i = 0; i < n; i++)
				take.samples[i] *= (float)(0.95 / peak);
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
