/* pipeline.c - a take through denoise, align, visemes and stylize in one
 * process (pipeline.h). */
#include "booth/pipeline.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "asr/align.h"
#include "booth/booth.h"
#include "booth/events.h"
#include "render/fmp4.h"
#include "text/g2p.h"
#include "util/clock.h"
#include "util/datadir.h"
#include "util/die.h"
#include "util/output.h"
#include "util/path.h"

void booth_models_load(struct booth_models *m)
{
	memset(m, 0, sizeof *m);
	char *gmm = data_path_or_die("acoustic-models/denoise-gmm.txt");
	gmm_read(&m->gmm, gmm);
	free(gmm);
	pf_default_options(&m->pf);
	align_request_init(&m->align);
	m->align.quiet = true;
	align_request_load_models(&m->align);
	viseme_table_read(&m->visemes, NULL);
}

void booth_check_line(const char *text, const char *source, long line)
{
	struct pron p = { 0 };
	g2p_text(&p, text, source, line);
	pron_free(&p);
}

static void write_stream(const char *path, void (*write)(FILE *, const void *), const void *what)
{
	struct output out;
	output_open(&out, path);
	write(out.mem, what);
	output_commit(&out);
}

static void write_phones(FILE *f, const void *p) { phonemes_write(f, p); }
static void write_keys(FILE *f, const void *k) { keys_write(f, k); }


/* The speech's power over the noise's, in dB, with the noise measured in
 * the pauses (away from their ends: the aligner's boundaries are 10 ms
 * frames, and a breath or a click sits at the edge of a word): NAN when
 * the take has less than 0.1 s of pause to measure. */
static double take_snr_db(const struct audio *a, const struct phone_seq *phones)
{
	const double margin = 0.03;
	double noise = 0, noise_t = 0, speech = 0, speech_t = 0;
	for (size_t i = 0; i < phones->count; i++) {
		const struct phone *p = &phones->phones[i];
		bool pause = align_silence_name(p->name);
		double from = p->start + (pause ? margin : 0), to = p->end - (pause ? margin : 0);
		if (to <= from)
			continue;
		double rms = audio_rms(a, from, to), power = rms * rms * (to - from);
		if (pause) {
			noise += power;
			noise_t += to - from;
		} else {
			speech += power;
			speech_t += to - from;
		}
	}
	if (noise_t < 0.1 || speech_t <= 0)
		return NAN;
	double pn = noise / noise_t, ps = speech / speech_t;
	if (pn <= 0)
		return INFINITY;
	return 10 * log10(fmax(ps / pn - 1, 1e-6));
}

/* The take at its own rate, or where the video's sound (AAC) cannot take
 * that rate, converted once to one it takes (fmp4_sound_rate). */
static void read_take(struct audio *a, const char *path)
{
	audio_read(a, path, 0);
	int rate = fmp4_sound_rate(a->rate);
	if (rate != a->rate) {
		audio_free(a);
		audio_read(a, path, rate);
	}
}

void booth_take_align(struct booth_models *m, const char *dir, const char *text, struct booth_take *t)
{
	memset(t, 0, sizeof *t);
	char *take = path_join(dir, "take.wav"), *clean = path_join(dir, "clean.wav");
	char *transcript = path_join(dir, "line.txt");
	read_take(&t->audio, take);
	t->seconds = audio_duration(&t->audio);
	if (t->seconds < BOOTH_MIN_SECONDS)
		booth_refuse(BOOTH_E_TOO_SHORT, "the take lasts %.2f s, less than %.1f s", t->seconds, BOOTH_MIN_SECONDS);
	double rms = audio_rms(&t->audio, 0, t->seconds);
	if (rms <= 0 || 20 * log10(rms) < BOOTH_SILENT_DBFS)
		booth_refuse(BOOTH_E_SILENT, "the take is silent (%.0f dB of full scale)", rms > 0 ? 20 * log10(rms) : -INFINITY);

	/* iface-denoise (which reads its input at its rate); raw16 is kept for
	 * the noise check */
	struct audio raw16, a16;
	audio_read(&raw16, take, PF_RATE);
	t->cpu_read = cpu_seconds();
	a16 = raw16;
	a16.samples = xmalloc(sizeof(float) * (raw16.count ? raw16.count : 1));
	memcpy(a16.samples, raw16.samples, sizeof(float) * raw16.count);
	pf_denoise(a16.samples, a16.count, &m->gmm, &m->pf, NULL);
	audio_write_wav(&a16, clean);
	audio_free(&a16);
	t->cpu_denoise = cpu_seconds();

	/* iface-align, with a copy of the loaded request (the models are shared) */
	struct align_request req = m->align;
	req.kind = TRANSCRIPT_NONE;
	align_request_transcript(&req, text ? TRANSCRIPT_TEXT : TRANSCRIPT_FILE, text ? text : transcript);
	req.audio_path = clean;
	align_request_run(&req, &t->phones);
	char *phones = path_join(dir, "line.phonemes");
	write_stream(phones, write_phones, &t->phones);
	t->cpu_align = cpu_seconds();

	/* noise: measured on the recording as it was, against the aligned pauses */
	double snr = take_snr_db(&raw16, &t->phones);
	audio_free(&raw16);
	t->cpu_check = cpu_seconds();
	if (snr < BOOTH_MIN_SNR_DB)
		booth_refuse(BOOTH_E_TOO_NOISY, "the noise drowns the voice: %.1f dB of speech to noise, at least %.0f dB is needed", snr, BOOTH_MIN_SNR_DB);

	free(phones);
	free(transcript);
	free(clean);
	free(take);
}

void booth_take_read(const char *dir, struct booth_take *t)
{
	memset(t, 0, sizeof *t);
	char *take = path_join(dir, "take.wav"), *phones = path_join(dir, "line.phonemes");
	read_take(&t->audio, take);
	t->seconds = audio_duration(&t->audio);
	phonemes_read(&t->phones, phones);
	free(phones);
	free(take);
}

static void copy_keys(struct key_seq *to, const struct key_seq *from)
{
	keys_init(to, from->nshapes, (char (*)[SHAPE_NAME_MAX])from->shapes);
	for (size_t i = 0; i < from->count; i++) {
		struct key *k = keys_add(to, from->keys[i].time, from->keys[i].w, from->keys[i].phone);
		*k = from->keys[i];
	}
	keys_copy_meta(to, from->meta, from->meta_count);
}

void booth_take_keys(struct booth_models *m, const struct booth_take *t, const struct character *ch,
                     const double given[BOOTH_NPARAMS], double fps, struct key_seq *raw, const char *raw_path,
                     struct key_seq *styled, const char *styled_path)
{
	/* iface-visemes -c CHARACTER --fps FPS */
	struct visemes_options vo;
	int min_frames;
	booth_visemes_options(ch, given, &vo, &min_frames);
	struct viseme_table own, *table = &m->visemes;
	if (ch->viseme_table) {
		viseme_table_read(&own, ch->viseme_table);
		table = &own;
	}
	visemes_from_phonemes(table, &t->phones, &vo, raw);
	visemes_min_frames(raw, fps, min_frames);
	if (table == &own)
		viseme_table_free(&own);
	keys_copy_meta(raw, t->phones.meta, t->phones.meta_count);
	keys_add_meta(raw, "lead=%g release=%g min-frames=%d fps=%g", 1000 * vo.lead, 1000 * vo.release, min_frames, fps);
	if (raw_path)
		write_stream(raw_path, write_keys, raw);

	/* iface-stylize --wav TAKE -c CHARACTER */
	copy_keys(styled, raw);
	double fractions[STYLIZE_NPARAMS];
	booth_stylize_given(given, fractions);
	struct stylize_params p;
	double gram[MAX_SHAPES * MAX_SHAPES];
	stylize_params_for(&p, ch, styled, fractions, gram);
	p.audio = &t->audio;
	stylize(styled, &p);
	stylize_add_meta(styled, &p, ch);
	if (styled_path)
		write_stream(styled_path, write_keys, styled);
}

void booth_take_free(struct booth_take *t)
{
	audio_free(&t->audio);
	phonemes_free(&t->phones);
	memset(t, 0, sizeof *t);
}
