/* output.c - build streams in memory (or in a spool file), then write them
 * atomically (output.h). */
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

/* What an output holds: a buffer, or a spool file's bytes from its start. */
struct payload { const char *data; size_t size; int fd; };

/* The payload into fd; 0, or -1 with errno set. */
static int emit(int fd, const struct payload *pl)
{
	const char *data = pl->data;
	size_t size = pl->size;
	char buf[1 << 16];
	for (off_t at = 0;;) {
		if (pl->fd >= 0) {
			ssize_t got = pread(pl->fd, buf, sizeof buf, at);
			if (got < 0 && errno == EINTR)
				continue;
			if (got < 0)
				return -1;
			if (got == 0)
				return 0;
			at += got;
			data = buf;
			size = (size_t)got;
		}
		while (size) {
			ssize_t n = write(fd, data, size);
			if (n < 0 && errno == EINTR)
				continue;
			if (n < 0)
				return -1;
			data += n;
			size -= (size_t)n;
		}
		if (pl->fd < 0)
			return 0;
	}
}

static void write_atomic(const char *path, const struct payload *pl)
{
	if (!path || !strcmp(path, "-")) {
		if (emit(STDOUT_FILENO, pl) < 0)
			die_errno("cannot write to standard output");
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
		if (emit(fd, pl) < 0 || close(fd) < 0)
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
	if (emit(fd, pl) < 0) {
		int e = errno;
		close(fd);
		unlink(tmp);
		errno = e;
		die_errno("cannot write %s", path);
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

void write_file_atomic(const char *path, const void *data, size_t size)
{
	write_atomic(path, &(struct payload){ data, size, -1 });
}

int spool_open(void)
{
	const char *dir = getenv("TMPDIR");
	if (!dir || !*dir)
		dir = "/tmp";
	int fd = open(dir, O_TMPFILE | O_RDWR, 0600);
	if (fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
		/* a file system without O_TMPFILE: a named file, unlinked at once */
		size_t len = strlen(dir) + 32;
		char *name = xmalloc(len);
		snprintf(name, len, "%s/iface-spool.XXXXXX", dir);
		fd = mkstemp(name);
		if (fd >= 0)
			unlink(name);
		free(name);
	}
	if (fd < 0)
		die_errno("cannot make a temporary file in %s", dir);
	return fd;
}

void write_spool_atomic(const char *path, int fd)
{
	write_atomic(path, &(struct payload){ NULL, 0, fd });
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
