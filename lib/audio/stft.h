/* stft.h - short-time Fourier analysis and overlap-add synthesis with
 * perfect reconstruction, through FFTW3 (single precision r2c/c2r).
 *
 * Frames of n samples every hop samples (n a multiple of hop, n/hop >= 2),
 * zero-padded to nfft.  Analysis and synthesis both use the window
 * sqrt(hann(n) * 2 hop / n) (periodic Hann), so that with unmodified spectra
 * the overlap-add gives the input back exactly (to rounding).  Frame t covers
 * input samples [t hop - (n - hop), t hop + hop): the first frames reach
 * before sample 0 (zeros) so every sample is covered by n/hop frames and
 * the output is aligned with the input sample for sample (no delay).
 */
#ifndef IFACE_STFT_H
#define IFACE_STFT_H

#include <complex.h>
#include <stdbool.h>
#include <stddef.h>

#include "audio/audio.h"

struct stft {
	int n, hop, nfft, nbins;  /* nbins = nfft/2 + 1 */
	float *window;
	float *frame;             /* nfft real samples (FFTW-aligned) */
	float complex *spec;      /* nbins (FFTW-aligned) */
	void *fwd, *inv;          /* fftwf_plan */
};

/* A whole signal's spectra: frame t is X[t * nbins .. t * nbins + nbins). */
struct spectrogram {
	size_t nframes;
	int nbins;
	float complex *X;
};

void stft_init(struct stft *s, int n, int hop, int nfft);
void stft_free(struct stft *s);
/* Number of frames for a signal of count samples (0 for an empty one). */
size_t stft_frame_count(const struct stft *s, size_t count);
/* Sample index of the first sample of frame t (may be negative). */
long stft_frame_start(const struct stft *s, size_t t);
/* Analyse x[0..count) into sg (allocated here). */
void stft_analyze(struct stft *s, const float *x, size_t count, struct spectrogram *sg);
/* Overlap-add sg back into y[0..count) (overwritten). */
void stft_synthesize(struct stft *s, const struct spectrogram *sg, float *y, size_t count);
void spectrogram_free(struct spectrogram *sg);
/* One frame at a time, for long signals (no spectrogram kept): frame t of
 * x[0..count) analysed into s->spec, exactly as stft_analyze computes it. */
void stft_analyze_frame(struct stft *s, const float *x, size_t count, size_t t);
/* Overlap-add synthesis in place over the analysed signal, frame by frame
 * in order (t = 0, 1, ...): stft_ola_add inverts s->spec as frame t and
 * adds it into a ring of s->n samples, then writes the samples that no
 * later frame touches into y (the same buffer the frames are analysed
 * from: only samples before frame t+1's start are written, which no later
 * analysis reads); stft_ola_finish writes the rest.  The same sums in the
 * same order as stft_synthesize, so the same output to the bit. */
struct stft_ola {
	float *ring;      /* s->n samples: output sample j at ring[j mod n] */
	size_t next;      /* the next output sample to write */
};
void stft_ola_init(struct stft_ola *o, const struct stft *s);
void stft_ola_add(struct stft_ola *o, struct stft *s, size_t t, float *y, size_t count);
void stft_ola_finish(struct stft_ola *o, const struct stft *s, float *y, size_t count);
/* A take frame by frame, whole in memory (stft_take_array) or read block
 * by block from an audio stream (stft_take_stream: a buffer of a frame and
 * a block, whatever the take's length): analysis of frames t = 0, 1, ...
 * in order, then, for a second pass, back to the start (stft_take_rewind)
 * and analysis and synthesis frame by frame, overlap-added as stft_ola
 * does (the same output to the bit): in place for an array, into the
 * writer for a stream.  count is the take's length, SIZE_MAX while a
 * stream's end is not read. */
struct stft_take {
	struct audio_stream *in;     /* NULL: the samples are all in buf */
	struct audio_writer *out;    /* the synthesis' output (streams) */
	float *buf;                  /* samples [base, base + have) */
	size_t base, have, cap, count;
	struct stft_ola ola;
};
void stft_take_array(struct stft_take *k, float *x, size_t count);
/* n: the frames' length (struct stft's n) */
void stft_take_stream(struct stft_take *k, int n, struct audio_stream *in);
/* Frame t into s->spec; false when the take has no frame t (then count
 * is known). */
bool stft_take_analyze(struct stft_take *k, struct stft *s, size_t t);
/* Back to the first frame; the synthesis of a stream goes to out. */
void stft_take_rewind(struct stft_take *k, struct audio_writer *out);
/* s->spec (frame t, analysed just before) overlap-added into the output. */
void stft_take_synthesize(struct stft_take *k, struct stft *s, size_t t);
/* The synthesis' last samples out; the take's buffers freed. */
void stft_take_finish(struct stft_take *k, const struct stft *s);
/* The indices of the quietest fraction (0..1] of n frames by energy[t]
 * (at least one; ties broken by index), into idx (n slots); returns how
 * many.  A noise estimate from these needs no speech-free lead-in. */
size_t quietest_frames(const double *energy, size_t n, double fraction, size_t *idx);
/* Mean power |X|^2 per bin (nbins values into out) over the quietest
 * fraction of the frames of sg by total power; zeros when sg is empty. */
void spectrogram_quiet_power(const struct spectrogram *sg, double fraction, double *out);

#endif
