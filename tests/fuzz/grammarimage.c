/* tests/fuzz/grammarimage.c - compiled grammars of iface-align --free
 * (grammarimage_load: --bigram FILE.ifgram, or the image beside the
 * n-gram).  The input's hashes are set again before it is read
 * (grammarimage_seal), so that the fuzzer reaches the checks behind them;
 * an accepted grammar must hold no NaN and give every row of its
 * n-gram (phone_grammar_row) without reading out of bounds. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "asr/grammarimage.h"
#include "fuzz.h"

static const char *path;

static void load(void *unused)
{
	struct phone_grammar g;
	grammarimage_load(&g, path);
	float *row = malloc(sizeof(float) * (size_t)g.n);
	for (int u = 0; u < g.n && u < 64; u++) {
		phone_grammar_row(&g, -1, u, row);
		phone_grammar_row(&g, g.silb, u, row);
		for (int w = 0; w < g.n && w < 8; w++)
			phone_grammar_row(&g, w, u, row);
	}
	for (int i = 0; i < g.n * g.n; i++)
		fuzz_require(!isnan(g.logp[i]), "a grammar with a NaN log-probability");
	free(row);
	phone_grammar_free(&g);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_image_file(data, size, "input.ifgram", grammarimage_seal);
	fuzz_call(load, NULL);
	return 0;
}
