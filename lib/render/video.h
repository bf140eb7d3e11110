/* video.h - where rendered frames go, all or nothing:
 *   "-"                  a Y4M stream (4:2:0, BT.601) on standard output
 *   NAME.y4m             the same stream in a file
 *   NAME.mp4 .mkv .mov   the FFmpeg command-line tool through a pipe (H.264,
 *                        and the audio file as AAC, cut to its length)
 *   DIR/%05d.png         one image per frame through OpenImageIO (.png .exr
 *                        .tif .tiff .jpg .jpeg), any printf %d pattern
 *   NAME.png             a single image, when only one frame is rendered
 * Files are written under temporary names and renamed when complete; on an
 * error, Ctrl-C (SIGINT), SIGTERM or SIGHUP every file of this run is
 * removed and FFmpeg stopped, so no partial output is left behind.
 */
#ifndef IFACE_VIDEO_H
#define IFACE_VIDEO_H

#include <stdbool.h>

struct video;

struct video_options {
	int width, height, fps;
	long frames;              /* how many will be written */
	bool alpha;               /* keep the alpha channel where the format has one */
	const char *audio;        /* file to mux (FFmpeg outputs), or NULL */
	double duration;          /* seconds of video (the audio is cut to it) */
	double audio_start;       /* where in the audio the first frame is */
	const char *preset;       /* x264's, for FFmpeg outputs (NULL: encoder.h's default) */
};

/* Check the destination (an unwritable path, a pattern without %d for
 * several frames, an unknown extension: exit 2) and start writing. */
struct video *video_open(const char *path, const struct video_options *opt);
/* Frame number n (used in file name patterns) as premultiplied RGBA rows
 * from the top. */
void video_frame(struct video *v, long n, const unsigned char *rgba);
/* Finish: close the stream, wait for FFmpeg, rename into place. */
void video_close(struct video *v);
/* width x height premultiplied RGBA rows (from the top) to 4:2:0 Y, U, V
 * planes one after the other in out (BT.601 limited range, chroma from 2x2
 * averages, centred: Y4M's "420jpeg"). */
void video_rgba_to_yuv420(const unsigned char *rgba, int width, int height, unsigned char *out);

#endif
