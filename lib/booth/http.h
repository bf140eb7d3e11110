/* http.h - the little of HTTP that iface-boothd adds to libmicrohttpd:
 * a request's body gathered up to a limit, answers in JSON (errors as
 * {"error": CODE, "message": "..."}), the files of one folder served by
 * name, and a body streamed from a pipe.
 */
#ifndef IFACE_BOOTH_HTTP_H
#define IFACE_BOOTH_HTTP_H

#include <microhttpd.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

/* What a request carries between the access handler's calls. */
struct http_request {
	unsigned char *body;
	size_t size, cap;
	bool truncated;          /* more than the limit came: the rest was dropped */
	bool answered;           /* a response is queued already */
	double started;          /* when its headers came (wall_seconds) */
};

/* Take the next piece of the body (*upload_size of it), keeping at most
 * limit bytes. */
void http_request_take(struct http_request *r, const char *data, size_t *upload_size, size_t limit);
void http_request_free(struct http_request *r);

/* Queue a JSON error answer and log "METHOD URL: STATUS CODE: message". */
enum MHD_Result http_error(struct MHD_Connection *c, unsigned status, const char *code, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));
/* A JSON answer built by the caller into an open_memstream (closed here). */
struct http_json { FILE *f; char *data; size_t size; };
void http_json_begin(struct http_json *j);
enum MHD_Result http_json_send(struct MHD_Connection *c, struct http_json *j, unsigned status);
/* The file name (one path component: letters, digits, '.', '-', '_', not
 * starting with '.') in dir, with a content type by its extension; 404
 * for anything else. */
enum MHD_Result http_static(struct MHD_Connection *c, const char *dir, const char *name);
/* A query parameter, or NULL. */
const char *http_param(struct MHD_Connection *c, const char *name);
/* The headers every answer has (no sniffing, no caching, the page's own
 * content only). */
void http_common_headers(struct MHD_Response *r);

#endif
