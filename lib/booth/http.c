/* http.c - JSON answers, static files and request bodies over
 * libmicrohttpd (http.h). */
#include "booth/http.h"

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/die.h"
#include "util/json.h"

void http_request_take(struct http_request *r, const char *data, size_t *upload_size, size_t limit)
{
	size_t n = *upload_size;
	*upload_size = 0;
	if (r->truncated)
		return;
	if (r->size + n > limit) {
		r->truncated = true;
		free(r->body);
		r->body = NULL;
		r->size = r->cap = 0;
		return;
	}
	if (r->size + n > r->cap) {
		size_t cap = r->cap ? r->cap : 65536;
		while (cap < r->size + n)
			cap *= 2;
		if (cap > limit)
			cap = limit;
		unsigned char *b = realloc(r->body, cap);
		if (!b) {
			r->truncated = true;
			return;
		}
		r->body = b;
		r->cap = cap;
	}
	memcpy(r->body + r->size, data, n);
	r->size += n;
}

void http_request_free(struct http_request *r)
{
	free(r->body);
	memset(r, 0, sizeof *r);
}

void http_common_headers(struct MHD_Response *r)
{
	MHD_add_response_header(r, "X-Content-Type-Options", "nosniff");
	MHD_add_response_header(r, "Cache-Control", "no-store");
	MHD_add_response_header(r, "Content-Security-Policy",
	                        "default-src 'self'; media-src 'self' blob:; img-src 'self' blob: data:");
}

void http_json_begin(struct http_json *j)
{
	memset(j, 0, sizeof *j);
	j->f = open_memstream(&j->data, &j->size);
	if (!j->f)
		die_errno("cannot allocate an answer");
}

enum MHD_Result http_json_send(struct MHD_Connection *c, struct http_json *j, unsigned status)
{
	fputc('\n', j->f);
	if (fclose(j->f) != 0)
		die_errno("cannot allocate an answer");
	struct MHD_Response *r = MHD_create_response_from_buffer(j->size, j->data, MHD_RESPMEM_MUST_FREE);
	if (!r) {
		free(j->data);
		return MHD_NO;
	}
	MHD_add_response_header(r, "Content-Type", "application/json; charset=utf-8");
	http_common_headers(r);
	enum MHD_Result res = MHD_queue_response(c, status, r);
	MHD_destroy_response(r);
	return res;
}

enum MHD_Result http_error(struct MHD_Connection *c, unsigned status, const char *code, const char *fmt, ...)
{
	char msg[600];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	fprintf(stderr, "%s: %u %s: %s\n", progname(), status, code, msg);
	struct http_json j;
	http_json_begin(&j);
	fputs("{\"error\":", j.f);
	json_string(j.f, code);
	fputs(",\"message\":", j.f);
	json_string(j.f, msg);
	fputc('}', j.f);
	return http_json_send(c, &j, status);
}

const char *http_param(struct MHD_Connection *c, const char *name)
{
	return MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, name);
}

static const char *content_type(const char *name)
{
	static const char *const types[][2] = {
		{ ".html", "text/html; charset=utf-8" },
		{ ".css", "text/css; charset=utf-8" },
		{ ".js", "text/javascript; charset=utf-8" },
		{ ".json", "application/json; charset=utf-8" },
		{ ".svg", "image/svg+xml" },
		{ ".png", "image/png" },
		{ ".ico", "image/x-icon" },
		{ ".woff2", "font/woff2" },
		{ ".txt", "text/plain; charset=utf-8" },
	};
	const char *dot = strrchr(name, '.');
	for (size_t i = 0; dot && i < sizeof types / sizeof types[0]; i++)
		if (!strcmp(dot, types[i][0]))
			return types[i][1];
	return NULL;
}

static bool safe_name(const char *name)
{
	if (!*name || *name == '.' || strlen(name) > 128)
		return false;
	for (const char *p = name; *p; p++)
		if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
		      *p == '.' || *p == '-' || *p == '_'))
			return false;
	return true;
}

enum MHD_Result http_static(struct MHD_Connection *c, const char *dir, const char *name)
{
	const char *type = safe_name(name) ? content_type(name) : NULL;
	if (!type)
		return http_error(c, 404, "not-found", "no such page: %s", name);
	char path[4096];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	int fd = open(path, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
	struct stat st;
	if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
		if (fd >= 0)
			close(fd);
		return http_error(c, 404, "not-found", "no such page: %s", name);
	}
	struct MHD_Response *r = MHD_create_response_from_fd((size_t)st.st_size, fd);
	if (!r) {
		close(fd);
		return MHD_NO;
	}
	MHD_add_response_header(r, "Content-Type", type);
	http_common_headers(r);
	enum MHD_Result res = MHD_queue_response(c, 200, r);
	MHD_destroy_response(r);
	return res;
}
