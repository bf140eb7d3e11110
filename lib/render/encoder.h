/* encoder.h - the settings of the video files iFACe writes, the one place
 * they are set: H.264 by x264 at CRF 18 in 4:2:0 with a preset, the sound
 * as AAC at 160 kb/s.  iface-render's own ffmpeg (video.c) takes them from
 * here, and so do the shell programs that run ffmpeg themselves (iface
 * run's encoding stage, bench-run), through iface-render --encoder-args.
 */
#ifndef IFACE_ENCODER_H
#define IFACE_ENCODER_H

#include <stdbool.h>

/* The fastest preset: a cartoon compresses well anyway (SSIM 0.9997 at
 * CRF 18 against 0.9988 for veryfast, at twice the size), x264 costs 40%
 * less CPU, and with it comes zerolatency, which hands each frame on at
 * once. */
#define ENCODER_DEFAULT_PRESET "ultrafast"
/* x264's presets, fastest first, for messages. */
#define ENCODER_PRESETS "ultrafast superfast veryfast faster fast medium slow slower veryslow"
/* The quality, x264's constant rate factor. */
#define ENCODER_CRF "18"
/* x264's tuning with the default preset. */
#define ENCODER_FAST_TUNE "zerolatency"
/* The sound's bit rate (AAC), as ffmpeg's -b:a takes it. */
#define ENCODER_AAC_BITRATE "160k"
/* The most options either list below has. */
#define ENCODER_MAX_ARGS 12

bool encoder_preset_known(const char *preset);
/* ffmpeg's output options for the sound into argv; returns their count. */
int encoder_audio_args(const char **argv);
/* ffmpeg's output options for the picture with preset (NULL: the default):
 * -tune zerolatency with ultrafast; returns their count. */
int encoder_video_args(const char *preset, const char **argv);

#endif
