/* takecheck.h - the server's judgement of a recording sent to it, before
 * any of it is decoded: a 16-bit PCM WAV (what the page sends: mono or
 * stereo, at 16 kHz or the device's rate, resampled by the worker), within
 * the booth's limits (booth.h).  Each refusal has its HTTP status, the
 * page's error code and one line saying what is wrong.
 */
#ifndef IFACE_BOOTH_TAKECHECK_H
#define IFACE_BOOTH_TAKECHECK_H

#include <stdbool.h>
#include <stddef.h>

struct take_verdict {
	int status;            /* 0 when the take is fine, else the HTTP status */
	const char *code;      /* booth.h's BOOTH_E_... */
	char message[256];
	double seconds;        /* of a good take */
};

/* Judge size bytes of body (truncated: more than BOOTH_MAX_BYTES came). */
void take_check(const unsigned char *body, size_t size, bool truncated, struct take_verdict *v);

#endif
