/* encoder.c - the video files' encoder settings (see encoder.h). */
#include "render/encoder.h"

#include <string.h>

static const char presets[] = ENCODER_PRESETS;

bool encoder_preset_known(const char *preset)
{
	size_t n = strlen(preset);
	for (const char *p = presets; *p;) {
		size_t len = strcspn(p, " ");
		if (len == n && !strncmp(p, preset, n))
			return true;
		p += len + (p[len] == ' ');
	}
	return false;
}

int encoder_audio_args(const char **argv)
{
	int n = 0;
	argv[n++] = "-c:a";
	argv[n++] = "aac";
	argv[n++] = "-b:a";
	argv[n++] = ENCODER_AAC_BITRATE;
	return n;
}

int encoder_video_args(const char *preset, const char **argv)
{
	if (!preset)
		preset = ENCODER_DEFAULT_PRESET;
	int n = 0;
	argv[n++] = "-c:v";
	argv[n++] = "libx264";
	argv[n++] = "-preset";
	argv[n++] = preset;
	if (!strcmp(preset, ENCODER_DEFAULT_PRESET)) {
		argv[n++] = "-tune";
		argv[n++] = ENCODER_FAST_TUNE;
	}
	argv[n++] = "-crf";
	argv[n++] = ENCODER_CRF;
	argv[n++] = "-pix_fmt";
	argv[n++] = "yuv420p";
	return n;
}
