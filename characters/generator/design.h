/* design.h - what a character is made of: proportions, hair style, clothes,
 * colours, resolution and look (character.conf), for each character the
 * generator knows (woman, man, and the stress variant of the man), and the
 * poses (neutral, five vowels, four expressions, blink) its shapes are. */
#ifndef MKCHAR_DESIGN_H
#define MKCHAR_DESIGN_H

#include <stdbool.h>

#include "mesh.h"

enum hair_style { HAIR_LONG, HAIR_SPIKY };

struct spec {
	const char *name;
	const char *description;
	long target_triangles;       /* exact total, reached by fitting */
	/* head: a deformed unit sphere */
	double head_w, head_h, head_d;   /* axis scales */
	double jaw_taper, chin_fwd, chin_drop, cheek;
	double nose_y, nose_h, nose_w;
	/* mouth (angles on the unit sphere, distances in head units) */
	double mouth_dir_y;          /* direction of the mouth from the head centre */
	double mouth_aw, mouth_bh;   /* half width, half height of the closed slit */
	double lip_band, lip_bulge;
	double jaw_max, upper_max, spread_max, pucker_fwd;
	/* eyes (right eye, x > 0; the left one mirrors it) */
	double eye_x, eye_y, eye_w, eye_up, eye_lo, eye_inner_y, eye_outer_y;
	double iris_dx, iris_dy, iris_rx, iris_ry, pupil_rx, pupil_ry, lash;
	double brow_x0, brow_x1, brow_y, brow_arch, brow_th;
	bool blush;
	/* hair and body */
	enum hair_style hair;
	double neck_r, neck_len, shoulder_w, chest_d;
	bool ears, bow;
	int buttons;
	double colour[MAT_COUNT][3];
	/* resolution */
	int head_seg, skin_rings, lip_rings, inner_rings;
	int eye_cols, eye_rows;
	int cap_seg, cap_rings, lock_k, lock_n, nbangs, nlocks;
	int torso_k, torso_n, neck_k, neck_n;
	/* fitted to reach target_triangles (design_fit) */
	int torso_extra, button_extra;
	/* look, written to character.conf */
	double camera[7], light[3], toon[2], tones[3], outline[4], background[3];
};

struct pose {
	const char *name;            /* shape or expression name */
	const char *file;            /* OBJ file name */
	bool expression;             /* listed under 'expressions', not 'shapes' */
	/* mouth */
	double jaw, upper, spread, pucker, smile;
	/* eyes: open 1 = as modelled, 0 = closed onto a curve bent by bend
	 * (+ up like ^, - down like a U); wide opens further; slant lowers the
	 * upper lid's inner (+) or outer (-) end; lower raises the lower lid */
	double eye_open, eye_bend, eye_wide, lid_slant, lower_lid;
	double brow_raise, brow_angle, brow_in;
};

extern const struct pose poses[];
extern const int npose;

/* The character called name (woman, man, stress), or NULL. */
const struct spec *design_find(const char *name);
const char *design_names(void);
extern const char *const material_names[MAT_COUNT];
/* Material lit by the toon ramp (skin, hair, clothes) or drawn flat. */
bool material_lit(enum mat m);

#endif
