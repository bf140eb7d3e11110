/* pipeline.h - the stages of `iface run` (denoise, align, visemes, stylize)
 * in one process for the booth server: the models are loaded once, by the
 * server's zygote (zygote.h), and every take's worker, a fork of it, has
 * them at once.  The same defaults as the programs: iface-denoise's
 * particle filter, iface-align's default model and options, the installed
 * viseme table, iface-stylize's parameters (the character's, else the
 * paper's).  A take's streams are written into its folder under the names
 * `iface run --keep` uses (clean.wav, line.phonemes, raw.keys, line.keys),
 * so that iface-stylize or iface-render can be run on them by hand.
 */
#ifndef IFACE_BOOTH_PIPELINE_H
#define IFACE_BOOTH_PIPELINE_H

#include "anim/stylize.h"
#include "anim/visemes.h"
#include "booth/params.h"
#include "asr/alignjob.h"
#include "audio/audio.h"
#include "denoise/gmm.h"
#include "denoise/pfdenoise.h"
#include "render/character.h"
#include "streams/keys.h"
#include "streams/phonemes.h"

/* A take whose speech is less than this many dB above the noise of its
 * pauses is refused as too noisy (the aligner is measured down to 0 dB). */
#define BOOTH_MIN_SNR_DB (-3.0)
/* A take quieter than this (RMS, dB of full scale) has nothing in it. */
#define BOOTH_SILENT_DBFS (-60.0)

struct booth_models {
	struct gmm gmm;
	struct pf_options pf;
	struct align_request align;   /* models loaded; each worker sets its transcript */
	struct viseme_table visemes;
};

/* Load everything (dies as the programs do when a model is missing). */
void booth_models_load(struct booth_models *m);
/* Dies with the aligner's message if text cannot be aligned (an unknown
 * character): the server checks its lines at start-up, which also loads
 * MeCab's dictionary before the first take. */
void booth_check_line(const char *text, const char *source, long line);

/* What a take gives. */
struct booth_take {
	struct audio audio;           /* the recording as sent (its own rate, unless AAC lacks it) */
	double seconds;
	struct phone_seq phones;      /* iface-align's */
	/* CPU seconds of this process when each step ended: reading the take,
	 * denoising, aligning, checking the noise (booth_take_align) */
	double cpu_read, cpu_denoise, cpu_align, cpu_check;
};

/* dir/take.wav -> dir/clean.wav and dir/line.phonemes, aligned to the
 * transcript (text, or the file dir/line.txt when text is NULL).  A take
 * that is too short, silent or too noisy ends the worker with "@error CODE
 * message" (events.h) and exit status 2. */
void booth_take_align(struct booth_models *m, const char *dir, const char *text, struct booth_take *t);
/* dir/take.wav and dir/line.phonemes back (the tuning page's takes). */
void booth_take_read(const char *dir, struct booth_take *t);
/* The take's keys as iface-visemes (for fps frames a second) and
 * iface-stylize make them for the character: raw (the character's viseme
 * table, else the installed one) and stylized, with given[] (NAN: the
 * character's, else the default); each written to its path unless that is
 * NULL. */
void booth_take_keys(struct booth_models *m, const struct booth_take *t, const struct character *ch,
                     const double given[BOOTH_NPARAMS], double fps, struct key_seq *raw, const char *raw_path,
                     struct key_seq *styled, const char *styled_path);
void booth_take_free(struct booth_take *t);

#endif
