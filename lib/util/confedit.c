/* confedit.c - setting keys of a configuration file atomically, after a
 * backup (confedit.h). */
#include "util/confedit.h"
#include "util/reason.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The whole file, NUL-terminated, or NULL with errno set. */
static char *slurp(const char *path, size_t *size)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	char *buf = NULL;
	size_t len = 0;
	FILE *mem = open_memstream(&buf, &len);
	char chunk[4096];
	size_t n;
	while (mem && (n = fread(chunk, 1, sizeof chunk, f)) > 0)
		fwrite(chunk, 1, n, mem);
	int err = ferror(f) ? errno : 0;
	fclose(f);
	if (!mem || fclose(mem) != 0 || err) {
		free(buf);
		errno = err ? err : ENOMEM;
		return NULL;
	}
	*size = len;
	return buf;
}

/* data to path through path.tmp.PID, fsync'd, then renamed. */
static bool replace_file(const char *path, const char *data, size_t size, char *why, size_t why_size)
{
	char tmp[4096];
	snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
	int fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
	if (fd < 0)
		return reason(why, why_size, "cannot write %s: %s", tmp, strerror(errno));
	for (size_t done = 0; done < size;) {
		ssize_t w = write(fd, data + done, size - done);
		if (w < 0 && errno == EINTR)
			continue;
		if (w < 0) {
			int e = errno;
			close(fd);
			unlink(tmp);
			return reason(why, why_size, "cannot write %s: %s", tmp, strerror(e));
		}
		done += (size_t)w;
	}
	if (fsync(fd) != 0 || close(fd) != 0 || rename(tmp, path) != 0) {
		int e = errno;
		unlink(tmp);
		return reason(why, why_size, "cannot write %s: %s", path, strerror(e));
	}
	return true;
}

/* The key of a setting line (after blanks; "" for blank and comment lines). */
static size_t line_key(const char *line, size_t len, const char **key)
{
	size_t i = 0;
	while (i < len && (line[i] == ' ' || line[i] == '\t'))
		i++;
	*key = line + i;
	if (i == len || line[i] == '#')
		return 0;
	size_t k = i;
	while (k < len && line[k] != ' ' && line[k] != '\t' && line[k] != '\r')
		k++;
	return k - i;
}

bool conf_update(const char *path, const char *backup, const char *const *keys, const char *const *values,
                 size_t n, char *why, size_t why_size)
{
	size_t size;
	char *old = slurp(path, &size);
	if (!old)
		return reason(why, why_size, "cannot read %s: %s", path, strerror(errno));
	for (size_t i = 0; i < n; i++)
		if (!*keys[i] || strpbrk(keys[i], " \t\r\n#") || strpbrk(values[i], "\r\n")) {
			free(old);
			return reason(why, why_size, "cannot set '%s': a key is one word, a value one line", keys[i]);
		}
	char *out = NULL;
	size_t out_len = 0;
	FILE *mem = open_memstream(&out, &out_len);
	if (!mem) {
		free(old);
		return reason(why, why_size, "out of memory");
	}
	bool *done = calloc(n ? n : 1, sizeof *done);
	for (size_t pos = 0; pos < size;) {
		const char *line = old + pos;
		const char *nl = memchr(line, '\n', size - pos);
		size_t len = nl ? (size_t)(nl - line) : size - pos;
		pos += len + (nl != NULL);
		const char *key;
		size_t klen = line_key(line, len, &key);
		size_t which = n;
		for (size_t i = 0; klen && i < n; i++)
			if (!done[i] && strlen(keys[i]) == klen && !memcmp(key, keys[i], klen))
				which = i;
		if (which < n) {
			fprintf(mem, "%s %s\n", keys[which], values[which]);
			done[which] = true;
		} else
			fprintf(mem, "%.*s\n", (int)len, line);
	}
	for (size_t i = 0; i < n; i++)
		if (!done[i])
			fprintf(mem, "%s %s\n", keys[i], values[i]);
	free(done);
	bool ok = fclose(mem) == 0;
	if (!ok)
		reason(why, why_size, "out of memory");
	if (ok && backup)
		ok = replace_file(backup, old, size, why, why_size);
	if (ok)
		ok = replace_file(path, out, out_len, why, why_size);
	free(old);
	free(out);
	return ok;
}
