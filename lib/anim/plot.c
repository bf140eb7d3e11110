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

/* One panel's frame: the plotted rectangle and the time span it shows. */
struct panel {
	double left, right, top, bottom, pw, ph;
	double from, to;
};

static double panel_x(const struct panel *p, double t) { return p->left + (t - p->from) / (p->to - p->from) * p->pw; }
static double panel_y(const struct panel *p, double v) { return p->bottom - v * p->ph; }

/* pale blue bands over the silences held closed (between hold keys) */
static void draw_silence_bands(cairo_t *cr, const struct panel *p, const struct key_seq *keys)
{
	cairo_set_source_rgba(cr, 0.55, 0.75, 0.95, 0.3);
	for (size_t k = 0; k + 1 < keys->count; k++) {
		double a = fmax(keys->keys[k].time, p->from), b = fmin(keys->keys[k + 1].time, p->to);
		if (keys->keys[k].hold && keys->keys[k + 1].hold && b > a)
			cairo_rectangle(cr, panel_x(p, a), p->top, panel_x(p, b) - panel_x(p, a), p->ph);
	}
	cairo_fill(cr);
}

/* grey bars at the keys (the paper's grey rectangles) */
static void draw_key_bars(cairo_t *cr, const struct panel *p, const struct key_seq *keys)
{
	cairo_set_source_rgba(cr, 0.5, 0.5, 0.5, 0.25);
	for (size_t k = 0; k < keys->count; k++) {
		double t = keys->keys[k].time;
		if (t < p->from || t > p->to)
			continue;
		cairo_rectangle(cr, panel_x(p, t) - 2, p->top, 4, p->ph);
	}
	cairo_fill(cr);
}

/* the weight grid with its labels, the time axis in seconds and frames,
 * and the panel's border */
static void draw_axes(cairo_t *cr, const struct panel *p, double fps)
{
	cairo_set_line_width(cr, 1);
	cairo_set_font_size(cr, 10);
	for (double v = 0; v <= 1.0001; v += 0.25) {
		cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
		cairo_move_to(cr, p->left, panel_y(p, v));
		cairo_line_to(cr, p->right, panel_y(p, v));
		cairo_stroke(cr);
		char label[16];
		snprintf(label, sizeof label, "%.2f", v);
		cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
		cairo_move_to(cr, p->left - 34, panel_y(p, v) + 4);
		cairo_show_text(cr, label);
	}
	double step = nice_step(p->to - p->from, 10);
	for (double t = ceil(p->from / step) * step; t <= p->to + 1e-9; t += step) {
		char label[48];
		snprintf(label, sizeof label, "%.2fs / %.0f", t, t * fps);
		cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
		cairo_move_to(cr, panel_x(p, t), p->bottom);
		cairo_line_to(cr, panel_x(p, t), p->bottom + 4);
		cairo_stroke(cr);
		cairo_move_to(cr, panel_x(p, t) - 22, p->bottom + 16);
		cairo_show_text(cr, label);
	}
	cairo_move_to(cr, p->right - 80, p->bottom + 30);
	cairo_show_text(cr, "time (s / frame)");
	cairo_rectangle(cr, p->left, p->top, p->pw, p->ph);
	cairo_stroke(cr);
}

/* phone labels at the keys (a silence's second hold key is not labelled
 * again) */
static void draw_phone_labels(cairo_t *cr, const struct panel *p, const struct key_seq *keys)
{
	cairo_set_font_size(cr, 9);
	cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
	for (size_t k = 0; k < keys->count; k++) {
		double t = keys->keys[k].time;
		if (t < p->from || t > p->to)
			continue;
		if (k > 0 && keys->keys[k].hold && keys->keys[k - 1].hold && !strcmp(keys->keys[k].phone, keys->keys[k - 1].phone))
			continue;
		cairo_move_to(cr, panel_x(p, t) + 2, p->top + 10 + 10 * (k % 2));
		cairo_show_text(cr, keys->keys[k].phone);
	}
}

/* curves: exact, since interpolation between keys is linear */
static void draw_curves(cairo_t *cr, const struct panel *p, const struct key_seq *keys)
{
	cairo_save(cr);
	cairo_rectangle(cr, p->left, p->top - 2, p->pw, p->ph + 4);
	cairo_clip(cr);
	cairo_set_line_width(cr, 2);
	for (int s = 0; s < keys->nshapes; s++) {
		const double *c = palette[s % NCOLOURS];
		cairo_set_source_rgb(cr, c[0], c[1], c[2]);
		double w0[MAX_SHAPES];
		keys_at(keys, p->from, w0);
		cairo_move_to(cr, panel_x(p, p->from), panel_y(p, w0[s]));
		for (size_t k = 0; k < keys->count; k++)
			if (keys->keys[k].time > p->from && keys->keys[k].time < p->to)
				cairo_line_to(cr, panel_x(p, keys->keys[k].time), panel_y(p, keys->keys[k].w[s]));
		keys_at(keys, p->to, w0);
		cairo_line_to(cr, panel_x(p, p->to), panel_y(p, w0[s]));
		cairo_stroke(cr);
	}
	cairo_restore(cr);
}

/* a colour swatch and the name of every shape, right of the panel */
static void draw_legend(cairo_t *cr, const struct panel *p, const struct key_seq *keys)
{
	cairo_set_font_size(cr, 12);
	for (int s = 0; s < keys->nshapes; s++) {
		const double *c = palette[s % NCOLOURS];
		cairo_set_source_rgb(cr, c[0], c[1], c[2]);
		cairo_rectangle(cr, p->right + 14, p->top + 18 * s + 2, 16, 4);
		cairo_fill(cr);
		cairo_set_source_rgb(cr, 0, 0, 0);
		cairo_move_to(cr, p->right + 36, p->top + 18 * s + 8);
		cairo_show_text(cr, keys->shapes[s]);
	}
}

/* One stream's panel in the rectangle (x0, y0, w, h), showing [from, to]. */
static void draw_panel(cairo_t *cr, const struct key_seq *keys, const char *title,
                       double x0, double y0, double w, double h, double from, double to, double fps)
{
	struct panel p = { .left = x0 + 60, .right = x0 + w - 90, .top = y0 + 28, .bottom = y0 + h - 36,
	                   .from = from, .to = to };
	p.pw = p.right - p.left;
	p.ph = p.bottom - p.top;
	cairo_set_source_rgb(cr, 0, 0, 0);
	cairo_set_font_size(cr, 13);
	cairo_move_to(cr, p.left, y0 + 18);
	cairo_show_text(cr, title);
	draw_silence_bands(cr, &p, keys);
	draw_key_bars(cr, &p, keys);
	draw_axes(cr, &p, fps);
	draw_phone_labels(cr, &p, keys);
	draw_curves(cr, &p, keys);
	draw_legend(cr, &p, keys);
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
