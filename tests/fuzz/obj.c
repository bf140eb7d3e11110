/* tests/fuzz/obj.c - Wavefront OBJ meshes (obj_read, and obj_read_vertices
 * as blendshape targets are read): every accepted coordinate is finite and
 * every face corner names an existing vertex. */
#include <math.h>

#include "fuzz.h"
#include "render/obj.h"

static const char *path;

static void check_floats(const float *v, size_t n)
{
	for (size_t i = 0; i < n; i++)
		fuzz_require(isfinite(v[i]), "an OBJ number that is not finite was accepted");
}

static void read(void *faces)
{
	struct obj_mesh m;
	if (faces)
		obj_read(&m, path);
	else
		obj_read_vertices(&m, path);
	check_floats(m.positions, 3 * m.npositions);
	check_floats(m.texcoords, 2 * m.ntexcoords);
	check_floats(m.normals, 3 * m.nnormals);
	for (size_t c = 0; m.corners && c < 3 * m.ntriangles; c++)
		fuzz_require(m.corners[c].v >= 0 && (size_t)m.corners[c].v < m.npositions &&
		             m.corners[c].vt < (int)m.ntexcoords && m.corners[c].vn < (int)m.nnormals,
		             "a face corner beyond the vertices");
	obj_free(&m);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_file(data, size, "input.obj");
	fuzz_call(read, "faces");
	fuzz_call(read, NULL);
	return 0;
}
