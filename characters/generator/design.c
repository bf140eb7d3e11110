/* design.c - the characters the generator knows, their poses and their
 * materials (design.h).  Head units: the cranium's radius is about 1; the
 * camera frames the head and shoulders. */
#include "design.h"

#include <string.h>

const char *const material_names[MAT_COUNT] = {
	[MAT_SKIN] = "skin", [MAT_LIP] = "lips", [MAT_MOUTH] = "mouth", [MAT_TEETH] = "teeth",
	[MAT_TONGUE] = "tongue", [MAT_SCLERA] = "eye_white", [MAT_IRIS] = "iris",
	[MAT_IRIS_DARK] = "iris_dark", [MAT_PUPIL] = "pupil", [MAT_HIGHLIGHT] = "highlight",
	[MAT_LASH] = "lash", [MAT_BROW] = "brow", [MAT_BLUSH] = "blush", [MAT_NOSE] = "nose", [MAT_HAIR] = "hair", [MAT_SHINE] = "hair_shine",
	[MAT_CLOTH] = "cloth", [MAT_CLOTH2] = "collar", [MAT_ACCENT] = "ribbon", [MAT_BUTTON] = "button",
};

bool material_lit(enum mat m)
{
	switch (m) {
	case MAT_SKIN: case MAT_LIP: case MAT_TONGUE: case MAT_HAIR: case MAT_SHINE:
	case MAT_CLOTH: case MAT_CLOTH2: case MAT_ACCENT: case MAT_BUTTON:
		return true;
	default:
		return false;
	}
}

/* Shapes (vowels) first, then expressions; neutral is the base. */
const struct pose poses[] = {
	{ .name = "neutral", .file = "neutral.obj", .eye_open = 1 },
	{ .name = "A", .file = "a.obj", .jaw = 1.0, .upper = 0.5, .spread = 0.1, .eye_open = 1 },
	{ .name = "I", .file = "i.obj", .jaw = 0.14, .upper = 0.45, .spread = 1.0, .smile = 0.15, .eye_open = 1 },
	{ .name = "U", .file = "u.obj", .jaw = 0.2, .pucker = 1.0, .eye_open = 1 },
	{ .name = "E", .file = "e.obj", .jaw = 0.36, .upper = 0.45, .spread = 0.8, .eye_open = 1 },
	{ .name = "O", .file = "o.obj", .jaw = 0.78, .upper = 0.25, .pucker = 0.45, .eye_open = 1 },
	{ .name = "joy", .file = "joy.obj", .expression = true, .jaw = 0.3, .upper = 0.3, .spread = 0.25,
	  .smile = 1.0, .eye_open = 0, .eye_bend = 1.0, .brow_raise = 0.35 },
	{ .name = "anger", .file = "anger.obj", .expression = true, .jaw = 0.1, .upper = 0.6, .spread = 0.3,
	  .smile = -0.6, .eye_open = 0.85, .lid_slant = 0.8, .brow_raise = -0.45, .brow_angle = -1, .brow_in = 1 },
	{ .name = "sorrow", .file = "sorrow.obj", .expression = true, .jaw = 0.04, .pucker = 0.1, .smile = -0.8,
	  .eye_open = 0.8, .lid_slant = -0.7, .brow_raise = 0.1, .brow_angle = 1 },
	{ .name = "surprise", .file = "surprise.obj", .expression = true, .jaw = 0.55, .pucker = 0.5,
	  .eye_open = 1, .eye_wide = 1, .brow_raise = 1 },
	{ .name = "blink", .file = "blink.obj", .expression = true, .eye_open = 0, .eye_bend = -0.45 },
};
const int npose = sizeof poses / sizeof poses[0];

#define RGB(r, g, b) { r, g, b }

static const struct spec woman = {
	.name = "woman",
	.description = "a girl with long chestnut hair, blue eyes and a school blouse with a ribbon",
	.target_triangles = 67330,
	.head_w = 0.95, .head_h = 1.0, .head_d = 0.95,
	.jaw_taper = 0.45, .chin_fwd = 0.08, .chin_drop = 0.02, .cheek = 0.04,
	.nose_y = -0.36, .nose_h = 0.03, .nose_w = 0.04,
	.mouth_dir_y = 0.66, .mouth_aw = 0.15, .mouth_bh = 0.006, .lip_band = 0.035, .lip_bulge = 0.012,
	.jaw_max = 0.26, .upper_max = 0.035, .spread_max = 0.45, .pucker_fwd = 0.09,
	.eye_x = 0.36, .eye_y = -0.12, .eye_w = 0.2, .eye_up = 0.2, .eye_lo = 0.09,
	.eye_inner_y = -0.01, .eye_outer_y = 0.03,
	.iris_dx = -0.015, .iris_dy = -0.01, .iris_rx = 0.11, .iris_ry = 0.15, .pupil_rx = 0.045, .pupil_ry = 0.075,
	.lash = 0.05,
	.brow_x0 = 0.16, .brow_x1 = 0.55, .brow_y = 0.2, .brow_arch = 0.04, .brow_th = 0.03,
	.blush = true,
	.hair = HAIR_LONG,
	.neck_r = 0.2, .neck_len = 1.15, .shoulder_w = 1.05, .chest_d = 0.45,
	.ears = false, .bow = true, .buttons = 2,
	.colour = {
		[MAT_SKIN] = RGB(1.0, 0.86, 0.77), [MAT_LIP] = RGB(0.95, 0.6, 0.6), [MAT_MOUTH] = RGB(0.42, 0.1, 0.14),
		[MAT_TEETH] = RGB(0.98, 0.98, 0.96), [MAT_TONGUE] = RGB(0.9, 0.42, 0.48), [MAT_SCLERA] = RGB(1, 1, 1),
		[MAT_IRIS] = RGB(0.3, 0.6, 0.95), [MAT_IRIS_DARK] = RGB(0.12, 0.22, 0.5), [MAT_PUPIL] = RGB(0.05, 0.06, 0.16),
		[MAT_HIGHLIGHT] = RGB(1, 1, 1), [MAT_LASH] = RGB(0.2, 0.1, 0.08), [MAT_BROW] = RGB(0.45, 0.22, 0.14),
		[MAT_BLUSH] = RGB(1.0, 0.7, 0.7), [MAT_NOSE] = RGB(0.85, 0.62, 0.55), [MAT_HAIR] = RGB(0.75, 0.4, 0.22), [MAT_SHINE] = RGB(0.95, 0.62, 0.42), [MAT_CLOTH] = RGB(0.96, 0.96, 0.98),
		[MAT_CLOTH2] = RGB(0.16, 0.22, 0.45), [MAT_ACCENT] = RGB(0.88, 0.15, 0.22), [MAT_BUTTON] = RGB(0.95, 0.95, 0.95),
	},
	.head_seg = 144, .skin_rings = 64, .lip_rings = 10, .inner_rings = 16,
	.eye_cols = 40, .eye_rows = 8,
	.cap_seg = 144, .cap_rings = 36, .lock_k = 10, .lock_n = 20, .nbangs = 9, .nlocks = 20,
	.torso_k = 64, .torso_n = 24, .neck_k = 32, .neck_n = 12,
	.camera = { 1.4, -0.2, 9.6, 0, -0.5, 0, 23 },
	.light = { -0.3, 0.4, 0.87 }, .toon = { 0.15, 0.4 }, .tones = { 0.62, 0.84, 1.0 },
	.outline = { 2.0, 0.22, 0.12, 0.12 }, .background = { 0.86, 0.92, 1.0 },
};

static const struct spec man = {
	.name = "man",
	.description = "a boy with spiky dark blue hair, amber eyes and a black school jacket",
	.target_triangles = 45316,
	.head_w = 0.93, .head_h = 1.0, .head_d = 0.97,
	.jaw_taper = 0.24, .chin_fwd = 0.07, .chin_drop = 0.05, .cheek = 0.02,
	.nose_y = -0.3, .nose_h = 0.06, .nose_w = 0.05,
	.mouth_dir_y = 0.6, .mouth_aw = 0.17, .mouth_bh = 0.006, .lip_band = 0.03, .lip_bulge = 0.008,
	.jaw_max = 0.27, .upper_max = 0.035, .spread_max = 0.42, .pucker_fwd = 0.09,
	.eye_x = 0.36, .eye_y = -0.1, .eye_w = 0.2, .eye_up = 0.15, .eye_lo = 0.075,
	.eye_inner_y = -0.01, .eye_outer_y = 0.035,
	.iris_dx = -0.01, .iris_dy = -0.01, .iris_rx = 0.095, .iris_ry = 0.125, .pupil_rx = 0.035, .pupil_ry = 0.06,
	.lash = 0.04,
	.brow_x0 = 0.14, .brow_x1 = 0.57, .brow_y = 0.14, .brow_arch = 0.025, .brow_th = 0.05,
	.blush = false,
	.hair = HAIR_SPIKY,
	.neck_r = 0.27, .neck_len = 1.15, .shoulder_w = 1.3, .chest_d = 0.55,
	.ears = true, .bow = false, .buttons = 3,
	.colour = {
		[MAT_SKIN] = RGB(0.98, 0.82, 0.7), [MAT_LIP] = RGB(0.9, 0.66, 0.6), [MAT_MOUTH] = RGB(0.4, 0.1, 0.12),
		[MAT_TEETH] = RGB(0.98, 0.98, 0.96), [MAT_TONGUE] = RGB(0.88, 0.42, 0.45), [MAT_SCLERA] = RGB(1, 1, 1),
		[MAT_IRIS] = RGB(0.78, 0.5, 0.18), [MAT_IRIS_DARK] = RGB(0.42, 0.22, 0.08), [MAT_PUPIL] = RGB(0.1, 0.05, 0.03),
		[MAT_HIGHLIGHT] = RGB(1, 1, 1), [MAT_LASH] = RGB(0.1, 0.08, 0.12), [MAT_BROW] = RGB(0.12, 0.13, 0.22),
		[MAT_BLUSH] = RGB(1.0, 0.7, 0.7), [MAT_NOSE] = RGB(0.82, 0.6, 0.5), [MAT_HAIR] = RGB(0.2, 0.24, 0.42), [MAT_SHINE] = RGB(0.36, 0.44, 0.68), [MAT_CLOTH] = RGB(0.13, 0.14, 0.2),
		[MAT_CLOTH2] = RGB(0.1, 0.1, 0.15), [MAT_ACCENT] = RGB(0.85, 0.2, 0.2), [MAT_BUTTON] = RGB(0.95, 0.78, 0.3),
	},
	.head_seg = 120, .skin_rings = 54, .lip_rings = 8, .inner_rings = 14,
	.eye_cols = 32, .eye_rows = 6,
	.cap_seg = 120, .cap_rings = 30, .lock_k = 8, .lock_n = 16, .nbangs = 6, .nlocks = 24,
	.torso_k = 64, .torso_n = 20, .neck_k = 32, .neck_n = 12,
	.camera = { -1.4, -0.2, 9.6, 0, -0.5, 0, 23 },
	.light = { -0.3, 0.4, 0.87 }, .toon = { 0.15, 0.4 }, .tones = { 0.6, 0.83, 1.0 },
	.outline = { 2.0, 0.12, 0.1, 0.14 }, .background = { 0.9, 0.95, 0.86 },
};

static struct spec stress;

const struct spec *design_find(const char *name)
{
	if (!strcmp(name, "woman"))
		return &woman;
	if (!strcmp(name, "man"))
		return &man;
	if (!strcmp(name, "stress")) {
		/* the man at the paper's whole-body polygon count (164,664) */
		stress = man;
		stress.name = "stress";
		stress.description = "the man at the paper's 164,664 triangles, for benchmarks";
		stress.target_triangles = 164664;
		stress.head_seg = 240; stress.skin_rings = 100; stress.lip_rings = 14; stress.inner_rings = 24;
		stress.eye_cols = 64; stress.eye_rows = 12;
		stress.cap_seg = 240; stress.cap_rings = 60; stress.lock_k = 12; stress.lock_n = 30;
		stress.torso_k = 128; stress.torso_n = 40; stress.neck_k = 64; stress.neck_n = 24;
		return &stress;
	}
	return NULL;
}

const char *design_names(void)
{
	return "woman, man, stress";
}
