/* datadir.c - locating installed data files (see datadir.h). */
#include "util/datadir.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "util/die.h"
#include "util/path.h"

static int exe_dir(char *buf, size_t size)
{
	ssize_t n = readlink("/proc/self/exe", buf, size - 1);
	if (n <= 0)
		return -1;
	buf[n] = '\0';
	char *slash = strrchr(buf, '/');
	if (!slash)
		return -1;
	*slash = '\0';
	return 0;
}

static char *try_root(const char *root, const char *rel)
{
	char *p = path_join(root, rel);
	if (access(p, F_OK) == 0)
		return p;
	free(p);
	return NULL;
}

char *data_path(const char *rel)
{
	const char *env = getenv("IFACE_DATADIR");
	if (env && *env)
		return try_root(env, rel);
	char dir[PATH_MAX], root[PATH_MAX + 32];
	if (exe_dir(dir, sizeof dir) < 0)
		return NULL;
	snprintf(root, sizeof root, "%s/../share/iface", dir);
	char *p = try_root(root, rel);
	/* the source tree: bin/ or build/san/bin/ below the top directory */
	static const char *const up[] = { "/..", "/../../..", NULL };
	for (int i = 0; !p && up[i]; i++) {
		snprintf(root, sizeof root, "%s%s", dir, up[i]);
		p = try_root(root, rel);
	}
	return p;
}

char *data_path_or_die(const char *rel)
{
	char *p = data_path(rel);
	if (!p) {
		const char *env = getenv("IFACE_DATADIR");
		die("cannot find %s in %s (is iFACe installed? set IFACE_DATADIR to its data directory)",
		    rel, env && *env ? env : "the data directories beside the program");
	}
	return p;
}
