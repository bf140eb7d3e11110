// imageio-oiio.cpp - the image plugin: OpenImageIO behind the C interface
// of imageio.h, built as a shared object of its own (iface-imageio.so) that
// lib/imageio.c loads only when a run reads or writes an image (see
// imageio_plugin.h).
#include "render/imageio_plugin.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

using namespace OIIO;

static std::string extension(const char *path)
{
	const char *dot = std::strrchr(path, '.');
	const char *slash = std::strrchr(path, '/');
	if (!dot || (slash && dot < slash))
		return "";
	std::string e(dot + 1);
	for (auto &c : e)
		c = (char)std::tolower((unsigned char)c);
	return e;
}

static void set_err(char *err, size_t len, const std::string &msg)
{
	if (len) {
		std::snprintf(err, len, "%s", msg.c_str());
		for (char *p = err; *p; p++)
			if (*p == '\n')
				*p = ' ';
	}
}

/* bytes to path, every write and the close checked: OpenImageIO's own
 * file output does not report a full disk (its close says yes over empty
 * PNGs), so the image is encoded into memory and written here */
static bool write_file(const char *path, const std::vector<unsigned char> &bytes, char *err, size_t errlen)
{
	int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
	if (fd < 0) {
		set_err(err, errlen, std::strerror(errno));
		return false;
	}
	const unsigned char *p = bytes.data();
	size_t left = bytes.size();
	while (left) {
		ssize_t n = write(fd, p, left);
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0) {
			set_err(err, errlen, n < 0 ? std::strerror(errno) : "a write wrote nothing");
			close(fd);
			return false;
		}
		p += n;
		left -= (size_t)n;
	}
	if (close(fd) != 0) {
		set_err(err, errlen, std::strerror(errno));
		return false;
	}
	return true;
}

static bool write_image(const char *path, const char *format_name, int w, int h,
                   const unsigned char *rgba, bool alpha, char *err, size_t errlen)
{
	std::string e = extension(format_name);
	bool exr = e == "exr";
	if (e == "jpg" || e == "jpeg")
		alpha = false;
	int nc = alpha ? 4 : 3;
	auto out = ImageOutput::create(e);
	if (!out) {
		set_err(err, errlen, "cannot write ." + e + " images: " + OIIO::geterror());
		return false;
	}
	ImageSpec spec(w, h, nc, exr ? TypeDesc::HALF : TypeDesc::UINT8);
	if (alpha)
		spec.alpha_channel = 3;
	if (e == "png")
		spec.attribute("png:compressionLevel", 3);
	if (e == "jpg" || e == "jpeg")
		spec.attribute("CompressionQuality", 92);
	if (exr)
		spec.attribute("compression", "zip");
	if (!alpha && !exr)
		spec.attribute("oiio:UnassociatedAlpha", 0);
	if (alpha && !exr)
		spec.attribute("oiio:UnassociatedAlpha", 1);
	size_t n = (size_t)w * h;
	bool ok;
	std::vector<unsigned char> encoded;
	Filesystem::IOVecOutput memory(encoded);
	if (!out->supports("ioproxy") || !out->set_ioproxy(&memory)) {
		set_err(err, errlen, "OpenImageIO cannot write ." + e + " images to memory");
		return false;
	}
	if (!out->open(path, spec)) {
		set_err(err, errlen, out->geterror());
		return false;
	}
	if (exr) {
		std::vector<float> px(n * nc);
		for (size_t i = 0; i < n; i++)
			for (int c = 0; c < nc; c++)
				px[i * nc + c] = rgba[4 * i + c] / 255.0f;
		ok = out->write_image(TypeDesc::FLOAT, px.data());
	} else {
		std::vector<unsigned char> px(n * nc);
		for (size_t i = 0; i < n; i++) {
			const unsigned char *p = rgba + 4 * i;
			unsigned a = p[3];
			for (int c = 0; c < 3; c++) {
				unsigned v = p[c];
				/* premultiplied in, straight colour out */
				if (alpha && a && a < 255)
					v = (v * 255 + a / 2) / a;
				px[i * nc + c] = (unsigned char)(v > 255 ? 255 : v);
			}
			if (alpha)
				px[i * nc + 3] = p[3];
		}
		ok = out->write_image(TypeDesc::UINT8, px.data());
	}
	if (!ok) {
		set_err(err, errlen, out->geterror());
		out->close();
		return false;
	}
	if (!out->close()) {
		set_err(err, errlen, out->geterror());
		return false;
	}
	return write_file(path, encoded, err, errlen);
}

static unsigned char *read_from(std::unique_ptr<ImageInput> in, int *w, int *h, char *err, size_t errlen)
{
	const ImageSpec &spec = in->spec();
	int nc = spec.nchannels;
	if (spec.width <= 0 || spec.height <= 0 || nc <= 0) {
		set_err(err, errlen, "an empty image");
		return nullptr;
	}
	std::vector<unsigned char> px((size_t)spec.width * spec.height * nc);
	if (!in->read_image(0, 0, 0, nc, TypeDesc::UINT8, px.data())) {
		set_err(err, errlen, in->geterror());
		return nullptr;
	}
	size_t n = (size_t)spec.width * spec.height;
	unsigned char *out = (unsigned char *)std::malloc(4 * n);
	if (!out) {
		set_err(err, errlen, "out of memory");
		return nullptr;
	}
	for (size_t i = 0; i < n; i++) {
		const unsigned char *p = &px[i * nc];
		unsigned char *q = out + 4 * i;
		if (nc >= 3) {
			q[0] = p[0]; q[1] = p[1]; q[2] = p[2];
			q[3] = nc >= 4 ? p[3] : 255;
		} else {
			q[0] = q[1] = q[2] = p[0];
			q[3] = nc == 2 ? p[1] : 255;
		}
	}
	*w = spec.width;
	*h = spec.height;
	in->close();
	return out;
}

static unsigned char *read_file(const char *path, int *w, int *h, char *err, size_t errlen)
{
	auto in = ImageInput::open(path);
	if (!in) {
		set_err(err, errlen, OIIO::geterror());
		return nullptr;
	}
	return read_from(std::move(in), w, h, err, errlen);
}

static unsigned char *read_memory(const void *data, size_t size, const char *name_hint,
                                   int *w, int *h, char *err, size_t errlen)
{
	Filesystem::IOMemReader proxy(data, size);
	auto in = ImageInput::open(name_hint, nullptr, &proxy);
	if (!in) {
		set_err(err, errlen, OIIO::geterror());
		return nullptr;
	}
	return read_from(std::move(in), w, h, err, errlen);
}

extern "C" {
extern const struct imageio_plugin iface_imageio_plugin;
const struct imageio_plugin iface_imageio_plugin = {
	IMAGEIO_PLUGIN_VERSION, write_image, read_file, read_memory,
};
}
