/* mapfile.c - whole files mapped or read (see mapfile.h). */
#include "util/mapfile.h"

#include <errno.h>
#include <stdio.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/die.h"

static bool open_file(struct mapfile *m, const char *path, int map_flags, uintptr_t at)
{
	memset(m, 0, sizeof *m);
	int fd = open(path, O_RDONLY);
	if (fd < 0)
		return false;
	struct stat st;
	if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
		void *p = MAP_FAILED;
#ifdef MAP_FIXED_NOREPLACE
		if (at)   /* fails when something lies there (an older kernel takes it as a hint) */
			p = mmap((void *)at, (size_t)st.st_size, PROT_READ, MAP_PRIVATE | MAP_FIXED_NOREPLACE | map_flags, fd, 0);
#endif
		if (p == MAP_FAILED)
			p = mmap(NULL, (size_t)st.st_size, PROT_READ, MAP_PRIVATE | map_flags, fd, 0);
		if (p != MAP_FAILED) {
			close(fd);
			m->data = p;
			m->size = (size_t)st.st_size;
			m->mapped = true;
			return true;
		}
	}
	size_t cap = 1 << 16, n = 0;
	unsigned char *d = xmalloc(cap);
	ssize_t got;
	while ((got = read(fd, d + n, cap - n)) > 0 || (got < 0 && errno == EINTR)) {
		if (got < 0)
			continue;
		n += (size_t)got;
		if (n == cap)
			d = xrealloc(d, cap *= 2);
	}
	int err = errno;
	close(fd);
	if (got < 0) {
		free(d);
		errno = err;
		return false;
	}
	m->data = d;
	m->size = n;
	return true;
}

bool mapfile_open(struct mapfile *m, const char *path) { return open_file(m, path, MAP_POPULATE, 0); }

bool mapfile_open_at(struct mapfile *m, const char *path, uintptr_t at) { return open_file(m, path, MAP_POPULATE, at); }

bool mapfile_open_sparse(struct mapfile *m, const char *path) { return open_file(m, path, 0, 0); }

void mapfile_close(struct mapfile *m)
{
	if (m->mapped)
		munmap((void *)m->data, m->size);
	else
		free((void *)m->data);
	memset(m, 0, sizeof *m);
}

bool file_read_head(const char *path, void *buf, size_t n)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return false;
	size_t got = fread(buf, 1, n, f);
	fclose(f);
	return got == n;
}

bool file_has_magic(const char *path, const char *magic, size_t n)
{
	char head[64];
	return n <= sizeof head && file_read_head(path, head, n) && memcmp(head, magic, n) == 0;
}
