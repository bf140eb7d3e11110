/* audio.h - audio in and out.  Input: any file libsndfile reads (WAV, FLAC,
 * OGG, AIFF, ...), any rate and channel count, from a path or a pipe;
 * channels are averaged to mono and the rate converted with libsoxr, whole
 * (audio_read) or block by block (audio_stream, for takes of hours).
 * Output: a complete 16-bit PCM (or 32-bit float) WAV, written only once
 * it is whole, from samples held whole or given block by block.
 */
#ifndef IFACE_AUDIO_H
#define IFACE_AUDIO_H

#include <stdbool.h>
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

/* The same take block by block, in memory that does not grow with its
 * length (only standard input is held whole, in its file's bytes, so that
 * it can be read again): the same samples as audio_read (the same checks,
 * libsoxr's high-quality conversion, round(frames * rate / file rate)
 * samples in all) and the same messages, the cut-off WAV at the end. */
struct audio_stream {
	int rate;             /* of the samples handed out */
	int source_rate, source_channels;
	size_t expected;      /* the samples the header promises, at most as many
	                         as the file has bytes; 0 when unknown: a hint */
	double read_seconds;  /* CPU time spent opening, reading, converting */
	struct audio_source *source;   /* private (audio.c) */
};
void audio_stream_open(struct audio_stream *s, const char *path, int rate);
/* Up to max samples into buf; fewer only at the end, 0 there. */
size_t audio_stream_read(struct audio_stream *s, float *buf, size_t max);
/* The rest of the take into a (as audio_read gives it). */
void audio_stream_read_all(struct audio_stream *s, struct audio *a);
/* Back to the first sample, for another pass over the take, at rate (0
 * keeps the stream's). */
void audio_stream_rewind(struct audio_stream *s, int rate);
void audio_stream_close(struct audio_stream *s);
/* Write a as 16-bit PCM WAV to path ("-" is standard output), atomically. */
void audio_write_wav(const struct audio *a, const char *path);
/* The same as 32-bit float samples, never clipped: for a mix louder than
 * full scale that must keep its level. */
void audio_write_wav_float(const struct audio *a, const char *path);
/* A WAV written block by block (in a spool file: output.h), reaching path
 * ("-" is standard output) only at audio_writer_commit. */
struct audio_writer { struct audio_sink *sink; /* private (audio.c) */ };
void audio_writer_open(struct audio_writer *w, const char *path, int rate, bool float_samples);
void audio_writer_write(struct audio_writer *w, const float *samples, size_t n);
void audio_writer_commit(struct audio_writer *w);
void audio_free(struct audio *a);

/* Root-mean-square amplitude of samples [from, to) (clamped to the audio). */
double audio_rms(const struct audio *a, double from_seconds, double to_seconds);
double audio_duration(const struct audio *a);

#endif
