/* output.c - build streams in memory, then write them atomically (output.h). */
#include "util/output.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <limits.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/die.h"

void output_open(struct output *out, const char *path)
{
	memset(out, 0, sizeof *out);
	out->path = (path && strcmp(path, "-")) ? xstrdup(path) : NULL;
	out->mem = open_memstream(&out->data, &out->size);
	if (!out->mem)
		die_errno("cannot allocate an output buffer");
}

static void write_all(int fd, const char *data, size_t size, const char *what)
{
	while (size) {
		ssize_t n = write(fd, data, size);
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0)
			die_errno("cannot write %s", what);
		data += n;
		size -= (size_t)n;
	}
}

void write_file_atomic(const char *path, const void *data, size_t size)
{
	if (!path || !strcmp(path, "-")) {
		write_all(STDOUT_FILENO, data, size, "to standard output");
		return;
	}
	/* An existing path that is not a regular file (/dev/null, a named
	 * pipe, a terminal) is written in place: a rename would put a file
	 * where the device was.  A symbolic link keeps pointing where it did:
	 * the file it names is the one replaced. */
	struct stat st;
	if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
		if (S_ISDIR(st.st_mode))
			die_input(path, 0, "cannot write: it is a directory");
		int fd = open(path, O_WRONLY | O_TRUNC);
		if (fd < 0)
			die_input(path, 0, "cannot write: %s", strerror(errno));
		write_all(fd, data, size, path);
		if (close(fd) < 0)
			die_errno("cannot write %s", path);
		return;
	}
	char resolved[PATH_MAX];
	if (realpath(path, resolved))
		path = resolved;
	size_t len = strlen(path) + 32;
	char *tmp = xmalloc(len);
	snprintf(tmp, len, "%s.tmp.%ld", path, (long)getpid());
	int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
	if (fd < 0)
		die_input(path, 0, "cannot write: %s", strerror(errno));
	/* A signal between here and rename must not leave tmp behind. */
	sigset_t block, old;
	sigemptyset(&block);
	sigaddset(&block, SIGINT);
	sigaddset(&block, SIGTERM);
	sigaddset(&block, SIGHUP);
	sigprocmask(SIG_BLOCK, &block, &old);
	const char *p = data;
	size_t left = size;
	while (left) {
		ssize_t n = write(fd, p, left);
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0) {
			int e = errno;
			close(fd);
			unlink(tmp);
			errno = e;
			die_errno("cannot write %s", path);
		}
		p += n;
		left -= (size_t)n;
	}
	if (close(fd) < 0 || rename(tmp, path) < 0) {
		int e = errno;
		unlink(tmp);
		errno = e;
		die_errno("cannot write %s", path);
	}
	sigprocmask(SIG_SETMASK, &old, NULL);
	free(tmp);
}

void output_commit(struct output *out)
{
	if (fflush(out->mem) != 0 || ferror(out->mem))
		die_errno("cannot build the output");
	fclose(out->mem);
	out->mem = NULL;
	write_file_atomic(out->path, out->data, out->size);
	free(out->data);
	free(out->path);
	memset(out, 0, sizeof *out);
}
