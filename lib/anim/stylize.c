/* stylize.c - Cut, Power and Decay on key streams (see stylize.h). */
#include "anim/stylize.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

const char *const stylize_param_name[STYLIZE_NPARAMS] = { "cut", "power", "decay" };

double stylize_param_default(int i)
{
	return i == STYLIZE_CUT ? STYLIZE_DEFAULT_CUT : i == STYLIZE_POWER ? STYLIZE_DEFAULT_POWER : STYLIZE_DEFAULT_DECAY;
}

double *stylize_param(struct stylize_params *p, int i)
{
	return i == STYLIZE_CUT ? &p->cut : i == STYLIZE_POWER ? &p->power : &p->decay;
}

double stylize_character_value(const struct character *ch, int i)
{
	return i == STYLIZE_CUT ? ch->cut : i == STYLIZE_POWER ? ch->power : ch->decay;
}

void stylize_params_for(struct stylize_params *p, const struct character *ch, const struct key_seq *keys,
                        const double given[STYLIZE_NPARAMS], double *gram)
{
	memset(p, 0, sizeof *p);
	p->nvertices = 1;
	if (ch) {
		stylize_gram(ch, keys, gram);
		p->gram = gram;
		p->nvertices = (double)ch->neutral.npositions;
	}
	for (int i = 0; i < STYLIZE_NPARAMS; i++) {
		double v = given[i];
		if (isnan(v) && ch)
			v = stylize_character_value(ch, i) / 100;
		*stylize_param(p, i) = isnan(v) ? stylize_param_default(i) / 100 : v;
	}
}

void stylize_add_meta(struct key_seq *keys, const struct stylize_params *p, const struct character *ch)
{
	keys_add_meta(keys, "cut=%.0f power=%.0f decay=%.0f character=%s",
	              100 * p->cut, 100 * p->power, 100 * p->decay, ch ? ch->name : "-");
}

/* Keys closer than this count as this far apart: a speed, not infinity. */
#define MIN_KEY_GAP 0.001

double stylize_speed(const struct key *a, const struct key *b, int n, const double *G, double nvertices)
{
	double dw[MAX_SHAPES], q = 0;
	for (int i = 0; i < n; i++)
		dw[i] = b->w[i] - a->w[i];
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			q += dw[i] * (G ? G[i * n + j] : (i == j)) * dw[j];
	double dt = b->time - a->time;
	if (dt < MIN_KEY_GAP)
		dt = MIN_KEY_GAP;
	return sqrt(fmax(q, 0) / nvertices) / dt;
}

bool stylize_power_factors(const struct key_seq *keys, const struct audio *audio, double *P)
{
	double max = 0;
	for (size_t k = 0; k < keys->count; k++) {
		double end = k + 1 < keys->count ? keys->keys[k + 1].time : keys->keys[k].time;
		P[k] = audio_rms(audio, keys->keys[k].time, end);
		if (P[k] > max)
			max = P[k];
	}
	for (size_t k = 0; k < keys->count; k++)
		P[k] = max > 0 ? P[k] / max : 0;
	return max > 0;
}

/* V of key k between kept keys a and b (speeds sa into it, sb out of it):
 * the mean of the two, leaving out a side that reaches a hold key (the
 * lead or release ramp of a silence is not the mouth's own motion); 0 when
 * both do. */
static double cut_v(const struct key_seq *keys, size_t a, size_t b, double sa, double sb)
{
	bool use_a = !keys->keys[a].hold, use_b = !keys->keys[b].hold;
	if (use_a && use_b)
		return 0.5 * (sa + sb);
	return use_a ? sa : use_b ? sb : 0;
}

/* Cut: returns the keep flags.  Kept keys form a linked list; speed[k] is
 * the speed from kept key k to the next kept key.  The first and last keys
 * and the hold keys are never removed, nor counted among the keys that Cut
 * takes its percentage of. */
static void cut_keys(const struct key_seq *keys, const struct stylize_params *p, bool *keep)
{
	size_t K = keys->count;
	for (size_t k = 0; k < K; k++)
		keep[k] = true;
	if (K < 3 || p->cut <= 0)
		return;
	size_t removable = 0;
	for (size_t k = 1; k + 1 < K; k++)
		removable += !keys->keys[k].hold;
	size_t remove = (size_t)llround(p->cut * (double)removable);
	size_t *prev = xmalloc(sizeof(size_t) * K), *next = xmalloc(sizeof(size_t) * K);
	double *speed = xmalloc(sizeof(double) * K);
	int n = keys->nshapes;
	for (size_t k = 0; k < K; k++) {
		prev[k] = k - 1;
		next[k] = k + 1;
		if (k + 1 < K)
			speed[k] = stylize_speed(&keys->keys[k], &keys->keys[k + 1], n, p->gram, p->nvertices);
	}
	for (size_t r = 0; r < remove; r++) {
		size_t best = 0;
		double best_v = -1;
		for (size_t k = next[0]; k != K - 1; k = next[k]) {
			if (keys->keys[k].hold)
				continue;
			double v = cut_v(keys, prev[k], next[k], speed[prev[k]], speed[k]);
			if (v > best_v) {
				best_v = v;
				best = k;
			}
		}
		keep[best] = false;
		size_t a = prev[best], b = next[best];
		next[a] = b;
		prev[b] = a;
		speed[a] = stylize_speed(&keys->keys[a], &keys->keys[b], n, p->gram, p->nvertices);
	}
	free(prev);
	free(next);
	free(speed);
}

void stylize(struct key_seq *keys, const struct stylize_params *p)
{
	size_t K = keys->count;
	int n = keys->nshapes;
	double *P = NULL;
	if (p->audio && p->power > 0) {
		P = xmalloc(sizeof(double) * (K ? K : 1));
		if (!stylize_power_factors(keys, p->audio, P))
			warn("the audio is silent where the keys are: Power makes every mouth shape %g%% of its weight", 100 * (1 - p->power));
	}
	bool *keep = xmalloc(sizeof(bool) * (K ? K : 1));
	cut_keys(keys, p, keep);
	size_t out = 0;
	for (size_t k = 0; k < K; k++) {
		if (!keep[k])
			continue;
		struct key key = keys->keys[k];
		/* a held silence stays as it is: closed */
		if (key.hold) {
			keys->keys[out++] = key;
			continue;
		}
		if (P)
			for (int i = 0; i < n; i++)
				key.w[i] *= (1 - p->power) + p->power * P[k];
		/* the closing key stays closed: the mouth comes to rest after the line */
		if (out > 0 && p->decay > 0 && k + 1 < K)
			for (int i = 0; i < n; i++)
				key.w[i] = (1 - p->decay) * key.w[i] + p->decay * keys->keys[out - 1].w[i];
		keys->keys[out++] = key;
	}
	keys->count = out;
	free(keep);
	free(P);
}

void stylize_gram(const struct character *ch, const struct key_seq *keys, double *G)
{
	int n = keys->nshapes;
	int idx[MAX_SHAPES];
	for (int i = 0; i < n; i++) {
		idx[i] = character_shape_index(ch, keys->shapes[i]);
		if (idx[i] < 0)
			die_input(ch->dir, 0, "character '%s' has no shape '%s' (the key stream's shapes must all be in character.conf's 'shapes')",
			          ch->name, keys->shapes[i]);
	}
	size_t nv = ch->neutral.npositions;
	for (int i = 0; i < n; i++)
		for (int j = i; j < n; j++) {
			const float *a = ch->deltas[idx[i]], *b = ch->deltas[idx[j]];
			double sum = 0;
			for (size_t v = 0; v < 3 * nv; v++)
				sum += (double)a[v] * b[v];
			G[i * n + j] = G[j * n + i] = sum;
		}
}
