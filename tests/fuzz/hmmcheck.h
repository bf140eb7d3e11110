/* hmmcheck.h - what the acoustic model harnesses (binhmm.c, htkmmf.c,
 * sphinx.c) check in a model their reader accepted: every state scores a
 * frame (the indices hold), and every model's name finds it again. */
#ifndef IFACE_FUZZ_HMMCHECK_H
#define IFACE_FUZZ_HMMCHECK_H

#include <math.h>
#include <stdlib.h>

#include "asr/hmm.h"
#include "fuzz.h"

static inline void hmm_check_model(const struct hmm_set *set)
{
	fuzz_require(set->dim > 0 && set->dim <= 4096, "an accepted model with a strange vector size");
	float *x = calloc((size_t)set->dim, sizeof *x);
	size_t n = set->nstates < 256 ? set->nstates : 256;
	for (size_t s = 0; s < n; s++)
		fuzz_require(!isnan(hmm_state_loglik(set, (int)s, x)), "a state of an accepted model scores NaN");
	free(x);
	size_t m = set->nmodels < 256 ? set->nmodels : 256;
	for (size_t i = 0; i < m; i++) {
		const struct hmm_model *h = &set->models[i];
		fuzz_require(h->trans >= 0 && (size_t)h->trans < set->ntrans && set->trans[h->trans].n == h->n,
		             "a model whose transition matrix does not fit");
		for (int k = 0; k < h->n - 2; k++)
			fuzz_require(h->state[k] >= 0 && (size_t)h->state[k] < set->nstates, "a model state beyond the states");
		fuzz_require(hmm_find(set, h->name) >= 0, "a model's own name does not find it");
	}
}

#endif
