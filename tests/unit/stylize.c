/* tests/unit/stylize.c - properties of Cut, Power and Decay (paper §4.2-4.3),
 * and the paper's Fig. 4: Cut removes the key of the fastest mouth (the
 * closed /N/ near frame 33) and recomputes V after each removal; held
 * silences (hold keys) stay closed under all three. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "audio/audio.h"
#include "render/character_load.h"
#include "check.h"
#include "anim/stylize.h"
#include "streams/keys.h"

static char shapes5[MAX_SHAPES][SHAPE_NAME_MAX] = { "A", "I", "U", "E", "O" };

/* A key at a frame (30 fps) with one shape fully on (-1: closed). */
static void add(struct key_seq *k, int frame, int shape, const char *phone)
{
	double w[MAX_SHAPES] = { 0 };
	if (shape >= 0)
		w[shape] = 1;
	keys_add(k, frame / 30.0, w, phone);
}

/* Fig. 4-like sequence: the closed /N/ at frame 33 sits between an open E
 * and an open O two frames later: the fastest mouth of the line. */
static void fig4(struct key_seq *k)
{
	keys_init(k, 5, shapes5);
	add(k, 0, -1, "silB");
	add(k, 6, 0, "a");
	add(k, 13, 1, "i");
	add(k, 20, 2, "u");
	add(k, 27, 3, "e");
	add(k, 33, -1, "N");
	add(k, 35, 4, "o");
	add(k, 44, 0, "a");
	add(k, 52, 1, "i");
	add(k, 60, -1, "end");
}

/* A line with held silences, as iface-visemes writes it: a lead-in held
 * closed (hold keys at 0 and 0.46 s, lead 40 ms), a pause held closed
 * (release 80 ms, lead 40 ms) and a closing silence.  The ramps at the
 * silences are the fastest motion of the line; the fast closed N at 0.76 s
 * is the mouth's own. */
static void held(struct key_seq *k)
{
	keys_init(k, 5, shapes5);
	double z[MAX_SHAPES] = { 0 };
	keys_add(k, 0.00, z, "silB")->hold = true;
	keys_add(k, 0.46, z, "silB")->hold = true;
	add(k, 15, 0, "a");            /* 0.500 */
	add(k, 20, 1, "i");
	add(k, 22, -1, "N");           /* 0.733: fast closed */
	add(k, 24, 3, "e");
	add(k, 30, 4, "o");            /* 1.000, then a pause at 1.1 s */
	keys_add(k, 1.18, z, "sp")->hold = true;
	keys_add(k, 1.36, z, "sp")->hold = true;
	add(k, 42, 0, "a");            /* 1.400 */
	add(k, 48, 2, "u");
	keys_add(k, 1.78, z, "silE")->hold = true;
	keys_add(k, 2.20, z, "end");
}

static bool holds_closed(const struct key_seq *k, size_t want)
{
	size_t n = 0;
	for (size_t i = 0; i < k->count; i++)
		if (k->keys[i].hold) {
			n++;
			for (int s = 0; s < k->nshapes; s++)
				if (k->keys[i].w[s] != 0)
					return false;
		}
	return n == want;
}

static bool same_keys(const struct key_seq *a, const struct key_seq *b)
{
	if (a->count != b->count)
		return false;
	for (size_t i = 0; i < a->count; i++) {
		if (fabs(a->keys[i].time - b->keys[i].time) > 1e-12 || strcmp(a->keys[i].phone, b->keys[i].phone) ||
		    a->keys[i].hold != b->keys[i].hold)
			return false;
		for (int s = 0; s < a->nshapes; s++)
			if (fabs(a->keys[i].w[s] - b->keys[i].w[s]) > 1e-12)
				return false;
	}
	return true;
}

static bool has_phone(const struct key_seq *k, const char *phone)
{
	for (size_t i = 0; i < k->count; i++)
		if (!strcmp(k->keys[i].phone, phone))
			return true;
	return false;
}

static struct key_seq copy(const struct key_seq *k)
{
	struct key_seq c;
	keys_init(&c, k->nshapes, (char (*)[SHAPE_NAME_MAX])k->shapes);
	for (size_t i = 0; i < k->count; i++)
		keys_add(&c, k->keys[i].time, k->keys[i].w, k->keys[i].phone)->hold = k->keys[i].hold;
	return c;
}

/* A synthetic recording: a tone whose loudness differs per key segment. */
static struct audio loudness_steps(const struct key_seq *k, const double *amp)
{
	struct audio a = { .rate = 16000 };
	double end = k->keys[k->count - 1].time;
	a.count = (size_t)(end * a.rate);
	a.samples = calloc(a.count, sizeof(float));
	for (size_t i = 0; i < a.count; i++) {
		double t = (double)i / a.rate;
		size_t seg = 0;
		while (seg + 1 < k->count && k->keys[seg + 1].time <= t)
			seg++;
		a.samples[i] = (float)(amp[seg] * sin(2 * M_PI * 220 * t));
	}
	return a;
}

int main(void)
{
	struct key_seq base, k;
	fig4(&base);

	/* Fig. 4: with 8 inner keys, Cut 10% removes round(0.8) = 1 key: /N/ */
	k = copy(&base);
	stylize(&k, &(struct stylize_params){ .cut = 0.10, .nvertices = 1 });
	CHECK("fig4: cut 10% removes exactly one key", k.count == base.count - 1);
	CHECK("fig4: the removed key is the closed /N/ near frame 33", !has_phone(&k, "N"));
	{
		double best = -1;
		size_t best_k = 0;
		for (size_t i = 1; i + 1 < base.count; i++) {
			double v = 0.5 * (stylize_speed(&base.keys[i - 1], &base.keys[i], 5, NULL, 1) +
			                  stylize_speed(&base.keys[i], &base.keys[i + 1], 5, NULL, 1));
			if (v > best) { best = v; best_k = i; }
		}
		CHECK("fig4: /N/ has the largest V", !strcmp(base.keys[best_k].phone, "N"));
	}
	keys_free(&k);

	/* V is recomputed after each removal: removing /N/ joins e and o, whose
	 * new gap is slower, so the second removal is not what the initial V
	 * ranking says. */
	{
		double v[16];
		for (size_t i = 1; i + 1 < base.count; i++)
			v[i] = 0.5 * (stylize_speed(&base.keys[i - 1], &base.keys[i], 5, NULL, 1) +
			              stylize_speed(&base.keys[i], &base.keys[i + 1], 5, NULL, 1));
		size_t second = 0;
		for (size_t i = 1; i + 1 < base.count; i++)
			if (strcmp(base.keys[i].phone, "N") && (!second || v[i] > v[second]))
				second = i;
		k = copy(&base);
		stylize(&k, &(struct stylize_params){ .cut = 0.25, .nvertices = 1 });   /* round(2.0) = 2 */
		CHECK("cut 25% removes two keys", k.count == base.count - 2);
		CHECK("recomputed V: the initial runner-up 'o' survives", !strcmp(base.keys[second].phone, "o") && has_phone(&k, "o"));
		keys_free(&k);
	}

	/* identity */
	k = copy(&base);
	stylize(&k, &(struct stylize_params){ .nvertices = 1 });
	CHECK("cut 0 power 0 decay 0 is the identity", same_keys(&k, &base));
	keys_free(&k);

	/* Cut 100: only the first and last keys remain */
	k = copy(&base);
	stylize(&k, &(struct stylize_params){ .cut = 1, .nvertices = 1 });
	CHECK("cut 100 leaves only the first and last keys",
	      k.count == 2 && !strcmp(k.keys[0].phone, "silB") && !strcmp(k.keys[1].phone, "end"));
	keys_free(&k);

	/* Power 100: weights proportional to the segment RMS */
	{
		double amp[16] = { 0.05, 0.8, 0.4, 0.2, 0.6, 0.1, 0.3, 0.7, 0.5, 0.0 };
		struct audio a = loudness_steps(&base, amp);
		k = copy(&base);
		stylize(&k, &(struct stylize_params){ .power = 1, .nvertices = 1, .audio = &a });
		bool prop = true;
		for (size_t i = 0; i + 1 < k.count; i++)
			for (int s = 0; s < 5; s++) {
				double want = base.keys[i].w[s] * amp[i] / 0.8;
				if (fabs(k.keys[i].w[s] - want) > 0.01)
					prop = false;
			}
		CHECK("power 100 makes weights proportional to the segment RMS", prop);
		keys_free(&k);
		k = copy(&base);
		stylize(&k, &(struct stylize_params){ .power = 0, .nvertices = 1, .audio = &a });
		CHECK("power 0 leaves weights alone", same_keys(&k, &base));
		keys_free(&k);
		free(a.samples);
	}

	/* Decay keeps the key count; 100% freezes the first pose */
	k = copy(&base);
	stylize(&k, &(struct stylize_params){ .decay = 0.3, .nvertices = 1 });
	CHECK("decay keeps the key count", k.count == base.count);
	CHECK("decay 30%: w'_k = 0.7 w_k + 0.3 w'_{k-1}",
	      fabs(k.keys[2].w[0] - (0.7 * 0 + 0.3 * 0.7)) < 1e-9 && fabs(k.keys[1].w[0] - 0.7) < 1e-9);
	keys_free(&k);
	k = copy(&base);
	stylize(&k, &(struct stylize_params){ .decay = 1, .nvertices = 1 });
	bool frozen = true;
	for (size_t i = 0; i < k.count; i++)
		for (int s = 0; s < 5; s++)
			if (k.keys[i].w[s] != base.keys[0].w[s])
				frozen = false;
	CHECK("decay 100 freezes the first pose", frozen && k.count == base.count);
	keys_free(&k);

	/* Held silences: no Cut removes a hold key nor counts it, Decay and
	 * Power leave them closed, the identity stays the identity, and V
	 * leaves out the ramps at the silences */
	{
		struct key_seq h;
		held(&h);
		k = copy(&h);
		stylize(&k, &(struct stylize_params){ .nvertices = 1 });
		CHECK("held: cut 0 power 0 decay 0 is the identity", same_keys(&k, &h) && holds_closed(&k, 5));
		keys_free(&k);

		k = copy(&h);
		stylize(&k, &(struct stylize_params){ .cut = 1, .nvertices = 1 });
		CHECK("held: cut 100 leaves the first, the last and every hold key",
		      k.count == 6 && holds_closed(&k, 5) && !strcmp(k.keys[5].phone, "end"));
		keys_free(&k);

		/* 7 speech keys: cut 15% removes round(1.05) = 1, the fast N, not
		 * a key beside a silence whose ramp is faster */
		k = copy(&h);
		stylize(&k, &(struct stylize_params){ .cut = 0.15, .nvertices = 1 });
		CHECK("held: cut counts only the speech keys", k.count == h.count - 1);
		CHECK("held: the ramps into and out of silences are not V: N goes first", !has_phone(&k, "N"));
		keys_free(&k);

		double amp[16] = { 0.0, 0.3, 0.8, 0.4, 0.2, 0.6, 0.5, 0.01, 0.02, 0.7, 0.5, 0.0, 0.0 };
		struct audio a = loudness_steps(&h, amp);
		k = copy(&h);
		stylize(&k, &(struct stylize_params){ .cut = 0.3, .power = 1, .decay = 0.6, .nvertices = 1, .audio = &a });
		CHECK("held: cut, power 100 and decay 60 keep every silence closed", holds_closed(&k, 5));
		{
			/* and the mouth between two hold keys is closed all along */
			bool closed = true;
			double w[MAX_SHAPES];
			for (double t = 0; t < 2.2; t += 0.001) {
				keys_at(&k, t, w);
				bool in_hold = (t <= 0.46) || (t >= 1.18 && t <= 1.36) || t >= 1.78;
				for (int s = 0; s < 5 && in_hold; s++)
					if (w[s] > 1e-12)
						closed = false;
			}
			CHECK("held: no shape is carried into a silence", closed);
		}
		keys_free(&k);
		free(a.samples);
		keys_free(&h);
	}

	/* The metric G from a character: speed is the RMS vertex speed */
	{
		struct character ch;
		character_load(&ch, "tests/fixtures/mouth");
		double G[25];
		stylize_gram(&ch, &base, G);
		struct key a = base.keys[0], b = base.keys[1];   /* closed -> A in 0.2 s */
		double rms = 0;
		int ia = character_shape_index(&ch, "A");
		for (size_t v = 0; v < 3 * ch.neutral.npositions; v++)
			rms += (double)ch.deltas[ia][v] * ch.deltas[ia][v];
		rms = sqrt(rms / ch.neutral.npositions) / (b.time - a.time);
		CHECK("speed with G is the RMS vertex speed",
		      fabs(stylize_speed(&a, &b, 5, G, (double)ch.neutral.npositions) - rms) < 1e-9);
		character_free(&ch);
	}
	keys_free(&base);
	return CHECK_DONE();
}
