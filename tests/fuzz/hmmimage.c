/* tests/fuzz/hmmimage.c - compiled model images (hmmimage_read: iface-align
 * -m X.ifhmm, or the image beside a model).  The input's table and header
 * hashes are set again before it is read (hmmimage_seal), so that the
 * fuzzer reaches the checks behind them (every section, index and
 * relinked pointer); the gaussians keep their hash.  An accepted image
 * must score a frame in every state without NaN and its HMMs' indices must
 * hold.  (Its logical names are not looked up: a damaged table, hashed
 * again, may be out of order, and then a name is not found; a lookup never
 * leaves the table.)  A mapped file is a heap copy here (fuzz.h), so the
 * tables are always relocated. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "asr/hmmimage.h"
#include "fuzz.h"

static const char *path;

static void read(void *unused)
{
	struct hmm_set set;
	hmmimage_read(&set, path);
	float *x = calloc((size_t)set.dim, sizeof *x);
	for (size_t s = 0; s < set.nstates && s < 256; s++)
		fuzz_require(!isnan(hmm_state_loglik(&set, (int)s, x)), "a state of an accepted image scores NaN");
	free(x);
	for (size_t i = 0; i < set.nmodels; i++) {
		const struct hmm_model *h = &set.models[i];
		fuzz_require(h->trans >= 0 && (size_t)h->trans < set.ntrans && set.trans[h->trans].n == h->n,
		             "an HMM whose transition matrix does not fit");
		for (int k = 0; k < h->n - 2; k++)
			fuzz_require(h->state[k] >= 0 && (size_t)h->state[k] < set.nstates, "an HMM state beyond the states");
	}
	hmm_find(&set, "a");
	hmm_free(&set);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_image_file(data, size, "input.ifhmm", hmmimage_seal);
	fuzz_call(read, NULL);
	return 0;
}
