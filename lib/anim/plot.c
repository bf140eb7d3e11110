/* plot.c - weight curves of key streams to PNG with cairo (see plot.h). */
#include "anim/plot.h"

#include <cairo.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/output.h"

/* Colours of the first five shapes as in the paper's figures; more cycle. */
static const double palette[][3] = {
	{ 0.85, 0.15, 0.15 }, { 0.15, 0.55, 0.15 }, { 0.15, 0.30, 0.85 },
	{ 0.85, 0.55, 0.05 }, { 0.55, 0.15, 0.70 }, { 0.10, 0.60, 0.65 },
};
#define NCOLOURS (sizeof palette / sizeof palette[0])

struct png_buffer { unsigned char *data; size_t size, cap; };

static cairo_status_t png_write(void *closure, const unsigned char *data, unsigned int len)
{
	struct png_buffer *b = closure;
	GROW(b->data, b->cap, b->size + len);
	memcpy(b->data + b->size, data, len);
	b->size += len;
	return CAIRO_STATUS_SUCCESS;
}

static double nice_step(double range, int ticks)
{
	double raw = range / ticks, mag = pow(10, floor(log10(raw)));
	double n = raw / mag;
	return (n < 1.5 ? 1 : n < 3.5 ? 2 : n < 7.5 ? 5 : 10) * mag;
}

static void draw_panel(cairo_t *cr, const struct key_seq *keys, const char *title,
                       double x0, double y0, double w, double h, double from, double to, double fps)
{
	double left = x0 + 60, right = x0 + w - 90, top = y0 + 28, bottom = y0 + h - 36;
	double pw = right - left, ph = bottom - top;
#define X(t) (left + ((t) - from) / (to - from) * pw)
#define Y(v) (bottom - (v) * ph)
	cairo_set_source_rgb(cr, 0, 0, 0);
	cairo_set_font_size(cr, 13);
	cairo_move_to(cr, left, y0 + 18);
	cairo_show_text(cr, title);

	/* pale blue bands over the silences held closed (between hold keys) */
	cairo_set_source_rgba(cr, 0.55, 0.75, 0.95, 0.3);
	for (size_t k = 0; k + 1 < keys->count; k++) {
		double a = fmax(keys->keys[k].time, from), b = fmin(keys->keys[k + 1].time, to);
		if (keys->keys[k].hold && keys->keys[k + 1].hold && b > a)
			cairo_rectangle(cr, X(a), top, X(b) - X(a), ph);
	}
	cairo_fill(cr);

	/* grey bars at the keys (the paper's grey rectangles) */
	cairo_set_source_rgba(cr, 0.5, 0.5, 0.5, 0.25);
	for (size_t k = 0; k < keys->count; k++) {
		double t = keys->keys[k].time;
		if (t < from || t > to)
			continue;
		cairo_rectangle(cr, X(t) - 2, top, 4, ph);
	}
	cairo_fill(cr);

	/* axes and grid */
	cairo_set_line_width(cr, 1);
	cairo_set_font_size(cr, 10);
	for (double v = 0; v <= 1.0001; v += 0.25) {
		cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
		cairo_move_to(cr, left, Y(v));
		cairo_line_to(cr, right, Y(v));
		cairo_stroke(cr);
		char label[16];
		snprintf(label, sizeof label, "%.2f", v);
		cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
		cairo_move_to(cr, left - 34, Y(v) + 4);
		cairo_show_text(cr, label);
	}
	double step = nice_step(to - from, 10);
	for (double t = ceil(from / step) * step; t <= to + 1e-9; t += step) {
		char label[48];
		snprintf(label, sizeof label, "%.2fs / %.0f", t, t * fps);
		cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
		cairo_move_to(cr, X(t), bottom);
		cairo_line_to(cr, X(t), bottom + 4);
		cairo_stroke(cr);
		cairo_move_to(cr, X(t) - 22, bottom + 16);
		cairo_show_text(cr, label);
	}
	cairo_move_to(cr, right - 80, bottom + 30);
	cairo_show_text(cr, "time (s / frame)");
	cairo_rectangle(cr, left, top, pw, ph);
	cairo_stroke(cr);

	/* phone labels at the keys (a silence's second hold key is not
	 * labelled again) */
	cairo_set_font_size(cr, 9);
	cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
	for (size_t k = 0; k < keys->count; k++) {
		double t = keys->keys[k].time;
		if (t < from || t > to)
			continue;
		if (k > 0 && keys->keys[k].hold && keys->keys[k - 1].hold && !strcmp(keys->keys[k].phone, keys->keys[k - 1].phone))
			continue;
		cairo_move_to(cr, X(t) + 2, top + 10 + 10 * (k % 2));
		cairo_show_text(cr, keys->keys[k].phone);
	}

	/* curves: exact, since interpolation between keys is linear */
	cairo_save(cr);
	cairo_rectangle(cr, left, top - 2, pw, ph + 4);
	cairo_clip(cr);
	cairo_set_line_width(cr, 2);
	for (int s = 0; s < keys->nshapes; s++) {
		const double *c = palette[s % NCOLOURS];
		cairo_set_source_rgb(cr, c[0], c[1], c[2]);
		double w0[MAX_SHAPES];
		keys_at(keys, from, w0);
		cairo_move_to(cr, X(from), Y(w0[s]));
		for (size_t k = 0; k < keys->count; k++)
			if (keys->keys[k].time > from && keys->keys[k].time < to)
				cairo_line_to(cr, X(keys->keys[k].time), Y(keys->keys[k].w[s]));
		keys_at(keys, to, w0);
		cairo_line_to(cr, X(to), Y(w0[s]));
		cairo_stroke(cr);
	}
	cairo_restore(cr);

	/* legend */
	cairo_set_font_size(cr, 12);
	for (int s = 0; s < keys->nshapes; s++) {
		const double *c = palette[s % NCOLOURS];
		cairo_set_source_rgb(cr, c[0], c[1], c[2]);
		cairo_rectangle(cr, right + 14, top + 18 * s + 2, 16, 4);
		cairo_fill(cr);
		cairo_set_source_rgb(cr, 0, 0, 0);
		cairo_move_to(cr, right + 36, top + 18 * s + 8);
		cairo_show_text(cr, keys->shapes[s]);
	}
#undef X
#undef Y
}

void plot_keys_png(const struct key_seq *streams, const char *const *titles, int count,
                   const struct plot_options *opt, const char *path)
{
	double from = opt->from, to = opt->to;
	if (to <= from) {
		from = 0;
		to = 0;
		for (int i = 0; i < count; i++)
			if (streams[i].count && streams[i].keys[streams[i].count - 1].time > to)
				to = streams[i].keys[streams[i].count - 1].time;
		if (to <= from)
			to = from + 1;
	}
	cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, opt->width, opt->height);
	cairo_t *cr = cairo_create(surface);
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
	double panel_h = (double)opt->height / count;
	for (int i = 0; i < count; i++)
		draw_panel(cr, &streams[i], titles[i], 0, i * panel_h, opt->width, panel_h, from, to, opt->fps);
	if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
		die("cannot draw the plot: %s", cairo_status_to_string(cairo_status(cr)));
	cairo_destroy(cr);
	struct png_buffer png = { 0 };
	cairo_status_t st = cairo_surface_write_to_png_stream(surface, png_write, &png);
	if (st != CAIRO_STATUS_SUCCESS)
		die("cannot encode the PNG: %s", cairo_status_to_string(st));
	cairo_surface_destroy(surface);
	write_file_atomic(path, png.data, png.size);
	free(png.data);
}
