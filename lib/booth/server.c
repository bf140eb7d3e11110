/* server.c - iface-boothd's pages and API on libmicrohttpd (server.h). */
#include "booth/server.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <netinet/in.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "anim/stylize.h"
#include "booth/events.h"
#include "booth/http.h"
#include "booth/params.h"
#include "booth/takecheck.h"
#include "booth/takes.h"
#include "booth/worker.h"
#include "booth/zygote.h"
#include "util/conf.h"
#include "util/confedit.h"
#include "util/die.h"
#include "util/json.h"
#include "util/path.h"
#include "util/clock.h"

/* How long a request waits for the video being rendered to end before it
 * is told the booth is busy (a slider's render replacing the last one
 * waits for it to stop). */
#define SLOT_WAIT_SECONDS 3
/* How long a worker may take to align a take (a minute of speech aligns
 * in about a second) or to end once its stream is closed. */
#define ALIGN_WAIT_SECONDS 120
#define EXIT_WAIT_SECONDS 10
#define MAX_EXPRESSIONS 8
#define MAX_TEXT_BYTES 1000

struct prepared {
	bool valid;
	struct booth_job job;
	struct booth_worker_pipes pipes;
};

struct character_info {
	char name[128];
	char conf[PATH_MAX];                 /* its character.conf, "" for a glTF file */
	char expressions[MAX_EXPRESSIONS][SHAPE_NAME_MAX];
	int nexpressions;
};

struct server {
	struct booth_config *c;
	struct booth_zygote zygote;
	struct booth_takes takes;
	pthread_mutex_t lock;
	pthread_cond_t slot_free;
	bool busy;                           /* a video is being rendered */
	struct prepared prepared;            /* the visitor's next take */
	struct prepared prepared_tune;       /* the tuning page's next render */
	struct character_info characters[BOOTH_MAX_CHARACTERS];
};

static struct server S;

/* ---- characters, as the pages see them ------------------------------ */

static void read_character_info(struct character_info *ci, const char *dir)
{
	memset(ci, 0, sizeof *ci);
	struct stat st;
	if (stat(dir, &st) == 0 && S_ISDIR(st.st_mode))
		snprintf(ci->conf, sizeof ci->conf, "%s/character.conf", dir);
	if (!ci->conf[0] || !conf_peek(ci->conf, "name", ci->name, sizeof ci->name)) {
		const char *base = strrchr(dir, '/');
		snprintf(ci->name, sizeof ci->name, "%s", base && base[1] ? base + 1 : dir);
	}
	char list[1024];
	if (!ci->conf[0] || !conf_peek(ci->conf, "expressions", list, sizeof list))
		return;
	for (char *save, *tok = strtok_r(list, " \t", &save); tok; tok = strtok_r(NULL, " \t", &save)) {
		tok[strcspn(tok, "=")] = '\0';
		if (strcmp(tok, "blink") && *tok && strlen(tok) < SHAPE_NAME_MAX && ci->nexpressions < MAX_EXPRESSIONS)
			snprintf(ci->expressions[ci->nexpressions++], SHAPE_NAME_MAX, "%s", tok);
	}
}

/* The character's value of parameter i now (its unit), or NAN. */
static double character_value(const struct character_info *ci, int i)
{
	char v[64], *end;
	if (!ci->conf[0] || !conf_peek(ci->conf, booth_params[i].name, v, sizeof v))
		return NAN;
	double d = strtod(v, &end);
	return end != v && *end == '\0' && d >= booth_params[i].min && d <= booth_params[i].max ? d : NAN;
}

/* ---- parameters ------------------------------------------------------ */

static bool whole_number(const char *s, long min, long max, long *out)
{
	char *end;
	if (!s || !*s)
		return false;
	errno = 0;
	long v = strtol(s, &end, 10);
	if (errno || *end || v < min || v > max)
		return false;
	*out = v;
	return true;
}

/* character=C (default 0) into job; an error answer and false otherwise */
static bool character_param(struct MHD_Connection *conn, struct booth_job *job, enum MHD_Result *res)
{
	const char *s = http_param(conn, "character");
	long i = 0;
	if (s && !whole_number(s, 0, S.c->ncharacters - 1, &i)) {
		*res = http_error(conn, 400, BOOTH_E_BAD_REQUEST, "character=%.40s: give 0 to %d", s, S.c->ncharacters - 1);
		return false;
	}
	job->character = (int)i;
	return true;
}

/* lead=, release=, cut=, ... (params.h's units) into job->params (NAN
 * where absent) */
static bool tuning_params(struct MHD_Connection *conn, struct booth_job *job, enum MHD_Result *res, int *given)
{
	*given = 0;
	for (int i = 0; i < BOOTH_NPARAMS; i++) {
		const struct booth_param *bp = &booth_params[i];
		job->params[i] = NAN;
		const char *s = http_param(conn, bp->name);
		if (!s)
			continue;
		char *end;
		double v = strtod(s, &end);
		if (end == s || *end || !(v >= bp->min && v <= bp->max) || (bp->whole && v != floor(v))) {
			*res = http_error(conn, 400, BOOTH_E_BAD_REQUEST, "%s=%.40s: give %s%g to %g %s", bp->name, s,
			                  bp->whole ? "a whole number " : "", bp->min, bp->max, bp->unit);
			return false;
		}
		job->params[i] = v;
		(*given)++;
	}
	return true;
}

/* line=N (1..), character=C, expression=E|none: a visitor's take */
static bool take_params(struct MHD_Connection *conn, struct booth_job *job, enum MHD_Result *res)
{
	memset(job, 0, sizeof *job);
	job->kind = BOOTH_JOB_TAKE;
	const char *line = http_param(conn, "line");
	long n;
	if (!whole_number(line, 1, S.c->nlines, &n)) {
		*res = http_error(conn, 400, BOOTH_E_BAD_REQUEST, "line=%.40s: give the line's number, 1 to %d",
		                  line ? line : "(none)", S.c->nlines);
		return false;
	}
	job->line = (int)n - 1;
	if (!character_param(conn, job, res))
		return false;
	const char *ex = http_param(conn, "expression");
	const struct character_info *ci = &S.characters[job->character];
	if (ex && strcmp(ex, "none")) {
		int found = -1;
		for (int i = 0; i < ci->nexpressions; i++)
			if (!strcmp(ci->expressions[i], ex))
				found = i;
		if (found < 0) {
			*res = http_error(conn, 400, BOOTH_E_BAD_REQUEST, "expression=%.40s: character '%s' has no such expression",
			                  ex, ci->name);
			return false;
		}
		snprintf(job->expression, sizeof job->expression, "%s", ex);
	}
	for (int i = 0; i < BOOTH_NPARAMS; i++)
		job->params[i] = NAN;
	job->keep_video = S.takes.keep;
	return true;
}

/* ---- the video slot: one render at a time ---------------------------- */

static bool slot_acquire(void)
{
	struct timespec until;
	clock_gettime(CLOCK_REALTIME, &until);
	until.tv_sec += SLOT_WAIT_SECONDS;
	pthread_mutex_lock(&S.lock);
	while (S.busy)
		if (pthread_cond_timedwait(&S.slot_free, &S.lock, &until) == ETIMEDOUT)
			break;
	bool got = !S.busy;
	if (got)
		S.busy = true;
	pthread_mutex_unlock(&S.lock);
	return got;
}

static void slot_release(void)
{
	pthread_mutex_lock(&S.lock);
	S.busy = false;
	pthread_cond_signal(&S.slot_free);
	pthread_mutex_unlock(&S.lock);
}

static enum MHD_Result busy(struct MHD_Connection *conn)
{
	return http_error(conn, 503, BOOTH_E_BUSY, "another take is being rendered; try again in a moment");
}

/* ---- workers ------------------------------------------------------------ */

static bool write_file(const char *dir, const char *name, const void *data, size_t size)
{
	char path[PATH_MAX + 32];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
	if (fd < 0)
		return false;
	const char *p = data;
	while (size) {
		ssize_t w = write(fd, p, size);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0) {
			close(fd);
			return false;
		}
		p += w;
		size -= (size_t)w;
	}
	return close(fd) == 0;
}

/* A take's folder with its line and what it is made with. */
static bool new_take_dir(struct booth_job *job, const char *text)
{
	if (!takes_new(&S.takes, job->dir))
		return false;
	char info[512];
	int n = snprintf(info, sizeof info, "character %s\nexpression %s\n", S.characters[job->character].name,
	                 job->expression[0] ? job->expression : "none");
	char line[MAX_TEXT_BYTES + 2];
	int m = snprintf(line, sizeof line, "%s\n", text);
	if (!write_file(job->dir, "take.info", info, (size_t)n) || !write_file(job->dir, "line.txt", line, (size_t)m)) {
		takes_remove(job->dir);
		return false;
	}
	return true;
}

static enum MHD_Result spawn_failed(struct MHD_Connection *conn)
{
	return http_error(conn, 500, BOOTH_E_FAILED, "cannot start a worker: %s", strerror(errno));
}

/* The answer for a worker that did not get as far as it should have. */
static enum MHD_Result worker_failed(struct MHD_Connection *conn, struct booth_events *ev)
{
	if (!ev->exited)
		return http_error(conn, 500, BOOTH_E_FAILED, "the worker did not answer in time");
	if (ev->code[0]) {
		unsigned status = !strcmp(ev->code, BOOTH_E_TOO_BIG) || !strcmp(ev->code, BOOTH_E_TOO_LONG) ? 413 : 422;
		return http_error(conn, status, ev->code, "%s", ev->message);
	}
	if (ev->status == EXIT_BAD_INPUT)
		return http_error(conn, 422, BOOTH_E_BAD_TAKE, "%s", ev->message[0] ? ev->message : "the take was refused");
	return http_error(conn, 500, BOOTH_E_FAILED, "%s", ev->message[0] ? ev->message : "the worker failed");
}

/* The prepared workers in slot, if they are for job; else none (and those
 * for another job are called off). */
static bool take_prepared(struct prepared *slot, const struct booth_job *job, bool own_dir, struct prepared *out)
{
	pthread_mutex_lock(&S.lock);
	bool match = slot->valid && slot->job.kind == job->kind && slot->job.line == job->line &&
	             slot->job.character == job->character && !strcmp(slot->job.expression, job->expression) &&
	             (own_dir || !strcmp(slot->job.dir, job->dir));
	struct prepared old = *slot;
	slot->valid = false;
	pthread_mutex_unlock(&S.lock);
	if (match) {
		*out = old;
		return true;
	}
	if (old.valid) {
		booth_worker_pipes_close(&old.pipes);
		if (own_dir)
			takes_remove(old.job.dir);
	}
	return false;
}

/* Start job's workers and keep them in slot for the request that will
 * want them (the one there before is called off). */
static bool prepare(struct prepared *slot, const struct booth_job *job, bool own_dir)
{
	struct prepared p = { true, *job, { -1, -1, -1 } };
	if (!booth_zygote_spawn(&S.zygote, job, &p.pipes))
		return false;
	pthread_mutex_lock(&S.lock);
	struct prepared old = *slot;
	*slot = p;
	pthread_mutex_unlock(&S.lock);
	if (old.valid) {
		booth_worker_pipes_close(&old.pipes);
		if (own_dir)
			takes_remove(old.job.dir);
	}
	return true;
}

/* ---- a video, streamed as it is drawn --------------------------------- */

struct stream {
	struct booth_worker_pipes pipes;
	struct booth_events events;
	char dir[PATH_MAX];
	bool visitor;                 /* a visitor's take: its folder is the takes' */
};

static ssize_t stream_read(void *cls, uint64_t pos, char *buf, size_t max)
{
	struct stream *st = cls;
	for (;;) {
		ssize_t n = read(st->pipes.body, buf, max);
		if (n > 0)
			return n;
		if (n < 0 && errno == EINTR)
			continue;
		booth_events_wait(&st->events, &st->events.exited, EXIT_WAIT_SECONDS);
		return n == 0 && st->events.status == 0 ? MHD_CONTENT_READER_END_OF_STREAM : MHD_CONTENT_READER_END_WITH_ERROR;
	}
}

/* The answer is done with, complete or not (the page may have gone). */
static void stream_free(void *cls)
{
	struct stream *st = cls;
	close(st->pipes.body);
	st->pipes.body = -1;
	booth_events_wait(&st->events, &st->events.exited, EXIT_WAIT_SECONDS);
	if (st->visitor)
		takes_done(&S.takes, st->dir, st->events.exited && st->events.status == 0, true);
	booth_events_close(&st->events);
	st->pipes.events = -1;
	booth_worker_pipes_close(&st->pipes);
	slot_release();
	free(st);
}

/* Wait for the worker's "@take", then answer with its video; the slot is
 * held and is released when the answer is done with. */
static enum MHD_Result stream_video(struct MHD_Connection *conn, struct booth_worker_pipes *pipes, const char *dir,
                                    bool visitor, double started)
{
	struct stream *st = xcalloc(1, sizeof *st);
	st->pipes = *pipes;
	st->visitor = visitor;
	snprintf(st->dir, sizeof st->dir, "%s", dir);
	booth_events_open(&st->events, pipes->events);
	if (!booth_events_wait(&st->events, &st->events.took, ALIGN_WAIT_SECONDS)) {
		booth_worker_pipes_close(&st->pipes);   /* a worker that hangs is not waited for */
		booth_events_wait(&st->events, &st->events.exited, EXIT_WAIT_SECONDS);
		enum MHD_Result res = worker_failed(conn, &st->events);
		if (visitor)
			takes_done(&S.takes, dir, false, true);
		st->pipes.events = -1;
		booth_events_close(&st->events);
		free(st);
		slot_release();
		return res;
	}
	struct MHD_Response *r = MHD_create_response_from_callback(MHD_SIZE_UNKNOWN, 64 * 1024, stream_read, st, stream_free);
	if (!r) {
		stream_free(st);
		return MHD_NO;
	}
	char seconds[32], frames[32], id[64], server[32];
	snprintf(seconds, sizeof seconds, "%.3f", st->events.seconds);
	snprintf(server, sizeof server, "%.0f", 1e3 * (wall_seconds() - started));
	snprintf(frames, sizeof frames, "%ld", st->events.frames);
	const char *slash = strrchr(dir, '/');
	snprintf(id, sizeof id, "%s", slash ? slash + 1 : dir);
	MHD_add_response_header(r, "Content-Type", "video/mp4");
	MHD_add_response_header(r, "X-Take-Seconds", seconds);
	MHD_add_response_header(r, "X-Take-Frames", frames);
	MHD_add_response_header(r, "X-Take-Id", id);
	/* how long the server took, from the request's headers to this answer
	 * (the rest of a page's wait is the browser's and the network's) */
	MHD_add_response_header(r, "X-Server-Ms", server);
	http_common_headers(r);
	enum MHD_Result res = MHD_queue_response(conn, 200, r);
	MHD_destroy_response(r);
	return res;
}

/* ---- the handlers ------------------------------------------------------ */

static enum MHD_Result handle_prepare(struct MHD_Connection *conn)
{
	struct booth_job job;
	enum MHD_Result res;
	if (!take_params(conn, &job, &res))
		return res;
	if (!new_take_dir(&job, S.c->lines[job.line]))
		return spawn_failed(conn);
	if (!prepare(&S.prepared, &job, true)) {
		takes_remove(job.dir);
		return spawn_failed(conn);
	}
	struct http_json j;
	http_json_begin(&j);
	fputs("{\"prepared\":true}", j.f);
	return http_json_send(conn, &j, 200);
}

static enum MHD_Result take_refused(struct MHD_Connection *conn, const struct take_verdict *v)
{
	return http_error(conn, (unsigned)v->status, v->code, "%s", v->message);
}

static enum MHD_Result handle_take(struct MHD_Connection *conn, struct http_request *req)
{
	double t_body = wall_seconds();
	struct take_verdict v;
	take_check(req->body, req->size, req->truncated, &v);
	if (v.status)
		return take_refused(conn, &v);
	struct booth_job job;
	enum MHD_Result res;
	if (!take_params(conn, &job, &res))
		return res;
	if (!slot_acquire())
		return busy(conn);
	struct prepared p;
	bool prepared = take_prepared(&S.prepared, &job, true, &p);
	if (!prepared) {
		p.job = job;
		if (!new_take_dir(&p.job, S.c->lines[job.line])) {
			slot_release();
			return spawn_failed(conn);
		}
		if (!booth_zygote_spawn(&S.zygote, &p.job, &p.pipes)) {
			takes_remove(p.job.dir);
			slot_release();
			return spawn_failed(conn);
		}
	}
	char go[512];
	booth_go_line(NULL, go, sizeof go);
	if (!write_file(p.job.dir, "take.wav", req->body, req->size) || write(p.pipes.go, go, strlen(go)) != (ssize_t)strlen(go)) {
		int e = errno;
		booth_worker_pipes_close(&p.pipes);
		takes_remove(p.job.dir);
		slot_release();
		return http_error(conn, 500, BOOTH_E_FAILED, "cannot hand the take over: %s", strerror(e));
	}
	if (S.c->verbose)
		fprintf(stderr, "%s: %s: the take came in %.0f ms (since its headers), went to its %s worker %.0f ms later\n",
		        progname(), strrchr(p.job.dir, '/') + 1, 1e3 * (t_body - req->started), prepared ? "prepared" : "new",
		        1e3 * (wall_seconds() - t_body));
	return stream_video(conn, &p.pipes, p.job.dir, true, req->started);
}

static bool tuning_off(struct MHD_Connection *conn, enum MHD_Result *res)
{
	if (S.c->tuning)
		return false;
	*res = http_error(conn, 403, BOOTH_E_FORBIDDEN, "the tuning page is turned off (--no-tuning)");
	return true;
}

/* take=ID and character=C and the parameters: a job on a kept take */
static bool tune_job(struct MHD_Connection *conn, enum booth_job_kind kind, struct booth_job *job, enum MHD_Result *res)
{
	memset(job, 0, sizeof *job);
	job->kind = kind;
	int given;
	if (tuning_off(conn, res) || !character_param(conn, job, res) || !tuning_params(conn, job, res, &given))
		return false;
	const char *id = http_param(conn, "take");
	if (!takes_find(&S.takes, id, job->dir)) {
		*res = http_error(conn, 404, BOOTH_E_NOT_FOUND, "take=%.40s: no such take", id ? id : "(none)");
		return false;
	}
	return true;
}

/* The whole body of a worker that writes one (a PNG) and exits. */
static enum MHD_Result answer_body(struct MHD_Connection *conn, struct booth_worker_pipes *p, const char *type)
{
	struct http_request body = { 0 };
	char buf[65536];
	for (;;) {
		ssize_t n = read(p->body, buf, sizeof buf);
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0)
			break;
		size_t size = (size_t)n;
		http_request_take(&body, buf, &size, BOOTH_MAX_BYTES);
	}
	struct booth_events ev;
	booth_events_open(&ev, p->events);
	p->events = -1;
	booth_events_wait(&ev, &ev.exited, ALIGN_WAIT_SECONDS);
	booth_worker_pipes_close(p);
	enum MHD_Result res;
	if (ev.status != 0 || body.truncated || !body.size)
		res = worker_failed(conn, &ev);
	else {
		struct MHD_Response *r = MHD_create_response_from_buffer(body.size, body.body, MHD_RESPMEM_MUST_FREE);
		body.body = NULL;
		MHD_add_response_header(r, "Content-Type", type);
		http_common_headers(r);
		res = MHD_queue_response(conn, 200, r);
		MHD_destroy_response(r);
	}
	booth_events_close(&ev);
	http_request_free(&body);
	return res;
}

static enum MHD_Result handle_plot(struct MHD_Connection *conn)
{
	struct booth_job job;
	enum MHD_Result res;
	if (!tune_job(conn, BOOTH_JOB_PLOT, &job, &res))
		return res;
	struct booth_worker_pipes p;
	if (!booth_zygote_spawn(&S.zygote, &job, &p))
		return spawn_failed(conn);
	close(p.go);
	p.go = -1;
	return answer_body(conn, &p, "image/png");
}

static enum MHD_Result handle_retune(struct MHD_Connection *conn)
{
	double started = wall_seconds();
	struct booth_job job;
	enum MHD_Result res;
	if (!tune_job(conn, BOOTH_JOB_RETUNE, &job, &res))
		return res;
	if (!slot_acquire())
		return busy(conn);
	struct booth_job prepared_job = job;   /* its settings come in the go line */
	for (int i = 0; i < BOOTH_NPARAMS; i++)
		prepared_job.params[i] = NAN;
	struct prepared p;
	if (!take_prepared(&S.prepared_tune, &prepared_job, false, &p)) {
		p.job = prepared_job;
		if (!booth_zygote_spawn(&S.zygote, &prepared_job, &p.pipes)) {
			slot_release();
			return spawn_failed(conn);
		}
	}
	char go[512];
	booth_go_line(job.params, go, sizeof go);
	if (write(p.pipes.go, go, strlen(go)) != (ssize_t)strlen(go)) {
		booth_worker_pipes_close(&p.pipes);
		slot_release();
		return http_error(conn, 500, BOOTH_E_FAILED, "cannot start the render: %s", strerror(errno));
	}
	/* the animator will move a slider again: the renderers and encoder of
	 * that render start now, while this one plays, not on the release */
	prepare(&S.prepared_tune, &prepared_job, false);
	return stream_video(conn, &p.pipes, job.dir, false, started);
}

/* A WAV and its transcript from the tuning page: aligned, kept until exit
 * (or under --out), its id answered. */
static enum MHD_Result handle_upload(struct MHD_Connection *conn, struct http_request *req)
{
	enum MHD_Result res;
	struct booth_job job = { .kind = BOOTH_JOB_ALIGN };
	int given;
	if (tuning_off(conn, &res) || !character_param(conn, &job, &res) || !tuning_params(conn, &job, &res, &given))
		return res;
	const char *text = http_param(conn, "text");
	if (!text || !*text || strlen(text) > MAX_TEXT_BYTES || strpbrk(text, "\r\n"))
		return http_error(conn, 400, BOOTH_E_BAD_REQUEST, "text=: give the take's transcript, one line of at most %d bytes",
		                  MAX_TEXT_BYTES);
	struct take_verdict v;
	take_check(req->body, req->size, req->truncated, &v);
	if (v.status)
		return take_refused(conn, &v);
	if (!new_take_dir(&job, text))
		return spawn_failed(conn);
	struct booth_worker_pipes p;
	if (!write_file(job.dir, "take.wav", req->body, req->size) || !booth_zygote_spawn(&S.zygote, &job, &p)) {
		takes_remove(job.dir);
		return spawn_failed(conn);
	}
	close(p.go);
	close(p.body);
	struct booth_events ev;
	booth_events_open(&ev, p.events);
	booth_events_wait(&ev, &ev.exited, ALIGN_WAIT_SECONDS);
	booth_events_close(&ev);
	if (!ev.exited || ev.status != 0) {
		takes_done(&S.takes, job.dir, false, false);
		return worker_failed(conn, &ev);
	}
	takes_done(&S.takes, job.dir, true, false);
	struct http_json j;
	http_json_begin(&j);
	const char *slash = strrchr(job.dir, '/');
	fputs("{\"id\":", j.f);
	json_string(j.f, slash + 1);
	fprintf(j.f, ",\"seconds\":%.3f}", ev.seconds);
	return http_json_send(conn, &j, 200);
}

static enum MHD_Result handle_save(struct MHD_Connection *conn)
{
	enum MHD_Result res;
	struct booth_job job;
	int given;
	if (tuning_off(conn, &res) || !character_param(conn, &job, &res) || !tuning_params(conn, &job, &res, &given))
		return res;
	if (!given)
		return http_error(conn, 400, BOOTH_E_BAD_REQUEST, "nothing to save: give one of the settings (/api/config)");
	/* (a setting the programs do not read from character.conf is not saved) */
	const struct character_info *ci = &S.characters[job.character];
	if (!ci->conf[0])
		return http_error(conn, 400, BOOTH_E_BAD_REQUEST, "character '%s' has no character.conf to save into", ci->name);
	const char *keys[BOOTH_NPARAMS];
	char values[BOOTH_NPARAMS][32];
	const char *vals[BOOTH_NPARAMS];
	size_t n = 0;
	for (int i = 0; i < BOOTH_NPARAMS; i++)
		if (!isnan(job.params[i]) && booth_params[i].in_conf) {
			keys[n] = booth_params[i].name;
			snprintf(values[n], sizeof values[n], "%g", job.params[i]);
			vals[n] = values[n];
			n++;
		}
	char backup[PATH_MAX + 8], why[512];
	snprintf(backup, sizeof backup, "%s.bak", ci->conf);
	if (!conf_update(ci->conf, backup, keys, vals, n, why, sizeof why))
		return http_error(conn, 500, BOOTH_E_FAILED, "%s", why);
	fprintf(stderr, "%s: saved into %s (the previous file is %s)\n", progname(), ci->conf, backup);
	struct http_json j;
	http_json_begin(&j);
	fputs("{\"saved\":", j.f);
	json_string(j.f, ci->conf);
	fputs(",\"backup\":", j.f);
	json_string(j.f, backup);
	fputc('}', j.f);
	return http_json_send(conn, &j, 200);
}

static void json_number_or_null(FILE *f, double v)
{
	if (isnan(v))
		fputs("null", f);
	else
		fprintf(f, "%g", v);
}

static enum MHD_Result handle_config(struct MHD_Connection *conn)
{
	const struct booth_config *c = S.c;
	struct http_json j;
	http_json_begin(&j);
	FILE *f = j.f;
	fputs("{\"lines\":[", f);
	for (int i = 0; i < c->nlines; i++) {
		if (i)
			fputc(',', f);
		json_string(f, c->lines[i]);
	}
	fputs("],\"characters\":[", f);
	for (int i = 0; i < c->ncharacters; i++) {
		const struct character_info *ci = &S.characters[i];
		fprintf(f, "%s{\"id\":%d,\"name\":", i ? "," : "", i);
		json_string(f, ci->name);
		fputs(",\"expressions\":[", f);
		for (int e = 0; e < ci->nexpressions; e++) {
			if (e)
				fputc(',', f);
			json_string(f, ci->expressions[e]);
		}
		fputs("],\"settings\":{", f);
		for (int p = 0; p < BOOTH_NPARAMS; p++) {
			fprintf(f, "%s\"%s\":", p ? "," : "", booth_params[p].name);
			json_number_or_null(f, character_value(ci, p));
		}
		fputs("}}", f);
	}
	fputs("],\"settings\":[", f);
	for (int p = 0; p < BOOTH_NPARAMS; p++) {
		const struct booth_param *bp = &booth_params[p];
		fprintf(f, "%s{\"name\":", p ? "," : "");
		json_string(f, bp->name);
		fputs(",\"program\":", f);
		json_string(f, bp->program);
		fputs(",\"title\":", f);
		json_string(f, bp->title);
		fputs(",\"help\":", f);
		json_string(f, bp->help);
		fputs(",\"unit\":", f);
		json_string(f, bp->unit);
		fprintf(f, ",\"min\":%g,\"max\":%g,\"slider_max\":%g,\"default\":%g,\"saved\":%s}", bp->min, bp->max,
		        bp->slider_max, booth_param_default(p), bp->in_conf ? "true" : "false");
	}
	fprintf(f, "],\"limits\":{\"max_seconds\":%d,\"max_bytes\":%ld,\"min_seconds\":%g}", BOOTH_MAX_SECONDS,
	        BOOTH_MAX_BYTES, BOOTH_MIN_SECONDS);
	fprintf(f, ",\"video\":{\"width\":%d,\"height\":%d,\"fps\":%d},\"tuning\":%s}", c->render.width, c->render.height,
	        c->fps, c->tuning ? "true" : "false");
	return http_json_send(conn, &j, 200);
}

static enum MHD_Result handle_takes(struct MHD_Connection *conn)
{
	enum MHD_Result res;
	if (tuning_off(conn, &res))
		return res;
	struct http_json j;
	http_json_begin(&j);
	takes_list_json(&S.takes, j.f);
	return http_json_send(conn, &j, 200);
}

/* ---- dispatch ----------------------------------------------------------- */

enum route_kind { GET_ONLY, POST_EMPTY, POST_BODY };

struct route {
	const char *url;
	enum route_kind kind;
	enum MHD_Result (*get)(struct MHD_Connection *);
	enum MHD_Result (*post)(struct MHD_Connection *, struct http_request *);
};

static enum MHD_Result handle_tune_page(struct MHD_Connection *conn)
{
	enum MHD_Result res;
	return tuning_off(conn, &res) ? res : http_static(conn, S.c->web_dir, "tune.html");
}

static enum MHD_Result handle_index(struct MHD_Connection *conn)
{
	return http_static(conn, S.c->web_dir, "index.html");
}

static const struct route routes[] = {
	{ "/", GET_ONLY, handle_index, NULL },
	{ "/tune", GET_ONLY, handle_tune_page, NULL },
	{ "/api/config", GET_ONLY, handle_config, NULL },
	{ "/api/takes", GET_ONLY, handle_takes, NULL },
	{ "/api/tune/plot", GET_ONLY, handle_plot, NULL },
	{ "/api/prepare", POST_EMPTY, handle_prepare, NULL },
	{ "/api/tune/render", POST_EMPTY, handle_retune, NULL },
	{ "/api/tune/save", POST_EMPTY, handle_save, NULL },
	{ "/api/take", POST_BODY, NULL, handle_take },
	{ "/api/tune/upload", POST_BODY, NULL, handle_upload },
};

static enum MHD_Result dispatch(void *cls, struct MHD_Connection *conn, const char *url, const char *method,
                                const char *version, const char *upload, size_t *upload_size, void **state)
{
	const struct route *route = NULL;
	for (size_t i = 0; i < sizeof routes / sizeof routes[0]; i++)
		if (!strcmp(url, routes[i].url))
			route = &routes[i];
	bool get = !strcmp(method, "GET") || !strcmp(method, "HEAD"), post = !strcmp(method, "POST");
	struct http_request *req = *state;
	if (!req) {   /* the headers: answer at once what needs no body */
		req = *state = xcalloc(1, sizeof *req);
		req->started = wall_seconds();
		if (S.c->verbose)
			fprintf(stderr, "%s: %.10s %.200s\n", progname(), method, url);
		if (!route && get && !strncmp(url, "/", 1) && strncmp(url, "/api/", 5))
			return req->answered = true, http_static(conn, S.c->web_dir, url + 1);
		if (!route)
			return req->answered = true, http_error(conn, 404, BOOTH_E_NOT_FOUND, "no such page: %.100s", url);
		if ((route->kind == GET_ONLY && !get) || (route->kind != GET_ONLY && !post))
			return req->answered = true,
			       http_error(conn, 405, BOOTH_E_METHOD, "%.100s takes %s, not %.20s", url,
			                  route->kind == GET_ONLY ? "GET" : "POST", method);
		if (route->kind == GET_ONLY)
			return req->answered = true, route->get(conn);
		const char *length = MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_LENGTH);
		if (route->kind == POST_BODY && length && strtoull(length, NULL, 10) > (unsigned long long)BOOTH_MAX_BYTES)
			return req->answered = true, http_error(conn, 413, BOOTH_E_TOO_BIG, "the take is larger than %ld MB",
			                                        BOOTH_MAX_BYTES / (1024 * 1024));
		return MHD_YES;
	}
	if (req->answered) {   /* a body after the answer: dropped */
		*upload_size = 0;
		return MHD_YES;
	}
	if (*upload_size) {
		http_request_take(req, upload, upload_size, route->kind == POST_BODY ? BOOTH_MAX_BYTES : 0);
		return MHD_YES;
	}
	req->answered = true;
	if (route->kind == POST_EMPTY) {
		if (req->truncated)
			return http_error(conn, 400, BOOTH_E_BAD_REQUEST, "%.100s takes no body", url);
		return route->get(conn);
	}
	return route->post(conn, req);
}

static void request_done(void *cls, struct MHD_Connection *conn, void **state, enum MHD_RequestTerminationCode why)
{
	struct http_request *req = *state;
	if (req) {
		http_request_free(req);
		free(req);
		*state = NULL;
	}
}

/* ---- start and stop ----------------------------------------------------- */

void booth_parse_listen(struct booth_config *c, const char *option, const char *spec)
{
	const char *colon = strrchr(spec, ':');
	if (!colon)
		die_usage("%s '%s': give ADDRESS:PORT, e.g. 127.0.0.1:8080", option, spec);
	const char *host = spec;
	size_t len = (size_t)(colon - spec);
	if (len >= 2 && host[0] == '[' && host[len - 1] == ']') {
		host++;
		len -= 2;
	}
	if (len == 0 || len >= sizeof c->listen_host)
		die_usage("%s '%s': give ADDRESS:PORT, e.g. 127.0.0.1:8080", option, spec);
	char h[sizeof c->listen_host];
	memcpy(h, host, len);
	h[len] = '\0';
	unsigned char probe[sizeof(struct in6_addr)];
	if (inet_pton(AF_INET, h, probe) != 1 && inet_pton(AF_INET6, h, probe) != 1)
		die_usage("%s '%s': '%s' is not an IP address", option, spec, h);
	long port;
	if (!whole_number(colon + 1, 0, 65535, &port))
		die_usage("%s '%s': the port must be 0 to 65535", option, spec);
	memcpy(c->listen_host, h, len + 1);
	c->port = (int)port;
}

static struct MHD_Daemon *listen_on(const struct booth_config *c)
{
	struct sockaddr_in v4 = { 0 };
	struct sockaddr_in6 v6 = { 0 };
	struct sockaddr *addr;
	unsigned flags = MHD_USE_THREAD_PER_CONNECTION | MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_ERROR_LOG;
	if (inet_pton(AF_INET, c->listen_host, &v4.sin_addr) == 1) {
		v4.sin_family = AF_INET;
		v4.sin_port = htons((uint16_t)c->port);
		addr = (struct sockaddr *)&v4;
	} else {
		inet_pton(AF_INET6, c->listen_host, &v6.sin6_addr);
		v6.sin6_family = AF_INET6;
		v6.sin6_port = htons((uint16_t)c->port);
		addr = (struct sockaddr *)&v6;
		flags |= MHD_USE_IPv6;
	}
	return MHD_start_daemon(flags, (uint16_t)c->port, NULL, NULL, dispatch, NULL,
	                        MHD_OPTION_SOCK_ADDR, addr,
	                        MHD_OPTION_NOTIFY_COMPLETED, request_done, NULL,
	                        MHD_OPTION_CONNECTION_LIMIT, (unsigned)32,
	                        MHD_OPTION_PER_IP_CONNECTION_LIMIT, (unsigned)16,
	                        MHD_OPTION_CONNECTION_TIMEOUT, (unsigned)(BOOTH_MAX_SECONDS + 30),
	                        MHD_OPTION_END);
}

static void remove_work_dir(const char *dir)
{
	struct booth_takes t;
	char why[256];
	/* the takes are folders of files in it, nothing deeper */
	if (takes_init(&t, NULL, dir, why, sizeof why)) {
		for (int n = 1; n < t.next; n++) {
			char take[PATH_MAX];
			snprintf(take, sizeof take, "%s/take-%04d", dir, n);
			takes_remove(take);
		}
		pthread_mutex_destroy(&t.lock);
	}
	rmdir(dir);
}

void booth_serve(struct booth_config *c)
{
	memset(&S, 0, sizeof S);
	S.c = c;
	pthread_mutex_init(&S.lock, NULL);
	pthread_cond_init(&S.slot_free, NULL);
	for (int i = 0; i < c->ncharacters; i++)
		read_character_info(&S.characters[i], c->characters[i]);
	char why[512];
	if (!takes_init(&S.takes, c->out_dir, c->work_dir, why, sizeof why))
		die_usage("--out: %s", why);
	/* before any thread: the zygote's forks copy one thread only */
	booth_zygote_start(&S.zygote, c);

	sigset_t stop;
	sigemptyset(&stop);
	sigaddset(&stop, SIGINT);
	sigaddset(&stop, SIGTERM);
	sigaddset(&stop, SIGHUP);
	pthread_sigmask(SIG_BLOCK, &stop, NULL);   /* the threads inherit it: sigwait below takes them */
	signal(SIGPIPE, SIG_IGN);
	struct MHD_Daemon *d = listen_on(c);
	if (!d) {
		booth_zygote_stop(&S.zygote);
		remove_work_dir(c->work_dir);
		die("cannot listen on %s:%d (in use? see --listen)", c->listen_host, c->port);
	}
	const union MHD_DaemonInfo *info = MHD_get_daemon_info(d, MHD_DAEMON_INFO_BIND_PORT);
	int port = info ? info->port : c->port;
	bool v6 = strchr(c->listen_host, ':') != NULL;
	printf("http://%s%s%s:%d/\n", v6 ? "[" : "", c->listen_host, v6 ? "]" : "", port);
	fflush(stdout);
	fprintf(stderr, "%s: the booth is at http://%s%s%s:%d/ (the tuning page %s), takes %s %s\n", progname(),
	        v6 ? "[" : "", c->listen_host, v6 ? "]" : "", port, c->tuning ? "at /tune" : "turned off",
	        S.takes.keep ? "kept in" : "removed from", S.takes.root);
	int sig;
	sigwait(&stop, &sig);
	fprintf(stderr, "%s: stopping (%s)\n", progname(), strsignal(sig));
	booth_zygote_stop(&S.zygote);    /* the workers end, and the streams with them */
	MHD_stop_daemon(d);
	remove_work_dir(c->work_dir);
}
