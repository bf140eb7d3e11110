/* tests/unit/hmmimage.c - compiled model images (asr/hmmimage.h): the
 * segmentation kit's triphone model (tied mixtures: the states share
 * their codebooks' gaussian lists) and monophone model compiled, then
 * read twice in one process: the first image lies where its tables were
 * linked for and is used in place, the second cannot lie there and is
 * relocated; both must hold the parsed set's states, transitions, HMMs and
 * logical names exactly.  Where the system cannot map anything at the
 * link region at all (an address space of 39 bits), the first is
 * relocated too, and that is not a failure. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "asr/acmodel.h"
#include "asr/hmmimage.h"
#include "check.h"
#include "util/mapfile.h"

static bool same_strings(const char *a, const char *b)
{
	return (!a && !b) || (a && b && strcmp(a, b) == 0);
}

/* Every state, transition matrix, HMM and logical name of b as in a. */
static bool same_set(const struct hmm_set *a, const struct hmm_set *b)
{
	if (a->nstates != b->nstates || a->ntrans != b->ntrans || a->nmodels != b->nmodels || a->nlogical != b->nlogical
	    || a->ngauss != b->ngauss)
		return false;
	for (size_t i = 0; i < a->nstates; i++) {
		const struct hmm_state *x = &a->states[i], *y = &b->states[i];
		if (!same_strings(x->name, y->name) || x->codebook != y->codebook || x->ascending != y->ascending
		    || x->ncomp != y->ncomp || memcmp(x->gauss, y->gauss, sizeof(int) * (size_t)x->ncomp)
		    || memcmp(x->logw, y->logw, sizeof(float) * (size_t)x->ncomp))
			return false;
	}
	for (size_t i = 0; i < a->ntrans; i++)
		if (!same_strings(a->trans[i].name, b->trans[i].name) || a->trans[i].n != b->trans[i].n
		    || memcmp(a->trans[i].logp, b->trans[i].logp, sizeof(float) * (size_t)(a->trans[i].n * a->trans[i].n)))
			return false;
	for (size_t i = 0; i < a->nmodels; i++) {
		const struct hmm_model *x = &a->models[i], *y = &b->models[i];
		if (strcmp(x->name, y->name) || x->n != y->n || x->trans != y->trans
		    || memcmp(x->state, y->state, sizeof(int) * (size_t)(x->n - 2)))
			return false;
	}
	for (size_t i = 0; i < a->nlogical; i++)
		if (hmm_find(b, hmm_logical_name(a, i)) != hmm_find(a, hmm_logical_name(a, i)))
			return false;
	return memcmp(a->bmean, b->bmean, sizeof(float) * a->gauss_cap * (size_t)a->dim) == 0;
}

/* Whether the set's tables lie in its image (used in place). */
static bool in_place(const struct hmm_set *s)
{
	const unsigned char *p = (const unsigned char *)s->models, *lo = s->image->data;
	return p >= lo && p < lo + s->image->size;
}

/* Whether a page can be mapped at the link region here (the product falls
 * back to relocating where it cannot). */
static bool link_region_mappable(void)
{
#ifdef MAP_FIXED_NOREPLACE
	void *at = (void *)(uintptr_t)HMMIMAGE_LINK_REGION;
	void *p = mmap(at, 4096, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED_NOREPLACE, -1, 0);
	if (p == MAP_FAILED)
		return false;
	munmap(p, 4096);
	return p == at;
#else
	return false;
#endif
}

static void one_model(const char *model, const char *name)
{
	char out[] = "/tmp/iface-hmmimage-XXXXXX", msg[128];
	int fd = mkstemp(out);
	close(fd);
	struct hmm_set parsed, first, second;
	char *list = acmodel_load_source(&parsed, model, NULL);
	hmmimage_write(&parsed, model, list, out);
	hmmimage_read(&first, out);
	hmmimage_read(&second, out);
	snprintf(msg, sizeof msg, "%s: the first image read is used in place", name);
	if (in_place(&first) || link_region_mappable())
		CHECK(msg, in_place(&first));
	else
		printf("ok %s # skip: nothing can be mapped at the link region here\n", msg);
	snprintf(msg, sizeof msg, "%s: the second, mapped elsewhere, is relocated", name);
	CHECK(msg, !in_place(&second) && second.image->data != first.image->data);
	snprintf(msg, sizeof msg, "%s: in place, the parsed set exactly", name);
	CHECK(msg, same_set(&parsed, &first));
	snprintf(msg, sizeof msg, "%s: relocated, the parsed set exactly", name);
	CHECK(msg, same_set(&parsed, &second));
	hmm_free(&first);
	hmm_free(&second);
	hmm_free(&parsed);
	free(list);
	unlink(out);
}

int main(void)
{
	one_model("acoustic-models/julius-segkit/hmmdefs_ptm_gid.binhmm", "triphone (tied)");
	one_model("acoustic-models/julius-segkit/hmmdefs_monof_mix16_gid.binhmm", "monophone");
	return CHECK_DONE();
}
