/* imageio.c - still images through the OpenImageIO plugin, loaded on first
 * use (see imageio.h, imageio_plugin.h).  The plugin is looked for in
 * $IFACE_IMAGEIO (a file), then beside the program: ../lib/iface/ (an
 * installed tree), ../build/release/ (bin/ in the source tree) and ../
 * (build/san/bin/, build/.../tests/).
 */
#include "render/imageio.h"

#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "render/imageio_plugin.h"

static const struct imageio_plugin *plugin;
static char load_error[PATH_MAX + 256];
static pthread_once_t load_once = PTHREAD_ONCE_INIT;

static void *open_plugin(const char *path)
{
	void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
	if (!h) {
		const char *e = dlerror();
		snprintf(load_error, sizeof load_error, "cannot load the image plugin: %s", e ? e : path);
	}
	return h;
}

static void load(void)
{
	snprintf(load_error, sizeof load_error, "cannot find the image plugin %s beside the program "
	         "(build it with make, or set IFACE_IMAGEIO)", IMAGEIO_PLUGIN_FILE);
	void *h = NULL;
	const char *env = getenv("IFACE_IMAGEIO");
	if (env && *env)
		h = open_plugin(env);
	else {
		char exe[PATH_MAX];
		ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
		char *slash = n > 0 ? (exe[n] = '\0', strrchr(exe, '/')) : NULL;
		if (slash)
			*slash = '\0';
		static const char *const where[] = { "../lib/iface", "../build/release", "..", NULL };
		for (int i = 0; slash && !h && where[i]; i++) {
			char path[PATH_MAX + 64];
			snprintf(path, sizeof path, "%s/%s/%s", exe, where[i], IMAGEIO_PLUGIN_FILE);
			if (access(path, F_OK) == 0)
				h = open_plugin(path);
		}
	}
	if (!h)
		return;
	const struct imageio_plugin *p = dlsym(h, IMAGEIO_PLUGIN_SYMBOL);
	if (!p || p->version != IMAGEIO_PLUGIN_VERSION) {
		snprintf(load_error, sizeof load_error, "the image plugin is not version %d of %s",
		         IMAGEIO_PLUGIN_VERSION, IMAGEIO_PLUGIN_FILE);
		return;
	}
	plugin = p;
}

/* The plugin, or NULL with err filled. */
static const struct imageio_plugin *get(char *err, size_t errlen)
{
	pthread_once(&load_once, load);
	if (!plugin && errlen)
		snprintf(err, errlen, "%s", load_error);
	return plugin;
}

bool imageio_can_write(const char *path)
{
	const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
	if (!dot || (slash && dot < slash))
		return false;
	static const char *const ext[] = { "png", "exr", "tif", "tiff", "jpg", "jpeg", NULL };
	for (int i = 0; ext[i]; i++)
		if (!strcasecmp(dot + 1, ext[i]))
			return true;
	return false;
}

bool imageio_write(const char *path, const char *format_name, int w, int h,
                   const unsigned char *rgba, bool alpha, char *err, size_t errlen)
{
	const struct imageio_plugin *p = get(err, errlen);
	return p && p->write(path, format_name, w, h, rgba, alpha, err, errlen);
}

unsigned char *imageio_read(const char *path, int *w, int *h, char *err, size_t errlen)
{
	const struct imageio_plugin *p = get(err, errlen);
	return p ? p->read(path, w, h, err, errlen) : NULL;
}

unsigned char *imageio_read_memory(const void *data, size_t size, const char *name_hint,
                                   int *w, int *h, char *err, size_t errlen)
{
	const struct imageio_plugin *p = get(err, errlen);
	return p ? p->read_memory(data, size, name_hint, w, h, err, errlen) : NULL;
}
