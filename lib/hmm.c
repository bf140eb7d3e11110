/* hmm.c - the in-memory HMM set and its likelihoods (see hmm.h). */
#include "hmm.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "die.h"

#define LOG_2PI 1.8378770664093453

void hmm_init(struct hmm_set *set, const char *source)
{
	memset(set, 0, sizeof *set);
	set->source = xstrdup(source ? source : "model");
	strcpy(set->frontend, "htk");
}

void hmm_free(struct hmm_set *set)
{
	for (size_t i = 0; i < set->nstates; i++) {
		free(set->states[i].name);
		free(set->states[i].gauss);
		free(set->states[i].logw);
	}
	for (size_t i = 0; i < set->ntrans; i++) {
		free(set->trans[i].name);
		free(set->trans[i].logp);
	}
	for (size_t i = 0; i < set->nmodels; i++) {
		free(set->models[i].name);
		free(set->models[i].state);
	}
	for (size_t i = 0; i < set->nlogical; i++)
		free(set->logical[i].name);
	free(set->states);
	free(set->trans);
	free(set->models);
	free(set->logical);
	free(set->mean);
	free(set->ivar);
	free(set->bmean);
	free(set->bivar);
	free(set->gconst);
	free(set->source);
	if (set->hooks) {
		if (set->hooks->free_ctx)
			set->hooks->free_ctx(set->hooks->ctx);
		free(set->hooks);
	}
	memset(set, 0, sizeof *set);
}

void hmm_reserve_gauss(struct hmm_set *set, size_t n)
{
	if (n <= set->gauss_cap)
		return;
	size_t d = (size_t)set->dim;
	set->mean = xrealloc(set->mean, n * d * sizeof(float));
	set->ivar = xrealloc(set->ivar, n * d * sizeof(float));
	set->gconst = xrealloc(set->gconst, n * sizeof(float));
	set->gauss_cap = n;
}

int hmm_add_gauss(struct hmm_set *set, const float *mean, const float *var, double gconst)
{
	size_t d = (size_t)set->dim;
	if (set->ngauss + 1 > set->gauss_cap)
		hmm_reserve_gauss(set, set->gauss_cap ? set->gauss_cap * 2 : 256);
	size_t g = set->ngauss++;
	bool given = gconst >= 0;  /* false for NAN too */
	double gc = (double)d * LOG_2PI;
	for (size_t i = 0; i < d; i++) {
		double v = var[i] > 1e-20 ? var[i] : 1e-20;
		set->mean[g * d + i] = mean[i];
		set->ivar[g * d + i] = (float)(1.0 / v);
		if (!given)
			gc += log(v);
	}
	set->gconst[g] = (float)(given ? gconst : gc);
	return (int)g;
}

static char *dup_or_null(const char *s) { return s && *s ? xstrdup(s) : NULL; }

int hmm_add_state(struct hmm_set *set, const char *name, int ncomp, const int *gauss, const float *logw)
{
	GROW(set->states, set->states_cap, set->nstates + 1);
	struct hmm_state *s = &set->states[set->nstates];
	s->name = dup_or_null(name);
	s->gauss = xmalloc(sizeof(int) * (size_t)(ncomp > 0 ? ncomp : 1));
	s->logw = xmalloc(sizeof(float) * (size_t)(ncomp > 0 ? ncomp : 1));
	s->ncomp = 0;
	for (int m = 0; m < ncomp; m++) {
		if (!(logw[m] > -INFINITY) || gauss[m] < 0)
			continue;
		s->gauss[s->ncomp] = gauss[m];
		s->logw[s->ncomp++] = logw[m];
	}
	return (int)set->nstates++;
}

int hmm_add_trans(struct hmm_set *set, const char *name, int n, const float *logp)
{
	GROW(set->trans, set->trans_cap, set->ntrans + 1);
	struct hmm_trans *t = &set->trans[set->ntrans];
	t->name = dup_or_null(name);
	t->n = n;
	t->logp = xmalloc(sizeof(float) * (size_t)n * (size_t)n);
	memcpy(t->logp, logp, sizeof(float) * (size_t)n * (size_t)n);
	return (int)set->ntrans++;
}

int hmm_add_model(struct hmm_set *set, const char *name, int n, const int *state, int trans)
{
	GROW(set->models, set->models_cap, set->nmodels + 1);
	struct hmm_model *m = &set->models[set->nmodels];
	m->name = xstrdup(name);
	m->n = n;
	m->state = xmalloc(sizeof(int) * (size_t)(n > 2 ? n - 2 : 1));
	for (int i = 0; i < n - 2; i++)
		m->state[i] = state[i];
	m->trans = trans;
	return (int)set->nmodels++;
}

int hmm_find_physical(const struct hmm_set *set, const char *name)
{
	for (size_t i = 0; i < set->nmodels; i++)
		if (strcmp(set->models[i].name, name) == 0)
			return (int)i;
	return -1;
}

bool hmm_add_logical(struct hmm_set *set, const char *name, const char *physical)
{
	int m = hmm_find_physical(set, physical);
	if (m < 0)
		return false;
	hmm_add_logical_index(set, name, m);
	return true;
}

void hmm_add_logical_index(struct hmm_set *set, const char *name, int model)
{
	GROW(set->logical, set->logical_cap, set->nlogical + 1);
	set->logical[set->nlogical].name = xstrdup(name);
	set->logical[set->nlogical++].model = model;
}

static int cmp_logical(const void *a, const void *b)
{
	return strcmp(((const struct hmm_logical *)a)->name, ((const struct hmm_logical *)b)->name);
}

void hmm_finish(struct hmm_set *set)
{
	if (set->dim <= 0 || set->nmodels == 0)
		die_input(set->source, 0, "acoustic model has no HMMs");
	bool own_scores = set->hooks && set->hooks->state_loglik;
	for (size_t i = 0; i < set->nstates && !own_scores; i++) {
		const struct hmm_state *s = &set->states[i];
		if (s->ncomp == 0)
			die_input(set->source, 0, "acoustic model: state %zu has no mixture component", i);
		for (int m = 0; m < s->ncomp; m++)
			if (s->gauss[m] < 0 || (size_t)s->gauss[m] >= set->ngauss)
				die_input(set->source, 0, "acoustic model: state %zu refers to a missing gaussian", i);
	}
	for (size_t i = 0; i < set->nmodels; i++) {
		const struct hmm_model *m = &set->models[i];
		if (m->n < 3 || m->trans < 0 || (size_t)m->trans >= set->ntrans || set->trans[m->trans].n != m->n)
			die_input(set->source, 0, "acoustic model: HMM %s has a bad transition matrix", m->name);
		for (int k = 0; k < m->n - 2; k++)
			if (m->state[k] < 0 || (size_t)m->state[k] >= set->nstates)
				die_input(set->source, 0, "acoustic model: HMM %s refers to a missing state", m->name);
	}
	/* the blocked copy of the gaussians (none when the hooks score) */
	size_t nb = own_scores ? 0 : (set->ngauss + HMM_BLOCK - 1) / HMM_BLOCK, d = (size_t)set->dim;
	free(set->bmean);
	free(set->bivar);
	set->bmean = xcalloc(nb * d * HMM_BLOCK + 1, sizeof(float));
	set->bivar = xcalloc(nb * d * HMM_BLOCK + 1, sizeof(float));
	for (size_t g = 0; g < set->ngauss && !own_scores; g++)
		for (size_t i = 0; i < d; i++) {
			size_t at = ((g / HMM_BLOCK) * d + i) * HMM_BLOCK + g % HMM_BLOCK;
			set->bmean[at] = set->mean[g * d + i];
			set->bivar[at] = set->ivar[g * d + i];
		}
	/* physical names are logical names too, unless a list already has them */
	if (set->nlogical)
		qsort(set->logical, set->nlogical, sizeof *set->logical, cmp_logical);
	size_t had = set->nlogical;
	for (size_t i = 0; i < set->nmodels; i++) {
		struct hmm_logical key = { set->models[i].name, 0 };
		if (had && bsearch(&key, set->logical, had, sizeof key, cmp_logical))
			continue;
		GROW(set->logical, set->logical_cap, set->nlogical + 1);
		set->logical[set->nlogical].name = xstrdup(set->models[i].name);
		set->logical[set->nlogical++].model = (int)i;
	}
	qsort(set->logical, set->nlogical, sizeof *set->logical, cmp_logical);
	/* a name listed twice: the first listing stays (qsort is not stable:
	 * equal names map to the same model in the lists we read) */
	size_t k = 0;
	for (size_t i = 0; i < set->nlogical; i++) {
		if (k && strcmp(set->logical[k - 1].name, set->logical[i].name) == 0) {
			free(set->logical[i].name);
			continue;
		}
		set->logical[k++] = set->logical[i];
	}
	set->nlogical = k;
}

int hmm_find(const struct hmm_set *set, const char *logical)
{
	struct hmm_logical key = { (char *)logical, 0 };
	const struct hmm_logical *l = set->nlogical
		? bsearch(&key, set->logical, set->nlogical, sizeof key, cmp_logical) : NULL;
	if (l)
		return l->model;
	return set->hooks && set->hooks->resolve ? set->hooks->resolve(set, logical) : -1;
}

float hmm_gauss_loglik(const struct hmm_set *set, int g, const float *x)
{
	int d = set->dim;
	const float *m = set->mean + (size_t)g * (size_t)d, *iv = set->ivar + (size_t)g * (size_t)d;
	float acc = 0;
	for (int i = 0; i < d; i++) {
		float diff = x[i] - m[i];
		acc += diff * diff * iv[i];
	}
	return -0.5f * (set->gconst[g] + acc);
}

typedef float vec4 __attribute__((vector_size(16)));

void hmm_block_loglik(const struct hmm_set *set, size_t b, const float *x, float *out)
{
	size_t d = (size_t)set->dim;
	const float *m = set->bmean + b * d * HMM_BLOCK, *iv = set->bivar + b * d * HMM_BLOCK;
	/* two 4-wide accumulators that stay in registers (GCC/Clang vector
	 * extension; SSE on any x86-64) */
	vec4 acc0 = { 0 }, acc1 = { 0 };
	for (size_t i = 0; i < d; i++, m += HMM_BLOCK, iv += HMM_BLOCK) {
		vec4 m0, m1, v0, v1;
		memcpy(&m0, m, sizeof m0);
		memcpy(&m1, m + 4, sizeof m1);
		memcpy(&v0, iv, sizeof v0);
		memcpy(&v1, iv + 4, sizeof v1);
		vec4 d0 = x[i] - m0, d1 = x[i] - m1;
		acc0 += d0 * d0 * v0;
		acc1 += d1 * d1 * v1;
	}
	float acc[HMM_BLOCK];
	memcpy(acc, &acc0, sizeof acc0);
	memcpy(acc + 4, &acc1, sizeof acc1);
	size_t g0 = b * HMM_BLOCK;
	for (int l = 0; l < HMM_BLOCK; l++)
		out[l] = g0 + (size_t)l < set->ngauss ? -0.5f * (set->gconst[g0 + (size_t)l] + acc[l]) : -INFINITY;
}

/* log sum exp over n terms, n >= 1 */
static float log_sum(const float *v, int n)
{
	float mx = v[0];
	for (int i = 1; i < n; i++)
		if (v[i] > mx) mx = v[i];
	if (!(mx > -INFINITY))
		return mx;
	float s = 0;
	for (int i = 0; i < n; i++)
		if (v[i] - mx > -24.0f)  /* below that a term adds < 4e-11 of the sum */
			s += expf(v[i] - mx);
	return mx + logf(s);
}

float hmm_state_loglik(const struct hmm_set *set, int state, const float *x)
{
	if (set->hooks && set->hooks->state_loglik)
		return set->hooks->state_loglik(set, NULL, -1, x, state);
	const struct hmm_state *s = &set->states[state];
	if (s->ncomp <= 0)
		return -INFINITY;
	float buf[256], *v = s->ncomp <= 256 ? buf : xmalloc(sizeof(float) * (size_t)s->ncomp);
	for (int m = 0; m < s->ncomp; m++)
		v[m] = s->logw[m] + hmm_gauss_loglik(set, s->gauss[m], x);
	float r = log_sum(v, s->ncomp);
	if (v != buf)
		free(v);
	return r;
}

void hmm_scorer_init(struct hmm_scorer *sc, const struct hmm_set *set)
{
	memset(sc, 0, sizeof *sc);
	sc->set = set;
	sc->frame = -1;
	sc->gstamp = xmalloc(sizeof(long) * (set->ngauss + 1));
	sc->gcache = xmalloc(sizeof(float) * (set->ngauss + HMM_BLOCK));
	sc->sstamp = xmalloc(sizeof(long) * (set->nstates + 1));
	sc->scache = xmalloc(sizeof(float) * (set->nstates + 1));
	for (size_t i = 0; i < set->ngauss; i++)
		sc->gstamp[i] = -1;
	for (size_t i = 0; i < set->nstates; i++)
		sc->sstamp[i] = -1;
	if (set->hooks && set->hooks->scratch_new)
		sc->scratch = set->hooks->scratch_new(set);
}

void hmm_scorer_free(struct hmm_scorer *sc)
{
	if (sc->scratch && sc->set->hooks && sc->set->hooks->scratch_free)
		sc->set->hooks->scratch_free(sc->scratch);
	free(sc->gstamp);
	free(sc->gcache);
	free(sc->sstamp);
	free(sc->scache);
	memset(sc, 0, sizeof *sc);
}

void hmm_scorer_frame(struct hmm_scorer *sc, long t, const float *x)
{
	sc->frame = t;
	sc->x = x;
}

float hmm_scorer_state(struct hmm_scorer *sc, int state)
{
	if (sc->sstamp[state] == sc->frame)
		return sc->scache[state];
	const struct hmm_set *set = sc->set;
	if (set->hooks && set->hooks->state_loglik) {
		float r = set->hooks->state_loglik(set, sc->scratch, sc->frame, sc->x, state);
		sc->sstamp[state] = sc->frame;
		sc->scache[state] = r;
		return r;
	}
	const struct hmm_state *s = &set->states[state];
	if (s->ncomp <= 0)
		return -INFINITY;
	float buf[256], *v = s->ncomp <= 256 ? buf : xmalloc(sizeof(float) * (size_t)s->ncomp);
	for (int m = 0; m < s->ncomp; m++) {
		int g = s->gauss[m];
		if (sc->gstamp[g] != sc->frame) {
			/* the whole block: its neighbours are most likely this
			 * state's (or this codebook's) other components */
			size_t b = (size_t)g / HMM_BLOCK, g0 = b * HMM_BLOCK;
			hmm_block_loglik(set, b, sc->x, sc->gcache + g0);
			for (size_t l = g0; l < g0 + HMM_BLOCK && l < set->ngauss; l++)
				sc->gstamp[l] = sc->frame;
		}
		v[m] = s->logw[m] + sc->gcache[g];
	}
	float r = log_sum(v, s->ncomp);
	if (v != buf)
		free(v);
	sc->sstamp[state] = sc->frame;
	sc->scache[state] = r;
	return r;
}

static const char *const base_names[] = {
	"WAVEFORM", "LPC", "LPREFC", "LPCEPSTRA", "LPDELCEP", "IREFC",
	"MFCC", "FBANK", "MELSPEC", "USER", "DISCRETE", "PLP",
};
static const char qual_letters[] = "ENDACZK0VT";

char *hmm_kind_name(unsigned kind, char *buf)
{
	unsigned base = kind & HMM_KIND_BASEMASK;
	if (base < sizeof base_names / sizeof *base_names)
		strcpy(buf, base_names[base]);
	else
		sprintf(buf, "KIND%u", base);
	for (int q = 0; qual_letters[q]; q++)
		if (kind & (0x40u << q)) {
			size_t n = strlen(buf);
			buf[n] = '_';
			buf[n + 1] = qual_letters[q];
			buf[n + 2] = 0;
		}
	return buf;
}

bool hmm_kind_parse(const char *name, unsigned *kind)
{
	size_t len = strcspn(name, "_");
	unsigned k = 0;
	bool found = false;
	for (unsigned b = 0; b < sizeof base_names / sizeof *base_names; b++)
		if (strlen(base_names[b]) == len && strncasecmp(name, base_names[b], len) == 0) {
			k = b;
			found = true;
		}
	if (!found)
		return false;
	for (const char *p = name + len; *p; p += 2) {
		if (p[0] != '_' || !p[1])
			return false;
		const char *q = strchr(qual_letters, p[1] >= 'a' ? p[1] - 32 : p[1]);
		if (!q)
			return false;
		k |= 0x40u << (q - qual_letters);
	}
	*kind = k;
	return true;
}

size_t hmm_total_components(const struct hmm_set *set)
{
	size_t n = 0;
	for (size_t i = 0; i < set->nstates; i++)
		n += (size_t)set->states[i].ncomp;
	return n;
}
