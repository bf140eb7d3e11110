/* zygote.h - the process that holds what every take needs loaded (the
 * denoiser's and the aligner's models, MeCab, the viseme table, every
 * character and its mesh) and forks a worker (worker.h) for each job the
 * server sends it.  It is forked by the server before the server starts
 * any thread, and it never starts one, so each fork is a clean copy: the
 * models are loaded once per server, never per take, and a worker's
 * memory goes when it exits (the server's does not grow with takes).
 *
 * The server sends a job and three descriptors (the worker's standard
 * input, output and error: the "go" pipe, the answer's body and the
 * events) over a Unix socket (SCM_RIGHTS).  The zygote and its workers
 * end with the server (PR_SET_PDEATHSIG).
 */
#ifndef IFACE_BOOTH_ZYGOTE_H
#define IFACE_BOOTH_ZYGOTE_H

#include <pthread.h>
#include <stdbool.h>
#include <sys/types.h>

#include "booth/booth.h"
#include "booth/worker.h"

struct booth_zygote {
	pid_t pid;
	int sock;
	pthread_mutex_t lock;
};

/* Fork the zygote and wait until it has loaded everything; a failure (a
 * missing model, a line the aligner cannot read) dies with its message. */
void booth_zygote_start(struct booth_zygote *z, const struct booth_config *c);
/* The descriptors a job's worker talks through: the server's ends. */
struct booth_worker_pipes {
	int go;        /* write "go\n" (TAKE), or close to call it off */
	int body;      /* read the answer's body */
	int events;    /* read its events (events.h) */
};
/* Start a worker for job; false (errno) when the zygote cannot be reached. */
bool booth_zygote_spawn(struct booth_zygote *z, const struct booth_job *job, struct booth_worker_pipes *p);
void booth_worker_pipes_close(struct booth_worker_pipes *p);
/* Stop the zygote (its workers end with it). */
void booth_zygote_stop(struct booth_zygote *z);

#endif
