/* fmp4.h - frames and their sound as fragmented MP4 while they are drawn,
 * for a player that shows each frame as it arrives (a web page's Media
 * Source Extensions): the encoders and muxer of FFmpeg's libraries in the
 * calling process, so that everything slow (opening x264) happens before
 * the frames exist, and each frame leaves as a fragment of its own the
 * moment it is encoded, with the sound up to its end.  The same encoding
 * as every iFACe video (video.h: x264 ultrafast/zerolatency, CRF 18, AAC),
 * optionally also written as an ordinary MP4 file (under a temporary name,
 * renamed when complete).
 *
 * The stream: ftyp + moov (written when the sound is given, edit list for
 * the AAC encoder's priming), then a moof + mdat per video frame.
 */
#ifndef IFACE_FMP4_H
#define IFACE_FMP4_H

#include <stdbool.h>
#include <stddef.h>

struct fmp4;

struct fmp4_options {
	int width, height, fps;   /* even width and height */
	int out_fd;               /* where the stream goes (a pipe, a socket) */
	const char *keep;         /* also this MP4 file, or NULL */
};

/* Open the H.264 encoder: dies (exit 1) when FFmpeg's libraries lack
 * libx264. */
struct fmp4 *fmp4_open(const struct fmp4_options *o);
/* The rate the sound must have (rate itself when AAC takes it, else
 * 48000: resample it first). */
int fmp4_sound_rate(int rate);
/* The sound, all of it (mono, count samples at a rate fmp4_sound_rate
 * accepts): encoded now, its packets kept to go with the frames; the
 * stream's header is written.  false when the stream's reader is gone and
 * nothing is kept. */
bool fmp4_sound(struct fmp4 *f, const float *samples, size_t count, int rate);
/* The next frame, premultiplied RGBA rows from the top: encoded and sent
 * with the sound up to its end.  false when the stream's reader is gone and
 * nothing is kept (the caller may stop). */
bool fmp4_frame(struct fmp4 *f, const unsigned char *rgba);
/* The rest of the sound and the end of the stream; the kept file renamed
 * into place.  true when the stream reached its reader complete (or, with
 * a kept file, when that is complete). */
bool fmp4_close(struct fmp4 *f);

#endif
