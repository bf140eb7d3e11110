/* render.h - drawing a character offscreen with OpenGL 3.3 core through
 * OSMesa (llvmpipe): the blendshape sum in a vertex shader (shaders/
 * blend.vert, by transform feedback, once per frame), toon shading
 * (toon.vert/toon.frag), inverted-hull outlines (outline.vert/.frag),
 * multisampling, back-face culling, an optional transparent background.
 * Shaders are read at run time through data_path("shaders/...").
 * A frame redraws only the rectangle that the changed weights can alter,
 * with only the triangles that reach into it (damage.h), and keeps the
 * rest of the last picture: the same pixels as a whole redraw.  One
 * renderer is one OSMesa context, used by one thread at a time.
 */
#ifndef IFACE_RENDER_H
#define IFACE_RENDER_H

#include <stdbool.h>

#include "render/character.h"
#include "render/model.h"

struct renderer;

/* iface-render's defaults, the one place they are set: the paper's
 * picture, 1280x720 at 30 frames a second, with 4x multisampling. */
#define RENDER_DEFAULT_WIDTH   1280
#define RENDER_DEFAULT_HEIGHT  720
#define RENDER_DEFAULT_SAMPLES 4
#define RENDER_DEFAULT_FPS     30

struct render_options {
	int width, height;
	int samples;           /* multisampling: 1, 2 or 4 (0: RENDER_DEFAULT_SAMPLES) */
	bool transparent;      /* background alpha 0 */
};

/* Create the context and upload the model; dies with one line: exit 1 (a
 * system failure) when OSMesa gives no OpenGL 3.3 core context or
 * framebuffer, exit 2 when a shader does not compile or the model is too
 * big for this OpenGL.
 * Textures that cannot be read are a warning (the material colour is used). */
struct renderer *render_open(const struct character *ch, const struct model *m,
                             const struct render_options *opt);
/* Make r's context the calling thread's (render_open makes it current in
 * the thread that opens it; a context is current in one thread at a time). */
void render_make_current(struct renderer *r);
/* Draw the model with weights w[0..m->nshapes) and return the picture:
 * width x height premultiplied RGBA, rows from the top, valid until the
 * next call. */
const unsigned char *render_frame(struct renderer *r, const float *w);
/* How much render_frame drew again, in whole pictures summed over its
 * calls so far (equal to *calls when every frame was drawn whole). */
double render_redrawn(const struct renderer *r, long *calls);
/* Only the blend pass: the vertex shader's blended positions and normals
 * (3 floats per vertex each), read back from the GPU (for tests). */
void render_blend_readback(struct renderer *r, const float *w, float *position, float *normal);
void render_close(struct renderer *r);

#endif
