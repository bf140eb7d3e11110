/* tests/fuzz/audio.c - audio files through libsndfile (audio_read: WAV,
 * FLAC, OGG, AIFF, ... at the file's rate and converted to 16 kHz, as
 * every stage reads a recording).  What is accepted has a rate within
 * [AUDIO_RATE_MIN, AUDIO_RATE_MAX] and finite samples, within
 * +-AUDIO_SAMPLE_MAX as read. */
#include <math.h>

#include "audio/audio.h"
#include "fuzz.h"

static const char *path;

static void read(void *rate)
{
	struct audio a;
	audio_read(&a, path, (int)(intptr_t)rate);
	fuzz_require(a.rate >= AUDIO_RATE_MIN && a.rate <= AUDIO_RATE_MAX, "a sample rate out of range was accepted");
	/* (a converted take may ring a little past the file's peak) */
	for (size_t i = 0; i < a.count; i++)
		fuzz_require(isfinite(a.samples[i]) && (rate || fabsf(a.samples[i]) <= AUDIO_SAMPLE_MAX),
		             "a sample out of range was accepted");
	audio_free(&a);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_file(data, size, "input.audio");
	fuzz_call(read, (void *)(intptr_t)16000);
	fuzz_call(read, (void *)(intptr_t)0);
	return 0;
}
