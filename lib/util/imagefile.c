/* imagefile.c - what the compiled images share (see imagefile.h). */
#include "util/imagefile.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <xxhash.h>

#include "util/die.h"
#include "util/mapfile.h"
#include "util/path.h"

uint64_t image_hash(const void *data, size_t n)
{
	return XXH3_64bits(data, n);
}

_Noreturn void image_bad(const char *path, const char *kind, const char *why)
{
	die_input(path, 0, "corrupt or truncated %s image (%s): run 'make models' or iface-mkmodel again", kind, why);
}

void image_check_numbers(const float *v, size_t n, const char *path, const char *kind, const char *what)
{
	bool nan = false;
	for (size_t i = 0; i < n; i++)
		nan |= isnan(v[i]);
	if (nan) {
		char why[96];
		snprintf(why, sizeof why, "%s not a number", what);
		image_bad(path, kind, why);
	}
}

struct mapfile *image_open(const char *path, const char *kind, const char *magic, uint32_t version, void *header,
                           size_t header_size, size_t hash_at, uintptr_t at)
{
	struct mapfile *m = xmalloc(sizeof *m);
	if (!mapfile_open_at(m, path, at))
		die_input(path, 0, "cannot open the %s image: %s", kind, strerror(errno));
	if (m->size < header_size || memcmp(m->data, magic, 8) != 0)
		image_bad(path, kind, "no image header");
	struct image_prefix pre;   /* the version first: an older image's header is of another size */
	memcpy(&pre, m->data, sizeof pre);
	if (pre.version != version)
		die_input(path, 0, "%s image version %u (this program reads version %u): run 'make models' or iface-mkmodel again",
		          kind, pre.version, version);
	memcpy(header, m->data, header_size);
	uint64_t want, zero = 0;
	memcpy(&want, (char *)header + hash_at, sizeof want);
	memcpy((char *)header + hash_at, &zero, sizeof zero);
	bool ok = image_hash(header, header_size) == want;
	memcpy((char *)header + hash_at, &want, sizeof want);
	if (!ok)
		image_bad(path, kind, "its header does not match its hash");
	if (pre.byte_order != IMAGE_BYTE_ORDER)
		die_input(path, 0, "the %s image was compiled on another kind of machine: compile it here (iface-mkmodel)", kind);
	return m;
}

char *image_source_record(struct image_source *src, const char *path, const char *out)
{
	memset(src, 0, sizeof *src);
	struct mapfile m;
	if (!mapfile_open(&m, path))
		die_input(path, 0, "cannot read: %s", strerror(errno));
	src->size = m.size;
	src->hash = image_hash(m.data, m.size);
	mapfile_close(&m);
	struct stat st;
	if (stat(path, &st) == 0) {
		src->mtime_sec = (int64_t)st.st_mtim.tv_sec;
		src->mtime_nsec = (int64_t)st.st_mtim.tv_nsec;
	}
	char *dir_src = path_dirname(path), *dir_out = path_dirname(out);
	const char *slash = strrchr(path, '/');
	char *name = xstrdup(strcmp(dir_src, dir_out) == 0 ? (slash ? slash + 1 : path) : path);
	free(dir_src);
	free(dir_out);
	return name;
}

int image_source_differs(const struct image_source *src, const char *path, bool thorough)
{
	struct stat st;
	if (stat(path, &st) != 0)
		return -1;
	if (!S_ISREG(st.st_mode) || (uint64_t)st.st_size != src->size)   /* a device or pipe: never a source */
		return 1;
	if (!thorough && (int64_t)st.st_mtim.tv_sec == src->mtime_sec && (int64_t)st.st_mtim.tv_nsec == src->mtime_nsec)
		return 0;
	struct mapfile mf;
	if (!mapfile_open(&mf, path))
		return -1;
	int differs = image_hash(mf.data, mf.size) != src->hash;
	mapfile_close(&mf);
	return differs;
}

char *image_source_path(const char *name, const char *image_path)
{
	if (name[0] == '/')
		return xstrdup(name);
	char *dir = path_dirname(image_path), *full = path_join(dir, name);
	free(dir);
	return full;
}

char *image_path_beside(const char *path, const char *suffix)
{
	const char *slash = strrchr(path, '/'), *dot = strrchr(path, '.');
	size_t stem = dot && (!slash || dot > slash + 1) ? (size_t)(dot - path) : strlen(path);
	size_t n = strlen(suffix);
	char *out = xmalloc(stem + n + 1);
	memcpy(out, path, stem);
	memcpy(out + stem, suffix, n + 1);
	return out;
}

bool image_section_fits(uint64_t off, uint64_t len, size_t size, size_t align, size_t n, size_t elem)
{
	if (off > size || len > size - off || off % align)
		return false;
	return !elem || (n <= SIZE_MAX / elem && len == (uint64_t)n * elem);
}
