/* tests/fuzz/bigram.c - the mora n-gram files of iface-align --free
 * ("# iface-mora-bigram 1", phone_counts_read: --bigram FILE) and the
 * grammar built from them: no NaN among its log-probabilities. */
#include <math.h>

#include "asr/phonegrammar.h"
#include "fuzz.h"

static const char *path;

static void build(void *unused)
{
	struct phone_counts pc;
	phone_counts_read(&pc, path);
	struct phone_grammar g;
	phone_grammar_build(&g, &pc, path);
	for (int i = 0; i < g.n * g.n; i++)
		fuzz_require(!isnan(g.logp[i]), "a grammar with a NaN log-probability");
	phone_grammar_free(&g);
	phone_counts_free(&pc);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_file(data, size, "input.bigram");
	fuzz_call(build, NULL);
	return 0;
}
