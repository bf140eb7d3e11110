/* tests/fuzz/gmm.c - the denoiser's clean-speech model files ("# iface-gmm
 * 1", gmm_read: iface-denoise --gmm FILE): an accepted model scores a frame
 * without NaN, and its posteriors sum to one. */
#include <math.h>
#include <stdlib.h>

#include "denoise/gmm.h"
#include "fuzz.h"

static const char *path;

static void read(void *unused)
{
	struct gmm g;
	gmm_read(&g, path);
	fuzz_require(g.k > 0 && g.dim > 0, "an accepted model without components");
	double *x = calloc((size_t)g.dim, sizeof *x), *post = calloc((size_t)g.k, sizeof *post);
	float *xf = calloc((size_t)g.dim, sizeof *xf);
	double ll = gmm_loglik(&g, xf, post), sum = 0;
	for (int i = 0; i < g.k; i++)
		sum += post[i];
	fuzz_require(!isnan(ll) && (isinf(ll) || fabs(sum - 1) < 1e-6), "an accepted model scores NaN or bad posteriors");
	free(x);
	free(xf);
	free(post);
	gmm_free(&g);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_file(data, size, "input.gmm");
	fuzz_call(read, NULL);
	return 0;
}
