/* tests/fuzz/htkmmf.c - HTK master macro files in text form
 * (htkmmf_read), as iface-align -m FILE.mmf loads them; see hmmcheck.h
 * for what an accepted model must satisfy. */
#include "asr/htkmmf.h"
#include "hmmcheck.h"

static const char *path;

static void read(void *unused)
{
	struct hmm_set set;
	htkmmf_read(&set, path);
	hmm_check_model(&set);
	hmm_free(&set);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_file(data, size, "input.mmf");
	fuzz_call(read, NULL);
	return 0;
}
