/* path.c - file names (see path.h). */
#include "util/path.h"

#include <stdio.h>
#include <string.h>

#include "util/die.h"

char *path_join(const char *dir, const char *file)
{
	if (file[0] == '/')
		return xstrdup(file);
	size_t n = strlen(dir) + strlen(file) + 2;
	char *p = xmalloc(n);
	snprintf(p, n, "%s/%s", dir, file);
	return p;
}

char *path_dirname(const char *path)
{
	const char *slash = strrchr(path, '/');
	if (!slash)
		return xstrdup(".");
	if (slash == path)
		return xstrdup("/");
	size_t n = (size_t)(slash - path);
	char *d = xmalloc(n + 1);
	memcpy(d, path, n);
	d[n] = '\0';
	return d;
}
