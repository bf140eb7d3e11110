/* imageio.h - still images through OpenImageIO (C++), for C callers:
 * frames out (PNG, TIFF, JPEG 8-bit; OpenEXR half float), textures in
 * (anything OpenImageIO reads, from a file or from memory).
 * Pixels are 8-bit RGBA, rows from the top.  Errors come back as a message
 * in err (never an exit), so that the caller words them.  OpenImageIO
 * lives in a plugin loaded by the first read or write (imageio_plugin.h);
 * imageio_can_write does not load it.
 */
#ifndef IFACE_IMAGEIO_H
#define IFACE_IMAGEIO_H

#include <stdbool.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Whether frames can be written in the format of this file name's
 * extension (png, exr, tif, tiff, jpg, jpeg). */
bool imageio_can_write(const char *path);
/* Write w x h premultiplied RGBA to path in the format that format_name's
 * extension says (path itself may be a temporary name).  alpha: keep the
 * alpha channel (PNG, TIFF: unpremultiplied; EXR: premultiplied, as EXR
 * wants); JPEG never has one.  Returns false with err filled on failure. */
bool imageio_write(const char *path, const char *format_name, int w, int h,
                   const unsigned char *rgba, bool alpha, char *err, size_t errlen);
/* Read an image as RGBA (grey and RGB get alpha 1); malloc'd, or NULL with
 * err filled.  imageio_read_memory reads encoded bytes; name_hint's
 * extension (e.g. "x.png") picks the format. */
unsigned char *imageio_read(const char *path, int *w, int *h, char *err, size_t errlen);
unsigned char *imageio_read_memory(const void *data, size_t size, const char *name_hint,
                                   int *w, int *h, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
