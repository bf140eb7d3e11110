/* tests/fuzz/binhmm.c - Julius binary HMM files (binhmm_read), as
 * iface-align -m FILE.binhmm loads them; see hmmcheck.h for what an
 * accepted model must satisfy. */
#include "asr/binhmm.h"
#include "hmmcheck.h"

static const char *path;

static void read(void *unused)
{
	struct hmm_set set;
	binhmm_read(&set, path);
	hmm_check_model(&set);
	hmm_free(&set);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_file(data, size, "input.binhmm");
	fuzz_call(read, NULL);
	return 0;
}
