/* tests/fuzz/character.c - character.conf, as iface-render -c DIR reads a
 * character folder (character_load: the settings, the shape lists, the
 * files they name, the look).  The folder holds small meshes made here
 * (a tetrahedron as neutral.obj and as every shape of the bundled
 * characters, its MTL) and the input as character.conf.  What is accepted
 * has shapes with the neutral's vertex count and a look within the
 * documented ranges. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "fuzz.h"
#include "render/character_load.h"

static const char tetrahedron[] =
	"mtllib face.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvt 0 0\nusemtl skin\n"
	"f 1/1/1 3/1/1 2/1/1\nf 1/1/1 2/1/1 4/1/1\nf 1/1/1 4/1/1 3/1/1\nf 2/1/1 3/1/1 4/1/1\n";
static const char mtl[] = "newmtl skin\nKd 0.9 0.7 0.6\nd 1\nillum 2\n";
static const char *const meshes[] = { "neutral.obj", "a.obj", "i.obj", "u.obj", "e.obj", "o.obj", "joy.obj",
                                      "anger.obj", "sorrow.obj", "surprise.obj", "blink.obj" };

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	for (size_t i = 0; i < sizeof meshes / sizeof *meshes; i++)
		fuzz_file((const uint8_t *)tetrahedron, sizeof tetrahedron - 1, meshes[i]);
	fuzz_file((const uint8_t *)mtl, sizeof mtl - 1, "face.mtl");
	return 0;
}

static void load(void *unused)
{
	struct character ch;
	character_load(&ch, fuzz_dir());
	for (int s = 0; s < ch.nshapes; s++)
		for (size_t i = 0; i < 3 * ch.neutral.npositions; i++)
			fuzz_require(isfinite(ch.deltas[s][i]), "a shape with a position that is not finite");
	const struct character_look *l = &ch.look;
	fuzz_require(!l->has_camera || (l->fovy >= 1 && l->fovy <= 170), "a field of view out of range");
	fuzz_require(l->outline_width >= 0 && l->outline_width <= 100, "an outline width out of range");
	for (int i = 0; i < 3; i++)
		fuzz_require(isfinite(l->light[i]) && isfinite(l->eye[i]) && isfinite(l->target[i]),
		             "a light or camera that is not finite");
	character_free(&ch);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_file(data, size, "character.conf");
	fuzz_call(load, NULL);
	return 0;
}
