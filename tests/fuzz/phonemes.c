/* tests/fuzz/phonemes.c - phoneme streams and the label files read in
 * their place (phonemes_read: iface-phonemes 1, .lab, Audacity, HTK
 * labels).  What is accepted has times in [0, STREAM_SECONDS_MAX] that do
 * not decrease and names without control characters; written back in our
 * own format it reads again (the same phones), and its JSON export is
 * JSON with finite numbers. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fuzz.h"
#include "streams/fields.h"
#include "streams/phone_formats.h"
#include "streams/phonemes.h"
#include "util/jsonparse.h"


/* no control characters: bytes below 0x20 but a tab (which a provenance
 * line or a word's text may hold: man 5 iface-formats, Limits), and 0x7F */
static void check_name(const char *s)
{
	for (const unsigned char *p = (const unsigned char *)s; *p; p++)
		fuzz_require((*p >= 0x20 || *p == '\t') && *p != 0x7f, "a name with a control character was accepted");
}

static void check_json(const char *text, size_t len)
{
	char err[256];
	struct jp_value *v = jp_parse(text, len, err, sizeof err);
	fuzz_require(v != NULL, "the JSON export is not JSON");
	const struct jp_value *phones = jp_get(v, "phones");
	for (size_t i = 0; phones && i < phones->count; i++) {
		double s = jp_number(jp_get(jp_at(phones, i), "start"), NAN);
		fuzz_require(isfinite(s) && s <= STREAM_SECONDS_MAX, "a JSON export with a bad time");
	}
	jp_free(v);
}

static void read_and_write(void *arg)
{
	struct fuzz_round_trip *rt = arg;
	struct phone_seq seq;
	phonemes_read(&seq, rt->in);
	double prev = 0;
	for (size_t i = 0; i < seq.count; i++) {
		const struct phone *p = &seq.phones[i];
		fuzz_require(isfinite(p->start) && isfinite(p->end) && p->start >= prev - 0.0005 && p->end >= p->start &&
		             p->end <= STREAM_SECONDS_MAX, "phone times out of order or beyond the limit");
		check_name(p->name);
		prev = p->end;
	}
	for (size_t i = 0; i < seq.word_count; i++)
		check_name(seq.words[i].text);
	for (size_t i = 0; i < seq.meta_count; i++)
		check_name(seq.meta[i]);
	rt->count = seq.count;
	FILE *out = fopen(rt->out, "w");
	phonemes_write(out, &seq);
	fclose(out);
	for (int f = PHONE_OUT_NATIVE; f <= PHONE_OUT_HTK; f++) {
		char *text = NULL;
		size_t len = 0;
		FILE *mem = open_memstream(&text, &len);
		phone_format_write(mem, &seq, (enum phone_out_format)f);
		fclose(mem);
		if (f == PHONE_OUT_JSON)
			check_json(text, len);
		free(text);
	}
	phonemes_free(&seq);
}

static void read_again(void *arg)
{
	struct fuzz_round_trip *rt = arg;
	struct phone_seq seq;
	phonemes_read(&seq, rt->out);
	fuzz_require(seq.count == rt->count, "the stream written back reads as other phones");
	phonemes_free(&seq);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_round_trip(data, size, "input.phonemes", "output.phonemes", read_and_write, read_again);
	return 0;
}
