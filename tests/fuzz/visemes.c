/* tests/fuzz/visemes.c - viseme tables (viseme_table_read: the paper's
 * Table 4 as characters/visemes.table writes it, or a character's own
 * "visemes FILE"), and the keys they make of a fixed phoneme sequence:
 * weights in [0, 1], times that do not decrease. */
#include <string.h>

#include "anim/visemes.h"
#include "fuzz.h"

static const char *path;

static void convert(void *unused)
{
	struct viseme_table t;
	viseme_table_read(&t, path);
	struct phone_seq seq;
	phonemes_init(&seq);
	static const char *const phones[] = { "silB", "k", "o", "N", "n", "i", "ch", "i", "w", "a", "a:", "q", "silE" };
	for (size_t i = 0; i < sizeof phones / sizeof *phones; i++)
		phonemes_add(&seq, 0.1 * (double)i, 0.1 * (double)(i + 1), phones[i]);
	struct key_seq keys;
	const struct visemes_options o = { VISEMES_DEFAULT_LEAD_MS / 1000.0, VISEMES_DEFAULT_RELEASE_MS / 1000.0 };
	visemes_from_phonemes(&t, &seq, &o, &keys);
	for (size_t k = 0; k < keys.count; k++) {
		fuzz_require(k == 0 || keys.keys[k].time >= keys.keys[k - 1].time, "key times that decrease");
		for (int s = 0; s < keys.nshapes; s++)
			fuzz_require(keys.keys[k].w[s] >= 0 && keys.keys[k].w[s] <= 1, "a key weight outside [0, 1]");
	}
	keys_free(&keys);
	phonemes_free(&seq);
	viseme_table_free(&t);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_file(data, size, "input.table");
	fuzz_call(convert, NULL);
	return 0;
}
