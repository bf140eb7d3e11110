/* alignjob.h - what iface-align does between its options and its output:
 * transcript to phones, models loaded once, audio to features per model
 * and warp factor, one alignment per (model, warp) in parallel threads,
 * the best total log-likelihood chosen, times in seconds and per-phone
 * scores, warnings for badly scoring phones.  Also used by the benchmark
 * tools so that they measure exactly what the command does.
 *
 * Time convention: a boundary before frame b is written at
 * b*shift + (window - shift)/2, i.e. halfway between the centres of the
 * last frame of one phone and the first of the next (b*10 + 7.5 ms with
 * Julius' defaults); the first phone starts at 0 and the last ends at the
 * end of the audio.  Julius' segmentation kit writes b*10 + 12.5 ms, the
 * centre of the first frame: 5 ms later than ours.
 */
#ifndef IFACE_ALIGNJOB_H
#define IFACE_ALIGNJOB_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "asr/align.h"
#include "asr/freedecode.h"
#include "asr/hmm.h"
#include "asr/mllr.h"
#include "asr/noiseadapt.h"
#include "asr/speechspan.h"
#include "streams/phonemes.h"

#define ALIGN_CHILD_WARPS "1.0,0.94,0.88,0.82"
#define ALIGN_MAX_WARPS 16
#define ALIGN_ADAPT_DEFAULT (-1)

enum transcript_kind { TRANSCRIPT_NONE, TRANSCRIPT_FILE, TRANSCRIPT_TEXT, TRANSCRIPT_PHONES };
/* The transcript's language: Japanese (Julius phones; through the
 * Japanese->English phone map for an English model, with a warning) or
 * English (CMUdict's ARPAbet, for the CMU Sphinx model). */
enum align_lang { ALIGN_LANG_JA, ALIGN_LANG_EN };
/* The English model that Debian's pocketsphinx-en-us installs: the default
 * for --lang en, and for Japanese when the Julius models are missing. */
#define ALIGN_SPHINX_EN "/usr/share/pocketsphinx/model/en-us/en-us"

struct align_request {
	enum transcript_kind kind;
	const char *transcript;       /* file name, text or phone string */
	enum align_lang lang;
	const char *dict;             /* CMUdict for English (NULL: cmudict.h's default) */
	const char **model_paths;
	size_t nmodels, models_cap;
	const char *hmmlist;
	double warps[ALIGN_MAX_WARPS];
	int nwarps;
	double beam;                  /* 0: align.h's default */
	double duration;              /* align_options.duration: 0 the default, < 0 none */
	const char *audio_path;
	bool quiet;                   /* no warnings about bad phones */
	bool timing;                  /* CPU times on stderr */

	bool free_mode;               /* --free: recognise, no transcript */
	const char *bigram;           /* bigram file, "none", NULL: the default */
	struct free_options free_opt;

	/* MLLR of the winner's model, then a second pass (mllr.h): 1 --adapt,
	 * 0 --no-adapt, ALIGN_ADAPT_DEFAULT: in free mode only */
	int adapt;
	struct mllr_options adapt_opt;
	/* the silence and pause models re-estimated on the take, then the
	 * winner decoded again (noiseadapt.h): 1 --noise-adapt, 0
	 * --no-noise-adapt, ALIGN_ADAPT_DEFAULT: in forced alignment only */
	int noise_adapt;
	struct noise_adapt_options noise_opt;
	/* the speech-span prior from the take's level envelope
	 * (speechspan.h), in forced alignment; --no-speech-span: weight 0 */
	struct speech_span_options span_opt;

	char *default_model;          /* the installed model's path, when none was named */
	char **owned_paths;           /* the installed models' paths that -m named (tri, mono) */
	size_t nowned, owned_cap;
	bool japanese_missing;        /* no model named, the Japanese default not found: English fallback */
	struct hmm_set *models;       /* loaded */
	bool loaded;
	double load_seconds;          /* CPU time spent loading models */
};

void align_request_init(struct align_request *req);
/* Dies if a transcript was already given. */
void align_request_transcript(struct align_request *req, enum transcript_kind kind, const char *arg);
void align_request_model(struct align_request *req, const char *path);
/* "1.0,0.94,..." (each in [0.5, 2]); dies naming option on a bad list. */
void align_request_warps(struct align_request *req, const char *option, const char *list);
/* The most rounds --adapt-iterations takes. */
#define ALIGN_MAX_ADAPT_ITERATIONS 5
/* Free mode (freedecode.h) with the default options. */
void align_request_free_mode(struct align_request *req);
/* Load the models (the default when none was named); idempotent. */
void align_request_load_models(struct align_request *req);
/* Models, states, gaussians, mixture components and feature kind. */
void align_request_info(const struct align_request *req, FILE *out);
/* "ja" or "en"; dies naming option otherwise. */
void align_request_lang(struct align_request *req, const char *option, const char *lang);
/* Everything: read the audio, align with every model x warp, fill seq
 * with the winner (meta: model=, warp=, loglik=). */
void align_request_run(struct align_request *req, struct phone_seq *seq);
void align_request_free(struct align_request *req);

#endif
