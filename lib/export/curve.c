/* curve.c - key streams as strictly increasing curve samples (see
 * curve.h). */
#include "export/curve.h"

#include <stdlib.h>

#include "util/die.h"

static void push_sample(struct curve *c, double t, const double *w)
{
	if (c->count && t <= c->t[c->count - 1])
		c->count--;                     /* same time: the later key wins */
	c->t[c->count] = t;
	for (int i = 0; i < c->nshapes; i++)
		c->w[c->count * (size_t)c->nshapes + (size_t)i] = w[i];
	c->count++;
}

void curve_from_keys(struct curve *c, const struct key_seq *keys, double duration, double jump)
{
	c->nshapes = keys->nshapes;
	c->t = xmalloc(sizeof *c->t * (keys->count + 2));
	c->w = xmalloc(sizeof *c->w * (keys->count + 2) * (size_t)(c->nshapes ? c->nshapes : 1));
	c->count = 0;
	if (keys->keys[0].time > 0)
		push_sample(c, 0, keys->keys[0].w);
	for (size_t k = 0; k < keys->count && keys->keys[k].time <= duration; k++) {
		const struct key *key = &keys->keys[k];
		/* Keys at one time are a jump: keys_at reaches the first of them
		 * from the left and shows the last from that time on. */
		if (k + 1 < keys->count && keys->keys[k + 1].time == key->time) {
			double before = key->time - jump;
			if (before > 0 && before > c->t[c->count - 1] && (k == 0 || keys->keys[k - 1].time != key->time))
				push_sample(c, before, key->w);
			continue;
		}
		push_sample(c, key->time, key->w);
	}
	if (c->t[c->count - 1] < duration || keys->keys[0].time > duration) {
		double w[MAX_SHAPES];
		keys_at(keys, duration, w);
		push_sample(c, duration, w);
	}
}

void curve_free(struct curve *c)
{
	free(c->t);
	free(c->w);
}
