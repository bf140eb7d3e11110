/* gltf_load.c - the glTF/VRM reader: the fixture quad's five vowel targets
 * (VRM names in .gltf and .glb, MMD names) become shapes A I U E O with the
 * right differences, the node translation applies, and the material's
 * colour is read. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "render/character_load.h"

static void check(const char *path)
{
	struct character ch;
	character_load(&ch, path);
	static const char *const names[5] = { "A", "I", "U", "E", "O" };
	static const float moved[5][3] = { { 0, 0.5f, 0 }, { 0.5f, 0, 0 }, { -0.5f, 0, 0 }, { 0, -0.5f, 0 }, { 0.3f, 0.3f, 0 } };
	bool ok = ch.neutral.npositions == 4 && ch.neutral.ntriangles == 2 && ch.nmouth == 5
	       && fabsf(ch.neutral.positions[2] - 0.5f) < 1e-6f;
	for (int s = 0; ok && s < 5; s++) {
		int k = character_shape_index(&ch, names[s]);
		ok = k >= 0;
		for (int v = 0; ok && v < 4; v++)
			for (int i = 0; i < 3; i++)
				ok &= fabsf(ch.deltas[k][3 * v + i] - (v == 2 ? moved[s][i] : 0)) < 1e-6f;
	}
	ok &= ch.materials.count >= 1 && fabsf(ch.materials.items[0].kd[0] - 0.9547f) < 0.01f;
	printf("%s glTF %s: 4 vertices, 2 triangles, shapes A I U E O\n", ok ? "ok" : "not ok", path);
	character_free(&ch);
}

int main(void)
{
	check("tests/fixtures/gltf/quad.gltf");
	check("tests/fixtures/gltf/quad.glb");
	check("tests/fixtures/gltf/quad-mmd.gltf");
	return 0;
}
