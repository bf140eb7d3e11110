/* audio.h - audio in and out.  Input: any file libsndfile reads (WAV, FLAC,
 * OGG, AIFF, ...), any rate and channel count, from a path or a pipe;
 * channels are averaged to mono and the rate converted with libsoxr.
 * Output: a complete 16-bit PCM (or 32-bit float) WAV, written only once
 * it is whole.
 */
#ifndef IFACE_AUDIO_H
#define IFACE_AUDIO_H

#include <stddef.h>

/* What audio_read accepts (man/iface-formats.5, "Audio"): a sample rate
 * that can carry speech and that a converter handles; at most
 * AUDIO_FRAMES_MAX frames (a take of hours, not a decompression bomb);
 * samples, after the channels are averaged, finite and within
 * +-AUDIO_SAMPLE_MAX (36 dB over full scale: float files may go past 1,
 * no recording goes that far, and squares of such numbers would overflow
 * the front ends' sums). */
#define AUDIO_RATE_MIN 4000
#define AUDIO_RATE_MAX 768000
#define AUDIO_FRAMES_MAX ((size_t)1 << 29)
#define AUDIO_SAMPLE_MAX 64.0f

struct audio {
	float *samples;      /* mono, nominally in [-1, 1] */
	size_t count;
	int rate;            /* Hz */
	int source_rate;     /* rate of the file before conversion */
	int source_channels;
};

/* Read path ("-" is standard input) as mono at rate Hz (0 keeps the file's
 * rate).  Unreadable or non-audio input dies with "prog: path: why" (exit 2),
 * and so does what the limits above refuse, and a WAV cut off in its data
 * (one whose data chunk promises more than the file holds, unless the
 * length is a recorder's stand-in for "unknown": see audio.c). */
void audio_read(struct audio *a, const char *path, int rate);
/* Convert a to a new rate in place (libsoxr, high quality). */
void audio_resample(struct audio *a, int rate);
/* Write a as 16-bit PCM WAV to path ("-" is standard output), atomically. */
void audio_write_wav(const struct audio *a, const char *path);
/* The same as 32-bit float samples, never clipped: for a mix louder than
 * full scale that must keep its level. */
void audio_write_wav_float(const struct audio *a, const char *path);
void audio_free(struct audio *a);

/* Root-mean-square amplitude of samples [from, to) (clamped to the audio). */
double audio_rms(const struct audio *a, double from_seconds, double to_seconds);
double audio_duration(const struct audio *a);

#endif
