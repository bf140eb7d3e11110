/* render_blend.c - the vertex shader's blendshape sum (shaders/blend.vert,
 * read back by transform feedback) equals the same sum on the CPU
 * (model_blend_cpu) for the "face" fixture, for single shapes, mixtures
 * and weights outside [0,1]. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "render/character_load.h"
#include "render/model.h"
#include "render/render.h"

int main(void)
{
	struct character ch;
	character_load(&ch, "tests/fixtures/face");
	struct model m;
	model_build(&m, &ch);
	struct render_options ro = { 16, 16, 1, false };
	struct renderer *r = render_open(&ch, &m, &ro);
	size_t nv = m.nvertices;
	float *gp = malloc(sizeof(float) * 3 * nv), *gn = malloc(sizeof(float) * 3 * nv);
	float *cp = malloc(sizeof(float) * 3 * nv), *cn = malloc(sizeof(float) * 3 * nv);
	static const float cases[][MAX_SHAPES] = {
		{ 0 },
		{ 1 },
		{ 0, 0, 0, 0, 1 },
		{ 0.3f, 0.2f, 0.1f, 0.25f, 0.15f, 0.5f, 0, 0, 0, 1 },
		{ 1, 1, 1, 1, 1, 1, 1, 1, 1, 1 },
		{ -0.5f, 1.5f, 0, 0.7f },
	};
	int ncases = (int)(sizeof cases / sizeof cases[0]);
	for (int k = 0; k < ncases; k++) {
		render_blend_readback(r, cases[k], gp, gn);
		model_blend_cpu(&m, cases[k], cp, cn);
		double worst = 0, moved = 0;
		for (size_t i = 0; i < 3 * nv; i++) {
			worst = fmax(worst, fabs(gp[i] - cp[i]));
			worst = fmax(worst, fabs(gn[i] - cn[i]));
			moved = fmax(moved, fabs(cp[i] - m.position[i]));
		}
		bool ok = worst < 1e-5 && (k == 0 || moved > 1e-3);
		printf("%s blend case %d (%zu vertices, %d shapes): max |GPU - CPU| = %.2g, max movement %.3f\n",
		       ok ? "ok" : "not ok", k, nv, m.nshapes, worst, moved);
	}
	/* a picture comes out and is not all background */
	ro.width = ro.height = 64;
	render_close(r);
	r = render_open(&ch, &m, &ro);
	const unsigned char *px = render_frame(r, cases[1]);
	int differ = 0;
	for (int i = 0; i < 64 * 64; i++)
		differ += px[4 * i] != px[0] || px[4 * i + 1] != px[1] || px[4 * i + 2] != px[2];
	printf("%s frame has the character (%d of 4096 pixels differ from the corner)\n", differ > 500 ? "ok" : "not ok", differ);
	render_close(r);
	free(gp); free(gn); free(cp); free(cn);
	model_free(&m);
	character_free(&ch);
	return 0;
}
