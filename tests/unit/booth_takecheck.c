/* tests/unit/booth_takecheck.c - what iface-boothd makes of an uploaded
 * take before any of it is decoded (takecheck.h over wavheader.h): WAVs
 * built byte by byte, good (mono and stereo PCM, a recorder's streamed
 * header, WAVE_FORMAT_EXTENSIBLE, chunks before the data) and bad (each
 * limit and each malformation), with their status and error code. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "audio/wavheader.h"
#include "booth/booth.h"
#include "booth/takecheck.h"
#include "check.h"

static unsigned char buf[4 << 20];

static size_t put32(unsigned char *p, uint32_t v) { p[0] = v; p[1] = v >> 8; p[2] = v >> 16; p[3] = v >> 24; return 4; }
static size_t put16(unsigned char *p, unsigned v) { p[0] = v; p[1] = v >> 8; return 2; }

/* a WAV of seconds of silence; data_len_override 0: the true length */
static size_t wav(int format, int channels, int rate, int bits, double seconds, uint32_t data_len, bool extensible,
                  bool extra_chunk)
{
	size_t frames = (size_t)(seconds * rate), bytes = frames * (size_t)channels * (size_t)(bits / 8);
	unsigned char *p = buf;
	memcpy(p, "RIFF", 4), p += 4;
	p += put32(p, 0);   /* fixed below */
	memcpy(p, "WAVE", 4), p += 4;
	if (extra_chunk) {
		memcpy(p, "LIST", 4), p += 4;
		p += put32(p, 5);
		memcpy(p, "INFO!", 5), p += 6;   /* odd: padded */
	}
	memcpy(p, "fmt ", 4), p += 4;
	p += put32(p, extensible ? 40 : 16);
	p += put16(p, extensible ? 0xFFFE : (unsigned)format);
	p += put16(p, (unsigned)channels);
	p += put32(p, (uint32_t)rate);
	p += put32(p, (uint32_t)(rate * channels * bits / 8));
	p += put16(p, (unsigned)(channels * bits / 8));
	p += put16(p, (unsigned)bits);
	if (extensible) {
		p += put16(p, 22);
		p += put16(p, (unsigned)bits);
		p += put32(p, 4);
		p += put16(p, (unsigned)format);   /* the GUID's first two bytes */
		memset(p, 0, 14), p += 14;
	}
	memcpy(p, "data", 4), p += 4;
	p += put32(p, data_len ? data_len : (uint32_t)bytes);
	memset(p, 0, bytes), p += bytes;
	put32(buf + 4, (uint32_t)(p - buf - 8));
	return (size_t)(p - buf);
}

static bool verdict(size_t n, int status, const char *code)
{
	struct take_verdict v;
	take_check(buf, n, false, &v);
	return v.status == status && (code ? !strcmp(v.code, code) : !v.code) && (!status || v.message[0]);
}

int main(void)
{
	struct wav_header h;
	char why[256];
	size_t n = wav(1, 1, 16000, 16, 3.0, 0, false, false);
	CHECK("mono 16 kHz parses", wav_header_parse(buf, n, &h, why, sizeof why) && h.format == 1 && h.channels == 1 &&
	      h.rate == 16000 && h.bits == 16 && h.data_offset == 44 && h.data_size == 96000 && h.seconds == 3.0);
	CHECK("a good take", verdict(n, 0, NULL));
	n = wav(1, 2, 48000, 16, 2.0, 0, true, true);
	CHECK("stereo 48 kHz, extensible, a LIST chunk first", wav_header_parse(buf, n, &h, why, sizeof why) &&
	      h.format == 1 && h.channels == 2 && h.seconds == 2.0 && verdict(n, 0, NULL));
	n = wav(1, 1, 16000, 16, 2.0, 0xFFFFFFFFu, false, false);
	CHECK("a streamed header: to the end", wav_header_parse(buf, n, &h, why, sizeof why) && h.seconds == 2.0);
	n = wav(1, 1, 16000, 16, 2.0, 0, false, false);
	CHECK("an odd byte at the end is not a sample", wav_header_parse(buf, n + 1, &h, why, sizeof why) && h.seconds == 2.0);

	CHECK("no body: 400 bad-wav", verdict(0, 400, BOOTH_E_BAD_WAV));
	memcpy(buf, "hello, world", 12);
	CHECK("text: 415 not-wav", verdict(12, 415, BOOTH_E_NOT_WAV));
	n = wav(1, 1, 16000, 16, 2.0, 0, false, false);
	CHECK("cut in the fmt chunk: 400 bad-wav", verdict(30, 400, BOOTH_E_BAD_WAV));
	CHECK("no data chunk: 400 bad-wav", verdict(36, 400, BOOTH_E_BAD_WAV));
	n = wav(3, 1, 16000, 32, 2.0, 0, false, false);
	CHECK("float: 415 not-wav", verdict(n, 415, BOOTH_E_NOT_WAV));
	n = wav(3, 1, 16000, 32, 2.0, 0, true, false);
	CHECK("extensible float: 415 not-wav", verdict(n, 415, BOOTH_E_NOT_WAV));
	n = wav(1, 1, 16000, 8, 2.0, 0, false, false);
	CHECK("8-bit: 415 not-wav", verdict(n, 415, BOOTH_E_NOT_WAV));
	n = wav(1, 3, 16000, 16, 2.0, 0, false, false);
	CHECK("3 channels: 415 not-wav", verdict(n, 415, BOOTH_E_NOT_WAV));
	n = wav(1, 1, 4000, 16, 2.0, 0, false, false);
	CHECK("4 kHz: 415 not-wav", verdict(n, 415, BOOTH_E_NOT_WAV));
	n = wav(1, 1, 16000, 16, BOOTH_MAX_SECONDS + 0.5, 0, false, false);
	CHECK("over a minute: 413 too-long", verdict(n, 413, BOOTH_E_TOO_LONG));
	n = wav(1, 1, 16000, 16, BOOTH_MIN_SECONDS - 0.1, 0, false, false);
	CHECK("too short: 422 too-short", verdict(n, 422, BOOTH_E_TOO_SHORT));
	struct take_verdict v;
	take_check(buf, 100, true, &v);
	CHECK("more than the limit came: 413 too-big", v.status == 413 && !strcmp(v.code, BOOTH_E_TOO_BIG));
	n = wav(1, 1, 16000, 16, 2.0, 0, false, false);
	put16(buf + 22, 0);   /* no channels */
	CHECK("0 channels: 400 bad-wav", verdict(n, 400, BOOTH_E_BAD_WAV));
	return CHECK_DONE() || check_failures != 0;
}
