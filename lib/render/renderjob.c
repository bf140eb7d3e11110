/* renderjob.c - frames from several renderers in threads, in order (see renderjob.h). */
#include "render/renderjob.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdlib.h>
#include <unistd.h>

#include "util/die.h"

#define MAX_RENDERERS 8

struct render_job {
	const struct character *ch;
	const struct model *m;
	struct render_options opt;
	struct renderer *r[MAX_RENDERERS];
	int nr;
	/* the run in progress */
	pthread_mutex_t lock;
	pthread_cond_t turn;
	long next, delivered, last;
	long first;
	bool first_drawn;       /* the run's first picture: drawn alone */
	render_weights_fn *weights;
	render_deliver_fn *deliver;
	void *ctx;
};

struct render_job *render_job_open(const struct character *ch, const struct model *m,
                                   const struct render_options *opt)
{
	struct render_job *j = xcalloc(1, sizeof *j);
	j->ch = ch;
	j->m = m;
	j->opt = *opt;
	j->r[j->nr++] = render_open(ch, m, opt);
	pthread_mutex_init(&j->lock, NULL);
	pthread_cond_init(&j->turn, NULL);
	return j;
}

void render_job_prestart(struct render_job *j, int nthreads, const float *rest)
{
	if (nthreads > MAX_RENDERERS)
		nthreads = MAX_RENDERERS;
	while (j->nr < nthreads) {
		j->r[j->nr] = render_open(j->ch, j->m, &j->opt);
		j->nr++;
	}
	/* a renderer's first picture is drawn whole; later ones only where
	 * the weights changed (render.h) */
	for (int k = 0; k < j->nr; k++) {
		render_make_current(j->r[k]);
		render_frame(j->r[k], rest);
	}
	render_make_current(j->r[0]);
}

/* Take frames until none is left; hand each over when its turn comes. */
static void work(struct render_job *j, struct renderer *r)
{
	float w[MAX_SHAPES];
	for (;;) {
		pthread_mutex_lock(&j->lock);
		long n = j->next++;
		pthread_mutex_unlock(&j->lock);
		if (n > j->last)
			return;
		j->weights(j->ctx, n, w);
		/* the first picture is what a viewer waits for: it has the
		 * machine to itself (llvmpipe rasterises it with all the cores) */
		pthread_mutex_lock(&j->lock);
		while (n != j->first && !j->first_drawn)
			pthread_cond_wait(&j->turn, &j->lock);
		pthread_mutex_unlock(&j->lock);
		const unsigned char *px = render_frame(r, w);
		pthread_mutex_lock(&j->lock);
		if (n == j->first) {
			j->first_drawn = true;
			pthread_cond_broadcast(&j->turn);
		}
		while (j->delivered != n)
			pthread_cond_wait(&j->turn, &j->lock);
		pthread_mutex_unlock(&j->lock);
		j->deliver(j->ctx, n, px);
		pthread_mutex_lock(&j->lock);
		j->delivered = n + 1;
		pthread_cond_broadcast(&j->turn);
		pthread_mutex_unlock(&j->lock);
	}
}

struct worker { struct render_job *j; int slot; };

static void *worker_main(void *arg)
{
	struct worker *wk = arg;
	struct render_job *j = wk->j;
	struct renderer *r = j->r[wk->slot];
	if (r)
		render_make_current(r);   /* opened by render_job_prestart */
	else
		r = j->r[wk->slot] = render_open(j->ch, j->m, &j->opt);
	work(j, r);
	return NULL;
}

int render_job_default_threads(void)
{
	return sysconf(_SC_NPROCESSORS_ONLN) >= 2 ? 2 : 1;
}

void render_job_run(struct render_job *j, int nthreads, long first, long last, render_weights_fn *weights,
                    render_deliver_fn *deliver, void *ctx)
{
	j->next = j->delivered = j->first = first;
	j->first_drawn = false;
	j->last = last;
	j->weights = weights;
	j->deliver = deliver;
	j->ctx = ctx;
	if (nthreads > MAX_RENDERERS)
		nthreads = MAX_RENDERERS;
	/* a renderer more costs its start-up (~0.3 s of CPU for the woman, some
	 * 6 frames' worth) while the others already draw: worth it only for a
	 * run of some length */
	long per_renderer = 48;
	if (nthreads > 1 + (last - first + 1) / per_renderer)
		nthreads = (int)(1 + (last - first + 1) / per_renderer);
	if (nthreads < j->nr)
		nthreads = j->nr;   /* the prestarted ones are paid for: use them */
	pthread_t tid[MAX_RENDERERS];
	struct worker wk[MAX_RENDERERS];
	int started = 0;
	for (int k = 1; k < nthreads; k++) {
		wk[started] = (struct worker){ j, k };
		if (pthread_create(&tid[started], NULL, worker_main, &wk[started]) != 0)
			break;   /* fewer threads, same pictures */
		started++;
	}
	work(j, j->r[0]);
	for (int k = 0; k < started; k++)
		pthread_join(tid[k], NULL);
	if (j->nr < 1 + started)
		j->nr = 1 + started;
}

double render_job_redrawn(const struct render_job *j)
{
	double sum = 0;
	long calls = 0;
	for (int k = 0; k < j->nr; k++) {
		long c;
		sum += render_redrawn(j->r[k], &c);
		calls += c;
	}
	return calls ? sum / calls : 0;
}

void render_job_close(struct render_job *j)
{
	if (!j)
		return;
	for (int k = 0; k < j->nr; k++)
		render_close(j->r[k]);
	pthread_mutex_destroy(&j->lock);
	pthread_cond_destroy(&j->turn);
	free(j);
}
