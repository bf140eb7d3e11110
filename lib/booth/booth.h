/* booth.h - what iface-boothd's parts share: the limits of a public booth,
 * the server's settings, and the error codes a page turns into its own
 * words.  The booth (paper §2, §5.1, Fig. 2) is a web page a visitor uses
 * on a touch screen: pick a line, record it, watch the character say it;
 * the animator's tuning page shares the server.  man/iface-boothd.1.
 */
#ifndef IFACE_BOOTH_H
#define IFACE_BOOTH_H

#include <stdbool.h>
#include <stddef.h>

#include "render/render.h"

/* A take longer or larger than this is refused (413): a public booth. */
#define BOOTH_MAX_SECONDS 60
#define BOOTH_MAX_BYTES (10L * 1024 * 1024)
/* Shorter than this is not a line (422 too-short). */
#define BOOTH_MIN_SECONDS 0.5
/* Where the server listens unless told: this machine only. */
#define BOOTH_DEFAULT_LISTEN "127.0.0.1:8080"
/* The character offered first when none is named: iface run's default
 * (scripts/iface's default_character). */
#define BOOTH_DEFAULT_CHARACTER "woman"
/* At most this many lines are offered (the paper's eight). */
#define BOOTH_MAX_LINES 8
#define BOOTH_MAX_CHARACTERS 16

/* Why a request failed, as the page's messages know it (the JSON body of
 * every 4xx/5xx answer is {"error": CODE, "message": "..."}). */
#define BOOTH_E_BAD_REQUEST "bad-request"   /* 400: a missing or bad parameter */
#define BOOTH_E_NOT_WAV     "not-wav"       /* 415: not a 16-bit PCM WAV */
#define BOOTH_E_BAD_WAV     "bad-wav"       /* 400: a WAV that cannot be read */
#define BOOTH_E_TOO_BIG     "too-big"       /* 413: over BOOTH_MAX_BYTES */
#define BOOTH_E_TOO_LONG    "too-long"      /* 413: over BOOTH_MAX_SECONDS */
#define BOOTH_E_TOO_SHORT   "too-short"     /* 422 */
#define BOOTH_E_SILENT      "silent"        /* 422: nothing was heard */
#define BOOTH_E_TOO_NOISY   "too-noisy"     /* 422 */
#define BOOTH_E_BAD_TAKE    "bad-take"      /* 422: the pipeline refused it */
#define BOOTH_E_BUSY        "busy"          /* 503: another take is being rendered */
#define BOOTH_E_NOT_FOUND   "not-found"     /* 404 */
#define BOOTH_E_METHOD      "method"        /* 405 */
#define BOOTH_E_FORBIDDEN   "forbidden"     /* 403 */
#define BOOTH_E_FAILED      "failed"        /* 500 */

struct booth_config {
	char listen_host[64];
	int port;                       /* 0: any free port (the URL is printed) */
	char *lines[BOOTH_MAX_LINES];
	int nlines;
	char *lines_path;
	char *characters[BOOTH_MAX_CHARACTERS];   /* folders, the first the default */
	int ncharacters;
	char *web_dir;                  /* the pages */
	char *out_dir;                  /* keep takes and videos here; NULL: remove them */
	char *work_dir;                 /* the server's own temporary folder */
	struct render_options render;
	int fps, threads;
	bool tuning;                    /* serve the animator's page and its API */
	bool verbose;                   /* log every request, and where a take's time went */
};

#endif
