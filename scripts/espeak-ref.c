/* scripts/espeak-ref.c - speech with known phoneme timing, for
 * scripts/bench-align (built by make bench-tools against libiface.a and libespeak-ng):
 *   espeak-ref TEXT OUT.wav OUT.phonemes
 * espeak-ng's Japanese voice speaks TEXT; libespeak-ng reports where each
 * of its phonemes starts in the output (espeakEVENT_PHONEME, ms), which
 * is exactly where the synthesiser began that phoneme's sound.  Writes the
 * audio (mono WAV at espeak's rate) and those phonemes as an iface-phonemes
 * stream: a phone from each event to the next, the last to the end of the
 * audio, vowels named as the Julius models name them (a i u e o, a: ...
 * when espeak lengthens them), pauses "sp", the rest under espeak's own
 * names (iface-syncscore only looks at the vowels). */
#include <espeak-ng/speak_lib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "audio/audio.h"
#include "streams/phonemes.h"
#include "util/die.h"

static float *pcm;
static size_t npcm, cap_pcm;
struct event { double t; char name[16]; };
static struct event *ev;
static size_t nev, cap_ev;

static int on_synth(short *wav, int n, espeak_EVENT *e)
{
	GROW(pcm, cap_pcm, npcm + (size_t)n);
	for (int i = 0; i < n; i++)
		pcm[npcm++] = wav[i] / 32768.0f;
	for (; e && e->type != espeakEVENT_LIST_TERMINATED; e++) {
		if (e->type != espeakEVENT_PHONEME)
			continue;
		GROW(ev, cap_ev, nev + 1);
		ev[nev].t = e->audio_position / 1000.0;
		snprintf(ev[nev++].name, sizeof ev->name, "%.8s", e->id.string);
	}
	return 0;
}

/* espeak's name -> ours: the vowel letter, ':' for a long one; u~ (the
 * moraic nasal before fricatives and w) N, _j (palatal glide) y, other
 * names from '_' (pauses) sp */
static void our_name(const char *es, char *out, size_t size)
{
	if (strchr(es, '~'))
		snprintf(out, size, "N");
	else if (strchr("aiueo", es[0]) && es[0])
		snprintf(out, size, "%c%s", es[0], strchr(es, ':') ? ":" : "");
	else if (strcmp(es, "_j") == 0)
		snprintf(out, size, "y");
	else if (es[0] == '_' || !es[0])
		snprintf(out, size, "sp");
	else
		snprintf(out, size, "%s", es);
}

int main(int argc, char **argv)
{
	set_progname(argv[0]);
	if (argc != 4)
		die_usage("usage: espeak-ref TEXT OUT.wav OUT.phonemes");
	int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, NULL, espeakINITIALIZE_PHONEME_EVENTS);
	if (rate <= 0)
		die("cannot initialise espeak-ng");
	if (espeak_SetVoiceByName("ja") != EE_OK)
		die("espeak-ng has no Japanese voice");
	espeak_SetSynthCallback(on_synth);
	if (espeak_Synth(argv[1], strlen(argv[1]) + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, NULL, NULL) != EE_OK
	    || espeak_Synchronize() != EE_OK)
		die("espeak-ng could not speak the text");
	espeak_Terminate();
	struct audio a = { pcm, npcm, rate, rate, 1 };
	audio_write_wav(&a, argv[2]);
	double dur = (double)npcm / rate;
	struct phone_seq seq;
	phonemes_init(&seq);
	phonemes_add_meta(&seq, "source=espeak-ng phoneme events");
	double prev = nev ? ev[0].t : dur;
	if (prev > 0)
		phonemes_add(&seq, 0, prev, "silB");
	for (size_t i = 0; i < nev; i++) {
		double end = i + 1 < nev ? ev[i + 1].t : dur;
		if (end > dur) end = dur;
		if (end <= prev)
			continue;   /* zero-length events */
		char name[16];
		our_name(ev[i].name, name, sizeof name);
		/* o then u is the long o: of the kana spelling (Julius' phone
		 * set, and iface-g2p, write o: where espeak says o u) */
		struct phone *last = seq.count ? &seq.phones[seq.count - 1] : NULL;
		if (last && strcmp(last->name, "o") == 0 && strcmp(name, "u") == 0) {
			snprintf(last->name, sizeof last->name, "o:");
			last->end = end;
		} else {
			phonemes_add(&seq, prev, end, name);
		}
		prev = end;
	}
	FILE *f = fopen(argv[3], "w");
	if (!f)
		die_errno("cannot write %s", argv[3]);
	phonemes_write(f, &seq);
	if (fclose(f) != 0)
		die_errno("cannot write %s", argv[3]);
	phonemes_free(&seq);
	free(pcm);
	free(ev);
	return 0;
}
