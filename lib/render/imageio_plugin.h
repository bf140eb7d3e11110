/* imageio_plugin.h - what the image plugin (plugins/imageio-oiio.cpp, built
 * as iface-imageio.so) hands to lib/imageio.c, which dlopen()s it the
 * first time an image is read or written: OpenImageIO and the ~270 shared
 * libraries it pulls in are loaded only by the runs that need images, not
 * by every program start (a Y4M or .mp4 render, --help).
 * The functions are those of imageio.h.
 */
#ifndef IFACE_IMAGEIO_PLUGIN_H
#define IFACE_IMAGEIO_PLUGIN_H

#include <stdbool.h>
#include <stddef.h>

#define IMAGEIO_PLUGIN_FILE "iface-imageio.so"
#define IMAGEIO_PLUGIN_SYMBOL "iface_imageio_plugin"
#define IMAGEIO_PLUGIN_VERSION 1

struct imageio_plugin {
	int version;    /* IMAGEIO_PLUGIN_VERSION */
	bool (*write)(const char *path, const char *format_name, int w, int h, const unsigned char *rgba,
	              bool alpha, char *err, size_t errlen);
	unsigned char *(*read)(const char *path, int *w, int *h, char *err, size_t errlen);
	unsigned char *(*read_memory)(const void *data, size_t size, const char *name_hint, int *w, int *h,
	                              char *err, size_t errlen);
};

#endif
