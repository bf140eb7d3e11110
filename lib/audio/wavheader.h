/* wavheader.h - the lengths in a WAV file's header made true.  A WAV
 * streamed from a recorder (arecord or rec writing to standard output)
 * cannot know its length when it writes the header, so the RIFF and data
 * chunk sizes say 2 GB or 4 GB; libsndfile and ffmpeg then read to the end
 * of the file, but soxi (and players) believe the header.  Once the file
 * is complete its real lengths can be written in, as the recorder does
 * when it writes to a file.
 */
#ifndef IFACE_WAVHEADER_H
#define IFACE_WAVHEADER_H

#include <stdbool.h>

/* If path is a RIFF WAVE file whose data chunk claims more bytes than the
 * file holds, write the real data and RIFF sizes into its header in place
 * and return true.  Any other file (not a WAV, a header that is right, no
 * data chunk, a file over 4 GB) is left as it is: false.  Dies (exit 1)
 * when path cannot be opened, read or written. */
bool wav_fix_length(const char *path);

#endif
