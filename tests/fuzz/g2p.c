/* tests/fuzz/g2p.c - transcripts, as iface-g2p and iface-align read them
 * (a text file line by line): Japanese through g2p_text (MeCab for kanji,
 * our kana rules), phone strings through g2p_phones (Julius) and
 * g2p_phones_in (ARPAbet), Japanese phones mapped to English
 * (phonemap_ja_to_en), and English through cmudict_text with the CMU
 * dictionary of pocketsphinx-en-us when it is installed.  Every unit that
 * comes out is a phone of its set or a pause. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz.h"
#include "text/cmudict.h"
#include "text/g2p.h"
#include "text/phonemap.h"
#include "util/die.h"
#include "util/textin.h"

enum mode { JAPANESE, PHONES, ARPABET_PHONES, ENGLISH, TO_ENGLISH, NMODES };

static const char *path;
static struct cmudict *dict;

static void check(const struct pron *p, enum phone_set set)
{
	for (size_t i = 0; i < p->count; i++)
		fuzz_require(!strcmp(p->units[i].phone, "|") || phone_valid(p->units[i].phone, set),
		             "a unit out of the phone set");
}

static void convert(void *arg)
{
	enum mode mode = (enum mode)(intptr_t)arg;
	struct textin in;
	textin_open(&in, path);
	const char *s;
	while ((s = textin_next(&in))) {
		struct pron p = { 0 }, en = { 0 };
		switch (mode) {
		case JAPANESE: g2p_text(&p, s, in.name, in.line); break;
		case PHONES: g2p_phones(&p, s, in.name); break;
		case ARPABET_PHONES: g2p_phones_in(&p, s, in.name, PHONESET_ARPABET); break;
		case ENGLISH: cmudict_text(dict, &p, s, in.name, in.line); break;
		case TO_ENGLISH:
			g2p_phones(&p, s, in.name);
			size_t *origin = NULL;
			phonemap_ja_to_en(&p, &en, &origin);
			for (size_t i = 0; i < en.count; i++)
				fuzz_require(origin[i] < p.count, "an English phone stands for no Japanese one");
			free(origin);
			check(&en, PHONESET_ARPABET);
			break;
		default: break;
		}
		check(&p, mode == ARPABET_PHONES || mode == ENGLISH ? PHONESET_ARPABET : PHONESET_JULIUS);
		pron_free(&p);
		pron_free(&en);
	}
	textin_close(&in);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	if (access(CMUDICT_DEFAULT, R_OK) == 0)
		dict = cmudict_load(CMUDICT_DEFAULT);
	return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	path = fuzz_file(data, size, "input.txt");
	for (int m = 0; m < NMODES; m++)
		if (m != ENGLISH || dict)
			fuzz_call(convert, (void *)(intptr_t)m);
	return 0;
}
