/* tests/fuzz/cmudict.c - pronouncing dictionaries in CMUdict's format
 * (cmudict_load, cmudict_lookup, cmudict_text: iface-align --lang en
 * --dict FILE): the input is the dictionary, looked up for the words of a
 * fixed English line and for the words it holds itself. */
#include <string.h>

#include "fuzz.h"
#include "text/cmudict.h"
#include "text/pron.h"

static const char *path;

static void lookups(void *unused)
{
	struct cmudict *d = cmudict_load(path);
	static const char *const words[] = { "hello", "world", "don't", "a", "zzz", "(", "", "HELLO(2)" };
	for (size_t i = 0; i < sizeof words / sizeof *words; i++) {
		size_t len;
		const char *p = cmudict_lookup(d, words[i], strlen(words[i]), &len);
		fuzz_require(!p || len < 1 << 20, "a pronunciation of a strange length");
	}
	cmudict_free(d);
}

static void text(void *unused)
{
	struct cmudict *d = cmudict_load(path);
	struct pron p = { 0 };
	cmudict_text(d, &p, "hello world, a", "line", 1);
	for (size_t i = 0; i < p.count; i++)
		fuzz_require(!strcmp(p.units[i].phone, "|") || phone_valid(p.units[i].phone, PHONESET_ARPABET),
		             "a dictionary phone outside ARPAbet was accepted");
	pron_free(&p);
	cmudict_free(d);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_file(data, size, "input.dict");
	fuzz_call(lookups, NULL);
	fuzz_call(text, NULL);
	return 0;
}
