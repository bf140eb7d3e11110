/* worker.c - one booth job in a process of its own (worker.h). */
#include "booth/worker.h"

#include <errno.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "anim/plot.h"
#include "booth/events.h"
#include "render/renderjob.h"
#include "render/timeline.h"
#include "render/fmp4.h"
#include "render/character_load.h"
#include "util/die.h"
#include "util/path.h"
#include "util/clock.h"

/* A prepared take waits this long for its recording (a take lasts at most
 * BOOTH_MAX_SECONDS), then gives up. */
#define PREPARED_WAIT_SECONDS (BOOTH_MAX_SECONDS + 60)

/* The settings of character.conf as it is now (the tuning page may have
 * saved new ones since the zygote loaded the character). */
static void refresh_settings(struct character *ch)
{
	char *path = path_join(ch->dir, "character.conf");
	if (access(path, F_OK) == 0) {
		struct character now;
		character_load_settings(&now, ch->dir);
		for (int i = 0; i < BOOTH_NPARAMS; i++)
			booth_set_character_param(ch, i, booth_character_param(&now, i));
		free(ch->viseme_table);
		ch->viseme_table = now.viseme_table ? xstrdup(now.viseme_table) : NULL;
		character_free(&now);
	}
	free(path);
}

/* The renderers and the encoder of a video job, started before its keys. */
struct video_job {
	const struct booth_config *config;
	double go, aligned, first_frame;      /* wall clock (wall_seconds) */
	double go_cpu, aligned_cpu, first_cpu; /* CPU seconds of this process */
	struct character *ch;
	struct render_job *render;
	struct fmp4 *stream;
	const char *expression;
	const char *id;                       /* the take's folder name, for messages */
	char steps[160];                      /* the CPU of each step (-v) */
	struct timeline tl;
};

static void prepare_video(struct video_job *v, struct booth_loaded *l, const struct booth_job *job, bool keep)
{
	memset(v, 0, sizeof *v);
	v->config = l->config;
	const char *slash = strrchr(job->dir, '/');
	v->id = slash ? slash + 1 : job->dir;
	v->ch = &l->characters[job->character];
	v->expression = job->expression[0] ? job->expression : NULL;
	v->render = render_job_open(v->ch, &l->meshes[job->character], &l->config->render);
	float rest[MAX_SHAPES];
	timeline_rest_weights(v->ch, l->config->fps, 0, true, &v->expression, v->expression ? 1 : 0, rest);
	render_job_prestart(v->render, l->config->threads, rest);
	struct fmp4_options fo = { l->config->render.width, l->config->render.height, l->config->fps, STDOUT_FILENO,
	                           keep ? "take.mp4" : NULL };
	v->stream = fmp4_open(&fo);
}

static void frame_weights(void *ctx, long n, float *w)
{
	const struct video_job *v = ctx;
	timeline_weights(&v->tl, n, w);
}

static void frame_out(void *ctx, long n, const unsigned char *rgba)
{
	struct video_job *v = ctx;
	if (!fmp4_frame(v->stream, rgba)) {
		/* the page went away and nothing is kept: no frame more (the
		 * renderers' threads are still drawing, so no exit handlers) */
		booth_event("the video's reader went away after frame %ld", n);
		booth_event("@exit 1");
		_exit(1);
	}
	if (!v->first_frame) {
		v->first_frame = wall_seconds();
		v->first_cpu = cpu_seconds();
	}
}

/* Render keys with the take's sound into the stream: "@take" first, so
 * that the server answers before the first frame is drawn. */
static void render_video(struct video_job *v, const struct key_seq *keys, const struct audio *sound)
{
	double seconds = audio_duration(sound);
	const struct booth_config *c = v->config;
	timeline_init(&v->tl, v->ch, keys, c->fps, 0, -1, seconds, true);
	if (v->expression)
		timeline_expression(&v->tl, v->ch, v->expression);
	long frames = v->tl.last - v->tl.first + 1;
	v->aligned = wall_seconds();
	v->aligned_cpu = cpu_seconds();
	booth_event("@take %.3f %ld", seconds, frames);
	/* (the samples are encoded as the frames need them: kept until the end) */
	if (!fmp4_sound(v->stream, sound->samples, sound->count, sound->rate))
		die("the video's reader went away before its first frame");
	render_job_run(v->render, c->threads, v->tl.first, v->tl.last, frame_weights, frame_out, v);
	render_job_close(v->render);
	if (!fmp4_close(v->stream))
		die("the video stream was cut off (the page went away?)");
	if (c->verbose)
		fprintf(stderr, "%s: %s: %.2f s of take: keys %.0f ms after it came (%.0f ms CPU%s), the first frame sent "
		        "%.0f ms (%.0f ms CPU), %ld frames in %.2f s\n", progname(), v->id, seconds,
		        1e3 * (v->aligned - v->go), 1e3 * (v->aligned_cpu - v->go_cpu), v->steps, 1e3 * (v->first_frame - v->go),
		        1e3 * (v->first_cpu - v->go_cpu), frames, wall_seconds() - v->go);
}

/* "read 3, denoise 40, align 20, check 2, keys 5" (ms of CPU) */
static void note_steps(struct video_job *v, const struct booth_take *t)
{
	double now = cpu_seconds();
	snprintf(v->steps, sizeof v->steps, ": read %.0f, denoise %.0f, align %.0f, check %.0f, keys %.0f",
	         1e3 * (t->cpu_read - v->go_cpu), 1e3 * (t->cpu_denoise - t->cpu_read), 1e3 * (t->cpu_align - t->cpu_denoise),
	         1e3 * (t->cpu_check - t->cpu_align), 1e3 * (now - t->cpu_check));
}

/* Wait for the server's "go" (the take is in take.wav); end quietly if it
 * closes the pipe instead (the visitor left, or another take came). */
static void wait_for_go(struct video_job *v, double params[BOOTH_NPARAMS])
{
	char line[512];
	size_t len = 0;
	for (;;) {
		struct pollfd p = { STDIN_FILENO, POLLIN, 0 };
		int r = poll(&p, 1, PREPARED_WAIT_SECONDS * 1000);
		if (r < 0 && errno == EINTR)
			continue;
		ssize_t n = r > 0 ? read(STDIN_FILENO, line + len, sizeof line - 1 - len) : 0;
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0)
			exit(0);
		len += (size_t)n;
		line[len] = '\0';
		if (strchr(line, '\n') || len == sizeof line - 1)
			break;
	}
	if (strncmp(line, "go", 2))
		exit(0);
	v->go = wall_seconds();
	v->go_cpu = cpu_seconds();
	/* "go V..." (booth_go_line): the settings, given only now */
	char *at = line + 2, *end;
	for (int i = 0; i < BOOTH_NPARAMS; i++) {
		double x = strtod(at, &end);
		if (end == at)
			break;
		params[i] = x;
		at = end;
	}
}

void booth_go_line(const double params[BOOTH_NPARAMS], char *buf, size_t size)
{
	int n = snprintf(buf, size, "go");
	for (int i = 0; i < BOOTH_NPARAMS && params && n > 0 && (size_t)n < size; i++)
		n += snprintf(buf + n, size - (size_t)n, " %.17g", params[i]);
	if (n > 0 && (size_t)n < size - 1) {
		buf[n++] = '\n';
		buf[n] = '\0';
	}
}

void booth_worker_run(struct booth_loaded *l, const struct booth_job *job)
{
	booth_events_on_exit();
	signal(SIGPIPE, SIG_IGN);   /* a page that leaves is a write that fails */
	if (chdir(job->dir) != 0)
		die_errno("cannot enter the take's folder %s", job->dir);
	struct character *ch = &l->characters[job->character];
	double params[BOOTH_NPARAMS];
	memcpy(params, job->params, sizeof params);
	struct booth_take take;
	struct key_seq raw, keys;
	struct video_job v;
	switch (job->kind) {
	case BOOTH_JOB_TAKE:
		prepare_video(&v, l, job, job->keep_video);
		booth_event("@ready");
		wait_for_go(&v, params);
		refresh_settings(ch);
		booth_take_align(&l->models, ".", l->config->lines[job->line], &take);
		booth_take_keys(&l->models, &take, ch, params, l->config->fps, &raw, "raw.keys", &keys, "line.keys");
		note_steps(&v, &take);
		render_video(&v, &keys, &take.audio);
		break;
	case BOOTH_JOB_RETUNE:
		prepare_video(&v, l, job, false);
		booth_take_read(".", &take);
		booth_event("@ready");
		wait_for_go(&v, params);
		refresh_settings(ch);
		booth_take_keys(&l->models, &take, ch, params, l->config->fps, &raw, NULL, &keys, NULL);
		render_video(&v, &keys, &take.audio);
		break;
	case BOOTH_JOB_PLOT: {
		refresh_settings(ch);
		booth_take_read(".", &take);
		booth_take_keys(&l->models, &take, ch, params, l->config->fps, &raw, NULL, &keys, NULL);
		struct key_seq streams[2] = { raw, keys };
		char titles[2][512];
		const char *t[2] = { titles[0], titles[1] };
		for (int i = 0; i < 2; i++)
			snprintf(titles[i], sizeof titles[i], "%s   %s", i ? "stylized" : "raw.keys",
			         streams[i].meta_count ? streams[i].meta[streams[i].meta_count - 1] : "");
		struct plot_options po = { 1200, 640, l->config->fps, 0, 0 };
		plot_keys_png(streams, t, 2, &po, "-");
		break;
	}
	case BOOTH_JOB_ALIGN:
		refresh_settings(ch);
		booth_take_align(&l->models, ".", NULL, &take);
		booth_take_keys(&l->models, &take, ch, params, l->config->fps, &raw, "raw.keys", &keys, "line.keys");
		booth_event("@take %.3f %ld", take.seconds, 0L);
		break;
	}
	exit(0);
}
