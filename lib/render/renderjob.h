/* renderjob.h - a run of frames drawn by several renderers (render.h) at
 * once, each an OSMesa context of its own in a thread of its own.  In one
 * context llvmpipe's vertex work, its rasterising threads and the caller's
 * handling of a finished picture take turns; with two contexts one draws
 * while the other's picture is rasterised, converted and written.  Each
 * thread takes the next frame number when it is free; pictures are handed
 * to the caller strictly in frame order, one at a time.  The first frame
 * of a run is drawn alone (what a viewer waits for: llvmpipe rasterises it
 * with every core), the others start once it is drawn.
 */
#ifndef IFACE_RENDERJOB_H
#define IFACE_RENDERJOB_H

#include "render/character.h"
#include "render/model.h"
#include "render/render.h"

struct render_job;

/* The shape weights of frame n (called from any of the threads at once). */
typedef void render_weights_fn(void *ctx, long n, float *w);
/* Frame n's picture (render_frame's): called in frame order, never two at
 * a time; the picture is valid until the call returns. */
typedef void render_deliver_fn(void *ctx, long n, const unsigned char *rgba);

/* The first renderer, made in the calling thread (dies as render_open
 * does), so that shaders are compiled before the caller reads its input. */
struct render_job *render_job_open(const struct character *ch, const struct model *m,
                                   const struct render_options *opt);
/* Open the renderers up to nthreads now, in the calling thread (each is
 * handed to its own thread by render_job_run), and draw the whole picture
 * with weights rest in each (the character at rest: mouth closed, its
 * expression): for a caller that would otherwise wait for its input, so
 * that neither their start-up nor a whole first picture is paid after the
 * input arrives; the first frames then redraw only what differs from rest.
 * They are used however short the run is. */
void render_job_prestart(struct render_job *j, int nthreads, const float *rest);
/* Render frames first..last with up to nthreads renderers (the calling
 * thread's and nthreads - 1 more, made in their threads; one more per 48
 * frames at most, as a renderer's start-up costs some 6 frames). */
void render_job_run(struct render_job *j, int nthreads, long first, long last, render_weights_fn *weights,
                    render_deliver_fn *deliver, void *ctx);
/* iface-render's default number of renderers: 2 on a machine with 2 or
 * more CPUs (one draws while the other's picture is rasterised), else 1. */
int render_job_default_threads(void);
/* render_redrawn over all the job's renderers. */
double render_job_redrawn(const struct render_job *j);
void render_job_close(struct render_job *j);

#endif
