/* wavheader.h - a WAV file's header, read and made true.
 *
 * The lengths made true: a WAV streamed from a recorder (arecord or rec
 * writing to standard output) cannot know its length when it writes the
 * header, so the RIFF and data chunk sizes say 2 GB or 4 GB; libsndfile and
 * ffmpeg then read to the end of the file, but soxi (and players) believe
 * the header.  Once the file is complete its real lengths can be written
 * in, as the recorder does when it writes to a file.
 *
 * The header read from memory without decoding the file: the sample
 * format, rate, channels and where the samples are, for a server that must
 * judge an uploaded recording (and say what is wrong with it) before
 * handing it to libsndfile (audio.h).  A streamed WAV's data length (0, or
 * more than there is) means the samples run to the end of the buffer.
 */
#ifndef IFACE_WAVHEADER_H
#define IFACE_WAVHEADER_H

#include <stdbool.h>
#include <stddef.h>

/* If path is a RIFF WAVE file whose data chunk claims more bytes than the
 * file holds, write the real data and RIFF sizes into its header in place
 * and return true.  Any other file (not a WAV, a header that is right, no
 * data chunk, a file over 4 GB) is left as it is: false.  Dies (exit 1)
 * when path cannot be opened, read or written. */
bool wav_fix_length(const char *path);

struct wav_header {
	int format;            /* 1 PCM, 3 IEEE float, ... (WAVE_FORMAT_EXTENSIBLE: its sub-format) */
	int channels, rate, bits;
	size_t data_offset;    /* where the samples start */
	size_t data_size;      /* bytes of whole sample frames present */
	double seconds;        /* data_size as time */
};

/* Parse the WAV in data[0..size).  On failure, false with why (a sentence
 * without a final stop, e.g. "not a WAV file: no RIFF/WAVE header"). */
bool wav_header_parse(const unsigned char *data, size_t size, struct wav_header *h, char *why, size_t why_size);

#endif
