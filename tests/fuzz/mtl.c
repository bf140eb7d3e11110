/* tests/fuzz/mtl.c - Wavefront MTL materials (mtl_read): colours and
 * opacity of what is accepted lie in [0, 1], texture paths are strings. */
#include <string.h>

#include "fuzz.h"
#include "render/material.h"

static const char *path;

static void read(void *unused)
{
	struct material_set set = { 0 };
	mtl_read(&set, path);
	for (size_t i = 0; i < set.count; i++) {
		const struct material *m = &set.items[i];
		for (int c = 0; c < 3; c++)
			fuzz_require(m->kd[c] >= 0 && m->kd[c] <= 1, "a Kd outside [0, 1] was accepted");
		fuzz_require(m->d >= 0 && m->d <= 1, "an opacity outside [0, 1] was accepted");
		fuzz_require(!m->texture || strlen(m->texture) < 1 << 20, "a texture path");
	}
	material_set_free(&set);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_file(data, size, "input.mtl");
	fuzz_call(read, NULL);
	return 0;
}
