/* tests/fuzz/keys.c - key streams (keys_read).  What is accepted has
 * times in [0, STREAM_SECONDS_MAX] that do not decrease, weights in
 * [0, 1] and phone names without control characters; written back it
 * reads again (as many keys), and keys_at interpolates within [0, 1]. */
#include <math.h>
#include <stdio.h>

#include "fuzz.h"
#include "streams/fields.h"
#include "streams/keys.h"


static void read_and_write(void *arg)
{
	struct fuzz_round_trip *rt = arg;
	struct key_seq seq;
	keys_read(&seq, rt->in);
	for (size_t k = 0; k < seq.count; k++) {
		const struct key *key = &seq.keys[k];
		fuzz_require(isfinite(key->time) && key->time >= 0 && key->time <= STREAM_SECONDS_MAX &&
		             (k == 0 || key->time >= seq.keys[k - 1].time), "key times out of order or beyond the limit");
		for (const unsigned char *p = (const unsigned char *)key->phone; *p; p++)
			fuzz_require(*p >= 0x20 && *p != 0x7f, "a phone name with a control character was accepted");
	}
	double w[MAX_SHAPES];
	for (int i = 0; i <= 8; i++) {
		keys_at(&seq, seq.keys[seq.count - 1].time * i / 7.0 - 0.1, w);
		for (int s = 0; s < seq.nshapes; s++)
			fuzz_require(w[s] >= 0 && w[s] <= 1, "an interpolated weight outside [0, 1]");
	}
	rt->count = seq.count;
	FILE *out = fopen(rt->out, "w");
	keys_write(out, &seq);
	fclose(out);
	keys_free(&seq);
}

static void read_again(void *arg)
{
	struct fuzz_round_trip *rt = arg;
	struct key_seq seq;
	keys_read(&seq, rt->out);
	fuzz_require(seq.count == rt->count, "the stream written back reads as other keys");
	keys_free(&seq);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_round_trip(data, size, "input.keys", "output.keys", read_and_write, read_again);
	return 0;
}
