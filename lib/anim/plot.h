/* plot.h - pictures of key streams for animators (the paper's Figs. 4-5):
 * one panel per stream, the weight curve of every shape over time (linear
 * between keys, as iface-render plays them), grey bars at the keys, pale
 * blue bands over the silences that hold keys keep closed, a time axis in
 * seconds and frames.  PNG through cairo.
 */
#ifndef IFACE_PLOT_H
#define IFACE_PLOT_H

#include "streams/keys.h"

struct plot_options {
	int width, height;    /* pixels of the whole picture */
	double fps;           /* for the frame axis */
	double from, to;      /* time range; to <= from: the whole stream */
};

/* Draw the streams (stacked panels, titles[i] above each) into a PNG at
 * path ("-" is standard output), atomically. */
void plot_keys_png(const struct key_seq *streams, const char *const *titles, int count,
                   const struct plot_options *opt, const char *path);

#endif
