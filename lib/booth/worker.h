/* worker.h - one job of the booth server, done by a process of its own: a
 * fork of the zygote (zygote.h), so the models and characters are loaded
 * already, and a take that makes a library function give up (die(): a WAV
 * libsndfile refuses, a line the aligner cannot follow) ends that process
 * only, with its message, never the server.  Its standard input is the
 * server's word (a TAKE waits for "go"), its standard output the answer's
 * body (the video, or a PNG), its standard error the events (events.h).
 *
 *   TAKE    prepared while the visitor speaks: renderers opened and drawing
 *           the character at rest, the H.264 encoder opened (fmp4.h); on
 *           "go" the take in DIR/take.wav goes through pipeline.h and is
 *           rendered, the video streamed as it is drawn (DIR/take.mp4 kept
 *           on request); the streams stay in DIR for the tuning page
 *   RETUNE  the tuning page's slider: prepared like a TAKE (after each
 *           render, for the next), then on "go" DIR's alignment made into
 *           keys with the settings the go line gives and rendered
 *   PLOT    those keys, raw and stylized, drawn as iface-plot draws them
 *   ALIGN   a take sent with its transcript (DIR/line.txt) for tuning:
 *           denoised, aligned, its keys written, nothing rendered
 */
#ifndef IFACE_BOOTH_WORKER_H
#define IFACE_BOOTH_WORKER_H

#include <limits.h>
#include <stdbool.h>

#include "anim/stylize.h"
#include "booth/booth.h"
#include "booth/params.h"
#include "booth/pipeline.h"
#include "render/character.h"
#include "render/model.h"
#include "streams/shapes.h"

enum booth_job_kind { BOOTH_JOB_TAKE, BOOTH_JOB_RETUNE, BOOTH_JOB_PLOT, BOOTH_JOB_ALIGN };

struct booth_job {
	enum booth_job_kind kind;
	int character;                     /* index in the server's characters */
	int line;                          /* TAKE: index of the line */
	char expression[SHAPE_NAME_MAX];   /* "" for none */
	double params[BOOTH_NPARAMS];      /* params.h's units; NAN: the character's */
	bool keep_video;                   /* TAKE: write DIR/take.mp4 too */
	char dir[PATH_MAX];                /* the take's folder */
};

/* What every worker finds loaded. */
struct booth_loaded {
	const struct booth_config *config;
	struct booth_models models;
	struct character characters[BOOTH_MAX_CHARACTERS];
	struct model meshes[BOOTH_MAX_CHARACTERS];
};

/* The line that starts a prepared worker: "go", then the settings (NAN:
 * the character's; params NULL: the job's), into buf. */
void booth_go_line(const double params[BOOTH_NPARAMS], char *buf, size_t size);
/* Do job and exit (0 when done; a failure exits as die() does). */
_Noreturn void booth_worker_run(struct booth_loaded *l, const struct booth_job *job);

#endif
