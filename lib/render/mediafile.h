/* mediafile.h - whether a video file that FFmpeg wrote is complete.  FFmpeg
 * can exit 0 after failing to write its trailer (a full disk: "Error writing
 * trailer ... No space left on device"), so video.c checks the file itself
 * before it renames it into place:
 *   ISO BMFF (.mp4, .mov)  top-level boxes that tile the file exactly, with
 *                          a moov (the index FFmpeg writes last) and an mdat
 *   Matroska (.mkv)        the EBML header, then a Segment whose size was
 *                          written (FFmpeg seeks back to it at the end) and
 *                          is the rest of the file
 */
#ifndef IFACE_MEDIAFILE_H
#define IFACE_MEDIAFILE_H

/* NULL when the file at path looks complete for its format ("mp4", "mov"
 * or "matroska"), else what is wrong (a static string). */
const char *mediafile_incomplete(const char *path, const char *format);

#endif
