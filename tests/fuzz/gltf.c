/* tests/fuzz/gltf.c - glTF 2.0 characters (.gltf JSON, binary .glb, VRM)
 * through gltf_load_character, as iface-render -c model.vrm loads them:
 * the neutral mesh it builds has finite positions and corners that name
 * its vertices; every shape has as many vertices as the neutral. */
#include <math.h>
#include <string.h>

#include "fuzz.h"
#include "render/character.h"
#include "render/gltf.h"
#include "util/die.h"

static const char *path;

static void load(void *unused)
{
	struct character ch;
	memset(&ch, 0, sizeof ch);
	ch.dir = xstrdup(fuzz_dir());
	gltf_load_character(&ch, path);
	const struct obj_mesh *m = &ch.neutral;
	for (size_t i = 0; i < 3 * m->npositions; i++)
		fuzz_require(isfinite(m->positions[i]), "a vertex position that is not finite was accepted");
	for (size_t c = 0; c < 3 * m->ntriangles; c++)
		fuzz_require(m->corners[c].v >= 0 && (size_t)m->corners[c].v < m->npositions, "a corner beyond the vertices");
	for (int s = 0; s < ch.nshapes; s++)
		for (size_t i = 0; i < 3 * m->npositions; i++)
			fuzz_require(isfinite(ch.deltas[s][i]), "a shape whose positions are not finite was accepted");
	character_free(&ch);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_file(data, size, "input.gltf");
	fuzz_call(load, NULL);
	return 0;
}
