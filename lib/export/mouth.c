/* mouth.c - the drawn mouth a key shows, and switch tracks of them (see
 * mouth.h). */
#include "export/mouth.h"

#include <math.h>
#include <string.h>

#include "util/die.h"

static bool phone_in(const char *phone, const char *const *list)
{
	for (; *list; list++)
		if (!strcmp(phone, *list))
			return true;
	return false;
}

struct mouth_choice mouth_of_key(const struct key_seq *keys, const struct key *k)
{
	static const char *const lips_closed[] = { "m", "my", "b", "by", "p", "py", NULL };
	static const char *const lip_teeth[] = { "f", "v", NULL };
	static const char *const rounded[] = { "w", NULL };
	static const char *const tongue[] = { "r", "ry", NULL };
	struct mouth_choice c = { MOUTH_SHAPE, -1, 0 };
	if (k->hold)
		c.mouth = MOUTH_REST;          /* a silence held closed */
	else if (phone_in(k->phone, lips_closed))
		c.mouth = MOUTH_LIPS_CLOSED;
	else if (phone_in(k->phone, lip_teeth))
		c.mouth = MOUTH_LIP_TEETH;
	else if (phone_in(k->phone, rounded))
		c.mouth = MOUTH_ROUNDED;
	else if (phone_in(k->phone, tongue))
		c.mouth = MOUTH_TONGUE;
	if (c.mouth != MOUTH_SHAPE)
		return c;
	for (int i = 0; i < keys->nshapes; i++)
		if (k->w[i] >= MOUTH_REST_BELOW && (c.shape < 0 || k->w[i] > k->w[c.shape]))
			c.shape = i;
	if (c.shape < 0) {
		c.mouth = MOUTH_REST;
		return c;
	}
	c.weight = k->w[c.shape];
	if (c.weight < MOUTH_WEAK_BELOW && !strchr("aiueoAIUEO-", k->phone[0]))
		c.mouth = MOUTH_CONSONANT;
	return c;
}

struct mouth_switch *mouth_track(const struct key_seq *keys, double rate, long end_tick,
                                 const char *rest_name, mouth_name_fn *name_of, void *ctx, size_t *count)
{
	struct mouth_switch *sw = xmalloc(sizeof *sw * (keys->count + 1));
	size_t n = 0;
	for (size_t k = 0; k < keys->count; k++) {
		struct mouth_switch s = { lround(keys->keys[k].time * rate), name_of(keys, &keys->keys[k], ctx) };
		if (end_tick > 0 && s.tick >= end_tick)
			break;
		if (n && sw[n - 1].tick == s.tick)
			n--;                       /* same tick: the later key wins */
		if (!n && s.tick > 0)
			sw[n++] = (struct mouth_switch){ 0, rest_name };
		if (n && !strcmp(sw[n - 1].name, s.name))
			continue;                  /* no change of mouth */
		sw[n++] = s;
	}
	*count = n;
	return sw;
}
