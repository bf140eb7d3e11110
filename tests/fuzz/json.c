/* tests/fuzz/json.c - the JSON reader of glTF files (jp_parse), and the
 * lookups the glTF loader makes on what it returns. */
#include <math.h>

#include "fuzz.h"
#include "util/jsonparse.h"

static void walk(const struct jp_value *v)
{
	if (v->type == JP_NUMBER)
		fuzz_require(isfinite(v->number), "a JSON number that is not finite was accepted");
	for (size_t i = 0; i < v->count; i++)
		walk(&v->items[i]);
}

struct input { const uint8_t *data; size_t size; };

static void parse(void *arg)
{
	const struct input *in = arg;
	char err[256];
	struct jp_value *v = jp_parse((const char *)in->data, in->size, err, sizeof err);
	if (!v)
		return;
	walk(v);
	jp_string(jp_get(v, "asset"));
	jp_number(jp_at(jp_get(v, "nodes"), 0), 0);
	jp_free(v);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct input in = { data, size };
	fuzz_call(parse, &in);
	return 0;
}
