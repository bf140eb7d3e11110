/* aekeys.c - After Effects keyframe data from a key stream (see
 * aekeys.h). */
#include "export/aekeys.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "export/curve.h"
#include "util/die.h"

void aekeys_write(FILE *out, const struct key_seq *keys, const struct param_map *params, double duration, double fps)
{
	param_map_check(params, keys, "aftereffects");
	for (size_t i = 0; i < params->count; i++)
		if (strpbrk(params->name[i], "\t\r\n"))
			die_usage("--param %s: an After Effects effect name cannot hold a tab or a line break", params->shape[i]);
	/* the frames: those of the curve's samples (of samples on one frame,
	 * one keyframe), each keyed with the weights at the frame's time */
	struct curve c;
	curve_from_keys(&c, keys, duration, 0);
	long *frames = xmalloc(sizeof *frames * c.count);
	size_t nframes = 0;
	for (size_t i = 0; i < c.count; i++) {
		long f = lround(c.t[i] * fps);
		if (!nframes || f > frames[nframes - 1])
			frames[nframes++] = f;
	}
	fprintf(out, "Adobe After Effects 8.0 Keyframe Data\r\n\r\n"
	             "\tUnits Per Second\t%g\r\n\tSource Width\t%d\r\n\tSource Height\t%d\r\n"
	             "\tSource Pixel Aspect Ratio\t1\r\n\tComp Pixel Aspect Ratio\t1\r\n",
	        fps, AEKEYS_WIDTH, AEKEYS_HEIGHT);
	for (int s = 0; s < keys->nshapes; s++) {
		const char *name = param_map_name(params, keys->shapes[s]);
		fprintf(out, "\r\nEffects\t%s #%d\tSlider #2\r\n\tFrame\t\r\n", name ? name : keys->shapes[s], s + 1);
		for (size_t i = 0; i < nframes; i++) {
			double w[MAX_SHAPES];
			keys_at(keys, frames[i] / fps, w);
			double percent = 100 * w[s];
			fprintf(out, "\t%ld\t%.1f\t\r\n", frames[i], fabs(percent) < 0.05 ? 0.0 : percent);
		}
	}
	fputs("\r\n\r\nEnd of Keyframe Data\r\n", out);
	free(frames);
	curve_free(&c);
}
