/* noiseadapt.c - the silence and pause models re-estimated on the take
 * (noiseadapt.h). */
#include "asr/noiseadapt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "denoise/gmm.h"
#include "util/die.h"
#include "util/sortnum.h"

/* the widest feature vector adapted (Julius': 25, Sphinx': 39) */
#define NOISE_ADAPT_MAX_DIM 128

/* the models whose states are the take's silences and pauses (the noise
 * frames come from all of them): align_silence_names; its first
 * ALIGN_EDGE_SILENCES are the begin and end silences, the only ones
 * adapted when opt->pauses is false */
#define silence_names align_silence_names

void noise_adapt_options_default(struct noise_adapt_options *opt)
{
	opt->components = NOISE_ADAPT_COMPONENTS;
	opt->weight = NOISE_ADAPT_WEIGHT;
	opt->edge_frames = NOISE_ADAPT_EDGE_FRAMES;
	opt->rounds = NOISE_ADAPT_ROUNDS;
	opt->min_frames = NOISE_ADAPT_MIN_FRAMES;
	opt->var_share = NOISE_ADAPT_VAR_SHARE;
	opt->energy_weight = NOISE_ADAPT_ENERGY_WEIGHT;
	opt->energy_split = NOISE_ADAPT_ENERGY_SPLIT;
	opt->quiet_context = NOISE_ADAPT_QUIET_CONTEXT;
	opt->quiet_share = NOISE_ADAPT_QUIET_SHARE;
	opt->pauses = false;
}

bool noise_adapt_supported(const struct hmm_set *set)
{
	return !(set->hooks && set->hooks->state_loglik) && set->ngauss > 0;
}

static bool silence_model(const struct hmm_set *set, const char *logical)
{
	int m = hmm_find(set, logical);
	for (const char *const *n = silence_names; *n; n++) {
		int s = hmm_find(set, *n);
		if (s >= 0 && s == m)
			return true;
	}
	return false;
}

/* The frames (quiet[t]) that a two-class model of the log energy puts in its quiet
 * class, when the take's loud and quiet frames are apart (their means at
 * least `split` pooled standard deviations): where the
 * noise is quieter than the line, what is quiet is noise, whatever the
 * first pass made of it.  EM of two 1-D Gaussians from the 10th and 90th
 * percentiles. */
struct energy_split {
	bool apart;               /* the two classes are apart */
	double w[2], mu[2], var[2];
};

/* log-likelihood of e under class c of the two-class model */
static double class_loglik(const struct energy_split *es, int c, double e)
{
	return log(es->w[c]) - 0.5 * log(es->var[c]) - 0.5 * (e - es->mu[c]) * (e - es->mu[c]) / es->var[c];
}

static void quiet_frames(const float *energy, size_t nframes, double split, bool *quiet, struct energy_split *es)
{
	es->apart = false;
	memset(quiet, 0, nframes * sizeof *quiet);
	if (nframes < 20)
		return;
	float *e = xmalloc(sizeof(float) * nframes);
	memcpy(e, energy, sizeof(float) * nframes);
	sort_floats(e, nframes);
	double mu[2] = { e[nframes / 10], e[nframes - 1 - nframes / 10] };
	double var0 = fmax((mu[1] - mu[0]) * (mu[1] - mu[0]) / 16, NOISE_ADAPT_ENERGY_VAR_MIN);
	double var[2] = { var0, var0 }, w[2] = { 0.5, 0.5 };
	free(e);
	for (int it = 0; it < 20; it++) {
		double n[2] = { 0, 0 }, s[2] = { 0, 0 }, q[2] = { 0, 0 };
		/* the class's constant, as class_loglik forms it */
		double lc[2] = { log(w[0]) - 0.5 * log(var[0]), log(w[1]) - 0.5 * log(var[1]) };
		for (size_t t = 0; t < nframes; t++) {
			double l[2];
			for (int c = 0; c < 2; c++)
				l[c] = lc[c] - 0.5 * (energy[t] - mu[c]) * (energy[t] - mu[c]) / var[c];
			double p0 = 1 / (1 + exp(l[1] - l[0]));
			double p[2] = { p0, 1 - p0 };
			for (int c = 0; c < 2; c++) {
				n[c] += p[c];
				s[c] += p[c] * energy[t];
				q[c] += p[c] * energy[t] * energy[t];
			}
		}
		for (int c = 0; c < 2; c++) {
			if (n[c] < 1)
				return;
			w[c] = n[c] / (double)nframes;
			mu[c] = s[c] / n[c];
			var[c] = fmax(q[c] / n[c] - mu[c] * mu[c], NOISE_ADAPT_ENERGY_VAR_MIN);
		}
	}
	if (mu[1] - mu[0] < split * sqrt(0.5 * (var[0] + var[1])))
		return;
	es->apart = true;
	for (int c = 0; c < 2; c++) {
		es->w[c] = w[c];
		es->mu[c] = mu[c];
		es->var[c] = var[c];
	}
	for (size_t t = 0; t < nframes; t++)
		quiet[t] = class_loglik(es, 0, energy[t]) > class_loglik(es, 1, energy[t]) && energy[t] < mu[1];
}

/* The quiet frames (quiet[t]) that lie in a stretch of quiet: at least
 * `share` of the frames within `context` frames on either side (the take's
 * ends cut the window) quiet too, added to mark.  A lead-in of noise
 * quieter than the line is such a stretch; a closure, a pause too short
 * for the first pass to call it one, or a sentence's weak last morae
 * (a devoiced "su", a falling "ta") are a few quiet frames among loud
 * ones, and taken as noise they taught the end silence the line's own end
 * (the "end-cut" of bench-noise: the end silence over the last words). */
static void quiet_stretches(const bool *quiet, size_t nframes, int context, double share, bool *mark)
{
	size_t w = context > 0 ? (size_t)context : 0, inside = 0, from = 0, to = 0;
	for (size_t t = 0; t < nframes; t++) {
		/* inside: the quiet frames of [from, to) = [t - w, t + w + 1) cut to the take */
		size_t a = t > w ? t - w : 0, b = t + w + 1 < nframes ? t + w + 1 : nframes;
		for (; to < b; to++)
			inside += quiet[to];
		for (; from < a; from++)
			inside -= quiet[from];
		if (quiet[t] && (double)inside >= share * (double)(b - a))
			mark[t] = true;
	}
}

/* Whether the frames [from, to) are loud: the energy classes are apart
 * and their mean energy is in the loud class (speech to the first or the
 * last sample: not the take's noise). */
static bool loud_edge(const float *energy, size_t from, size_t to, const struct energy_split *es)
{
	if (!es->apart || to <= from)
		return false;
	double m = 0;
	for (size_t t = from; t < to; t++)
		m += energy[t] / (double)(to - from);
	return class_loglik(es, 1, m) > class_loglik(es, 0, m);
}

/* frames that r labels as a silence or pause */
static void silence_frames(const struct hmm_set *set, size_t nframes, const struct align_result *r, bool *sil)
{
	memset(sil, 0, nframes * sizeof *sil);
	for (size_t i = 0; i < r->count; i++) {
		const struct align_seg *g = &r->segs[i];
		if (!silence_model(set, g->model[0] ? g->model : g->name))
			continue;
		for (long t = g->first; t < g->first + g->frames && t < (long)nframes; t++)
			if (t >= 0)
				sil[t] = true;
	}
}

/* Step 1: which frames are the take's noise (mark[t]), and how many. */
static size_t noise_frames(const struct hmm_set *set, const float *energy, size_t nframes, const struct align_result *r,
                           const struct noise_adapt_options *opt, bool *mark)
{
	silence_frames(set, nframes, r, mark);
	struct energy_split es;
	bool *quiet = xmalloc(nframes * sizeof *quiet);
	quiet_frames(energy, nframes, opt->energy_split, quiet, &es);
	quiet_stretches(quiet, nframes, opt->quiet_context, opt->quiet_share, mark);
	free(quiet);
	size_t edge = opt->edge_frames > 0 ? (size_t)opt->edge_frames : 0;
	if (edge > nframes)
		edge = nframes;
	bool head = !loud_edge(energy, 0, edge, &es), tail = !loud_edge(energy, nframes - edge, nframes, &es);
	for (size_t t = 0; t < edge; t++) {
		mark[t] |= head;
		mark[nframes - 1 - t] |= tail;
	}
	size_t n = 0;
	for (size_t t = 0; t < nframes; t++)
		n += mark[t];
	return n;
}

/* Step 2: the take's mixture, each variance floored at var_share of the
 * noise frames' own variance in that dimension. */
static void fit_noise(const float *frames, size_t nframes, int dim, const bool *mark, size_t n,
                      const struct noise_adapt_options *opt, struct gmm *g)
{
	float *data = xmalloc(sizeof(float) * n * (size_t)dim);
	size_t k = 0;
	for (size_t t = 0; t < nframes; t++)
		if (mark[t])
			memcpy(data + k++ * (size_t)dim, frames + t * (size_t)dim, sizeof(float) * (size_t)dim);
	int comps = opt->components;
	if ((size_t)comps * 5 > n)   /* at least five frames a component */
		comps = (int)(n / 5) > 0 ? (int)(n / 5) : 1;
	gmm_train(g, data, n, dim, comps, 10, 1e-6, 1);
	double *var = xcalloc((size_t)dim, sizeof(double)), *mean = xcalloc((size_t)dim, sizeof(double));
	gmm_data_moments(data, n, dim, mean, var);
	for (int j = 0; j < g->k; j++)
		for (int d = 0; d < dim; d++)
			g->var[j * dim + d] = fmax(g->var[j * dim + d], fmax(opt->var_share * var[d], 1e-6));
	gmm_update_consts(g);
	free(var);
	free(mean);
	free(data);
}

/* A Gaussian of the log energies of the frames with mark[t] == want. */
static void energy_gaussian(const float *energy, size_t nframes, const bool *mark, bool want, double *mean, double *var)
{
	double s = 0, q = 0;
	size_t n = 0;
	for (size_t t = 0; t < nframes; t++)
		if (mark[t] == want) {
			s += energy[t];
			q += (double)energy[t] * energy[t];
			n++;
		}
	*mean = n ? s / (double)n : 0;
	*var = n ? fmax(q / (double)n - *mean * *mean, NOISE_ADAPT_ENERGY_VAR_MIN) : 1e6;
}

/* Steps 3-4: the copy.  Its Gaussians are the original's (then the take's
 * components), each with the energy dimension when energy_weight > 0:
 * mean and variance of its class, and weight x that dimension's constant
 * in gconst, its inverse variance x weight, so that the dimension adds
 * weight x log N(e; class).  Its states array is a copy in which the
 * silence and pause states have mixtures of their own. */
struct energy_classes { double mean[2], var[2]; };   /* [0] speech, [1] noise */

static void add_gaussian(struct hmm_set *c, const float *mean, const float *var, double gconst, int dim,
                         const struct energy_classes *ec, int cls, double weight)
{
	float m[NOISE_ADAPT_MAX_DIM + 1], v[NOISE_ADAPT_MAX_DIM + 1];
	memcpy(m, mean, sizeof(float) * (size_t)dim);
	memcpy(v, var, sizeof(float) * (size_t)dim);
	if (c->dim > dim) {
		m[dim] = (float)ec->mean[cls];
		v[dim] = (float)(ec->var[cls] / weight);
		gconst += weight * (log(2 * M_PI) + log(ec->var[cls]));
	}
	hmm_add_gauss(c, m, v, gconst);
}

static void build_copy(const struct hmm_set *set, const struct gmm *g, const struct energy_classes *ec,
                       const struct noise_adapt_options *opt, struct noise_model *out)
{
	out->set = *set;
	struct hmm_set *c = &out->set;
	int dim = set->dim;
	bool energy = opt->energy_weight > 0;
	c->dim = dim + energy;
	c->bmean = c->bivar = NULL;
	c->gconst = NULL;
	c->ngauss = c->gauss_cap = 0;
	hmm_reserve_gauss(c, set->ngauss + (size_t)g->k);

	/* which Gaussians the silence and pause states use: the noise class */
	bool *noisy = xcalloc(set->ngauss ? set->ngauss : 1, sizeof *noisy);
	/* sil[0 .. nsil): the silence and pause states; the first nadapt of
	 * them get the take's mixture (the begin and end silences, and the
	 * pause with opt->pauses) */
	int *sil = xmalloc(sizeof(int) * (set->nstates ? set->nstates : 1));
	size_t nsil = 0, nadapt = 0;
	for (int pass = 0; pass < 2; pass++)
		for (int i = 0; silence_names[i]; i++) {
			int m = hmm_find(set, silence_names[i]);
			bool adapt = i < ALIGN_EDGE_SILENCES || opt->pauses;
			if (m < 0 || adapt != (pass == 0))
				continue;
			const struct hmm_model *hm = &set->models[m];
			for (int k = 0; k < hm->n - 2; k++) {
				int st = hm->state[k];
				bool seen = false;
				for (size_t j = 0; j < nsil; j++)
					seen |= sil[j] == st;
				if (seen)
					continue;
				sil[nsil++] = st;
				nadapt += pass == 0;
				for (int q = 0; q < set->states[st].ncomp && pass == 0; q++)
					noisy[set->states[st].gauss[q]] = true;
			}
		}
	/* a Gaussian that a speech state (or a pause not adapted) uses too
	 * stays in the speech class */
	for (size_t st = 0; st < set->nstates; st++) {
		bool is_sil = false;
		for (size_t i = 0; i < nadapt; i++)
			is_sil |= sil[i] == (int)st;
		for (int q = 0; q < set->states[st].ncomp && !is_sil; q++)
			noisy[set->states[st].gauss[q]] = false;
	}
	float mean[NOISE_ADAPT_MAX_DIM], var[NOISE_ADAPT_MAX_DIM];
	for (size_t k = 0; k < set->ngauss; k++) {
		for (int i = 0; i < dim; i++) {
			mean[i] = hmm_gauss_mean(set, (int)k, i);
			var[i] = 1 / hmm_gauss_ivar(set, (int)k, i);
		}
		add_gaussian(c, mean, var, set->gconst[k], dim, ec, noisy[k], opt->energy_weight);
	}
	free(noisy);
	int *gi = xmalloc(sizeof(int) * (size_t)g->k);
	for (int j = 0; j < g->k; j++) {
		for (int i = 0; i < dim; i++) {
			mean[i] = (float)g->mean[(size_t)j * (size_t)dim + (size_t)i];
			var[i] = (float)g->var[(size_t)j * (size_t)dim + (size_t)i];
		}
		gi[j] = (int)c->ngauss;
		double gc = dim * log(2 * M_PI);
		for (int i = 0; i < dim; i++)
			gc += log(var[i]);
		add_gaussian(c, mean, var, gc, dim, ec, 1, opt->energy_weight);
	}

	c->states = xmalloc(sizeof *c->states * (set->nstates ? set->nstates : 1));
	memcpy(c->states, set->states, sizeof *c->states * set->nstates);
	c->states_cap = set->nstates;
	out->changed = sil;
	out->nchanged = nadapt;
	double own = log1p(-fmin(opt->weight, 1 - 1e-9)), take = log(opt->weight);
	for (size_t i = 0; i < nadapt; i++) {
		const struct hmm_state *o = &set->states[sil[i]];
		struct hmm_state *ns = &c->states[sil[i]];
		int nc = o->ncomp + g->k;
		ns->gauss = xmalloc(sizeof(int) * (size_t)nc);
		ns->logw = xmalloc(sizeof(float) * (size_t)nc);
		for (int q = 0; q < o->ncomp; q++) {
			ns->gauss[q] = o->gauss[q];
			ns->logw[q] = (float)(o->logw[q] + own);
		}
		for (int j = 0; j < g->k; j++) {
			ns->gauss[o->ncomp + j] = gi[j];
			ns->logw[o->ncomp + j] = (float)(log(g->weight[j]) + take);
		}
		ns->ncomp = nc;
		ns->codebook = -1;   /* the take's Gaussians are in no codebook: score the whole mixture */
	}
	free(gi);
	c->state_block_at = NULL;
	c->state_block = NULL;
	bool *changed = xcalloc(set->nstates ? set->nstates : 1, sizeof *changed);
	for (size_t i = 0; i < nadapt; i++)
		changed[sil[i]] = true;
	hmm_index_blocks_like(c, set, changed);
	free(changed);
}

/* The features with the log energy after each frame's own. */
static float *with_energy(const float *frames, const float *energy, size_t nframes, int dim)
{
	float *x = xmalloc(sizeof(float) * nframes * (size_t)(dim + 1));
	for (size_t t = 0; t < nframes; t++) {
		memcpy(x + t * (size_t)(dim + 1), frames + t * (size_t)dim, sizeof(float) * (size_t)dim);
		x[t * (size_t)(dim + 1) + (size_t)dim] = energy[t];
	}
	return x;
}

size_t noise_adapt_frames(const struct hmm_set *set, const float *energy, size_t nframes,
                          const struct align_result *r, const struct noise_adapt_options *opt, bool *mark)
{
	return nframes ? noise_frames(set, energy, nframes, r, opt, mark) : 0;
}

bool noise_adapt_model(const struct hmm_set *set, const float *frames, const float *energy, size_t nframes,
                       const bool *mark, const struct noise_adapt_options *opt, struct noise_model *out)
{
	if (!noise_adapt_supported(set) || nframes == 0 || set->dim > NOISE_ADAPT_MAX_DIM)
		return false;
	bool any = false;
	for (const char *const *n = silence_names; *n; n++)
		any |= hmm_find(set, *n) >= 0;
	if (!any)
		return false;
	size_t n = 0;
	for (size_t t = 0; t < nframes; t++)
		n += mark[t];
	if (n < (size_t)(opt->min_frames > 1 ? opt->min_frames : 1))
		return false;
	struct gmm g;
	fit_noise(frames, nframes, set->dim, mark, n, opt, &g);
	struct energy_classes ec;
	energy_gaussian(energy, nframes, mark, false, &ec.mean[0], &ec.var[0]);
	energy_gaussian(energy, nframes, mark, true, &ec.mean[1], &ec.var[1]);
	memset(out, 0, sizeof *out);
	build_copy(set, &g, &ec, opt, out);
	out->frames = opt->energy_weight > 0 ? with_energy(frames, energy, nframes, set->dim) : NULL;
	out->noise_frames = n;
	gmm_free(&g);
	return true;
}

bool noise_adapt_plausible(const struct hmm_set *set, const float *energy, size_t nframes,
                           const struct align_result *before, const struct align_result *after)
{
	bool *was = xmalloc(sizeof(bool) * (nframes ? nframes : 1)), *now = xmalloc(sizeof(bool) * (nframes ? nframes : 1));
	silence_frames(set, nframes, before, was);
	silence_frames(set, nframes, after, now);
	double taken = 0, speech = 0;
	size_t ntaken = 0, nspeech = 0;
	for (size_t t = 0; t < nframes; t++)
		if (now[t] && !was[t]) {
			taken += energy[t];
			ntaken++;
		} else if (!now[t]) {
			speech += energy[t];
			nspeech++;
		}
	size_t was_speech = 0;
	for (size_t t = 0; t < nframes; t++)
		was_speech += !was[t];
	free(was);
	free(now);
	/* the phones squeezed: faster than NOISE_ADAPT_MAX_RATE phones a
	 * second and NOISE_ADAPT_MAX_SQUEEZE times faster than before */
	size_t phones = 0;
	for (size_t i = 0; i < after->count; i++)
		phones += !silence_model(set, after->segs[i].model[0] ? after->segs[i].model : after->segs[i].name);
	double rate = nspeech ? 100.0 * (double)phones / (double)nspeech : INFINITY;
	double rate0 = was_speech ? 100.0 * (double)phones / (double)was_speech : INFINITY;
	if (rate > NOISE_ADAPT_MAX_RATE && rate > NOISE_ADAPT_MAX_SQUEEZE * rate0)
		return false;
	if (ntaken <= NOISE_ADAPT_MAX_LOUD_FRAMES || nspeech == 0)
		return true;
	return taken / (double)ntaken < speech / (double)nspeech - NOISE_ADAPT_LOUD_MARGIN;
}

void noise_model_free(struct noise_model *m)
{
	struct hmm_set *c = &m->set;
	free(c->bmean);
	free(c->bivar);
	free(c->gconst);
	for (size_t i = 0; i < m->nchanged; i++) {
		free(c->states[m->changed[i]].gauss);
		free(c->states[m->changed[i]].logw);
	}
	free(c->states);
	free(m->frames);
	free(c->state_block_at);
	free(c->state_block);
	free(m->changed);
	memset(m, 0, sizeof *m);
}
