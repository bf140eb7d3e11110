/* takecheck.c - is an uploaded recording a take the booth can use
 * (takecheck.h)? */
#include "booth/takecheck.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "audio/wavheader.h"
#include "booth/booth.h"

__attribute__((format(printf, 4, 5))) static void refuse(struct take_verdict *v, int status, const char *code,
                                                         const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(v->message, sizeof v->message, fmt, ap);
	va_end(ap);
	v->status = status;
	v->code = code;
}

void take_check(const unsigned char *body, size_t size, bool truncated, struct take_verdict *v)
{
	*v = (struct take_verdict){ 0 };
	if (truncated || size > (size_t)BOOTH_MAX_BYTES) {
		refuse(v, 413, BOOTH_E_TOO_BIG, "the take is larger than %ld MB", BOOTH_MAX_BYTES / (1024 * 1024));
		return;
	}
	if (size == 0) {
		refuse(v, 400, BOOTH_E_BAD_WAV, "the request has no body: send the take as a WAV file");
		return;
	}
	struct wav_header h;
	char why[200];
	if (!wav_header_parse(body, size, &h, why, sizeof why)) {
		bool riff = size >= 12 && !memcmp(body, "RIFF", 4) && !memcmp(body + 8, "WAVE", 4);
		refuse(v, riff ? 400 : 415, riff ? BOOTH_E_BAD_WAV : BOOTH_E_NOT_WAV, "%s", why);
		return;
	}
	if (h.format != 1 || h.bits != 16) {
		refuse(v, 415, BOOTH_E_NOT_WAV, "the WAV holds %d-bit samples of format %d; send 16-bit PCM", h.bits, h.format);
		return;
	}
	if (h.channels > 2) {
		refuse(v, 415, BOOTH_E_NOT_WAV, "the WAV has %d channels; send mono or stereo", h.channels);
		return;
	}
	if (h.rate < 8000 || h.rate > 192000) {
		refuse(v, 415, BOOTH_E_NOT_WAV, "the WAV's rate is %d Hz; send 8 to 192 kHz", h.rate);
		return;
	}
	if (h.seconds > BOOTH_MAX_SECONDS) {
		refuse(v, 413, BOOTH_E_TOO_LONG, "the take lasts %.1f s, more than %d s", h.seconds, BOOTH_MAX_SECONDS);
		return;
	}
	if (h.seconds < BOOTH_MIN_SECONDS) {
		refuse(v, 422, BOOTH_E_TOO_SHORT, "the take lasts %.2f s, less than %.1f s", h.seconds, BOOTH_MIN_SECONDS);
		return;
	}
	v->seconds = h.seconds;
}
