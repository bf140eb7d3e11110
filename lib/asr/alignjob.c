/* alignjob.c - iface-align's work from transcript and audio to the winning
 * phone sequence (see alignjob.h). */
#include "asr/alignjob.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "asr/acmodel.h"
#include "asr/grammarimage.h"
#include "audio/audio.h"
#include "text/cmudict.h"
#include "util/cli.h"
#include "util/clock.h"
#include "util/datadir.h"
#include "util/die.h"
#include "text/g2p.h"
#include "asr/mfcc.h"
#include "text/phonemap.h"
#include "util/sortnum.h"
#include "util/textin.h"

/* a phone this far (natural log per frame) below the median phone is reported */
#define ALIGN_BAD_MARGIN 15.0
/* the silences at the two ends of a forced alignment longer than this
 * (seconds) and this fraction of the audio are reported: the transcript
 * is likely not all that is said (a 2-second line against an hour) */
#define ALIGN_EDGE_SILENCE_MIN 10.0
#define ALIGN_EDGE_SILENCE_FRACTION 0.75
#define DEFAULT_BIGRAM "acoustic-models/mora-bigram.txt"
/* The installed Julius models by the names -m takes (when no file has
 * that name), the default first: the triphone model (PTM, logicalTri),
 * whose vowel onsets are right more often than the monophone's on real
 * speech (92.4 against 85.1 %, issue 17; doc/benchmarks.md) at the same
 * start-up from its compiled image (make models). */
static const struct installed_model {
	const char *name, *path;
} installed_models[] = {
	{ "tri", "acoustic-models/julius-segkit/hmmdefs_ptm_gid.binhmm" },
	{ "mono", "acoustic-models/julius-segkit/hmmdefs_monof_mix16_gid.binhmm" },
};
#define DEFAULT_MODEL (installed_models[0].path)

void align_request_init(struct align_request *req)
{
	memset(req, 0, sizeof *req);
	req->warps[0] = 1.0;
	req->nwarps = 1;
	free_options_default(&req->free_opt);
	mllr_options_default(&req->adapt_opt);
	req->adapt = ALIGN_ADAPT_DEFAULT;
	noise_adapt_options_default(&req->noise_opt);
	req->noise_adapt = ALIGN_ADAPT_DEFAULT;
	speech_span_options_default(&req->span_opt);
}

void align_request_free_mode(struct align_request *req)
{
	req->free_mode = true;
}

void align_request_transcript(struct align_request *req, enum transcript_kind kind, const char *arg)
{
	if (req->kind != TRANSCRIPT_NONE)
		die_usage("give the transcript once (-t, --text or -p; see --help)");
	req->kind = kind;
	req->transcript = arg;
}

void align_request_model(struct align_request *req, const char *path)
{
	GROW(req->model_paths, req->models_cap, req->nmodels + 1);
	req->model_paths[req->nmodels++] = path;
}

void align_request_warps(struct align_request *req, const char *option, const char *list)
{
	req->nwarps = (int)cli_number_list(option, list, 0.5, 2.0, req->warps, ALIGN_MAX_WARPS);
}

/* A model named "tri" or "mono" (and no file of that name): the
 * installed one's path (kept in req, freed with it). */
static const char *installed_path(struct align_request *req, const char *arg)
{
	for (size_t k = 0; k < sizeof installed_models / sizeof installed_models[0]; k++)
		if (strcmp(arg, installed_models[k].name) == 0 && access(arg, F_OK) != 0) {
			GROW(req->owned_paths, req->owned_cap, req->nowned + 1);
			return req->owned_paths[req->nowned++] = data_path_or_die(installed_models[k].path);
		}
	return arg;
}

void align_request_load_models(struct align_request *req)
{
	if (req->loaded)
		return;
	double t0 = cpu_seconds();
	if (req->nmodels == 0 && req->lang == ALIGN_LANG_EN) {
		align_request_model(req, ALIGN_SPHINX_EN);
	} else if (req->nmodels == 0) {
		req->default_model = data_path(DEFAULT_MODEL);
		if (!req->default_model && access(ALIGN_SPHINX_EN "/mdef", R_OK) == 0) {
			align_request_model(req, ALIGN_SPHINX_EN);   /* warned about in align_request_run */
			req->japanese_missing = true;
		} else
			align_request_model(req, req->default_model ? req->default_model : data_path_or_die(DEFAULT_MODEL));
	}
	req->models = xcalloc(req->nmodels, sizeof *req->models);
	for (size_t i = 0; i < req->nmodels; i++) {
		req->model_paths[i] = installed_path(req, req->model_paths[i]);
		acmodel_load(&req->models[i], req->model_paths[i], req->hmmlist);
	}
	req->loaded = true;
	req->load_seconds = cpu_seconds() - t0;
}

void align_request_info(const struct align_request *req, FILE *out)
{
	for (size_t i = 0; i < req->nmodels; i++) {
		const struct hmm_set *s = &req->models[i];
		char kind[64];
		const char *slash = strrchr(s->source, '/');
		fprintf(out, "model %s\n", slash ? slash + 1 : s->source);
		fprintf(out, "  feature %s, %d dims\n", hmm_kind_name(s->param_kind, kind), s->dim);
		fprintf(out, "  hmms %zu, logical names %zu\n", s->nmodels, s->nlogical);
		fprintf(out, "  states %zu, transition matrices %zu\n", s->nstates, s->ntrans);
		fprintf(out, "  gaussians %zu, mixture components %zu%s\n", s->ngauss, hmm_total_components(s),
		        s->tied_mixture ? " (tied mixtures)" : "");
	}
}

/* The whole transcript file as one string (lines joined by LF). */
static char *read_transcript(const char *path, const char **name)
{
	struct textin in;
	textin_open(&in, path);
	size_t len = 0, cap = 256;
	char *text = xmalloc(cap), *line;
	text[0] = 0;
	while ((line = textin_next(&in))) {
		size_t n = strlen(line);
		GROW(text, cap, len + n + 2);
		memcpy(text + len, line, n);
		len += n;
		text[len++] = '\n';
		text[len] = 0;
	}
	*name = xstrdup(in.name);
	textin_close(&in);
	return text;
}

void align_request_lang(struct align_request *req, const char *option, const char *lang)
{
	if (strcmp(lang, "ja") == 0)
		req->lang = ALIGN_LANG_JA;
	else if (strcmp(lang, "en") == 0)
		req->lang = ALIGN_LANG_EN;
	else
		die_usage("%s: '%s' is not ja or en", option, lang);
}

/* The transcript in its language's phone set, without a leading pause. */
static void transcript_pron(const struct align_request *req, struct pron *pron)
{
	const char *name = NULL;
	char *text = NULL;
	enum phone_set set = req->lang == ALIGN_LANG_EN ? PHONESET_ARPABET : PHONESET_JULIUS;
	struct cmudict *dict = NULL;
	switch (req->kind) {
	case TRANSCRIPT_NONE:
		die_usage("no transcript: give -t FILE, --text TEXT or -p PHONES (see --help)");
	case TRANSCRIPT_PHONES:
		g2p_phones_in(pron, req->transcript, "-p", set);
		break;
	case TRANSCRIPT_TEXT:
	case TRANSCRIPT_FILE:
		if (req->kind == TRANSCRIPT_FILE)
			text = read_transcript(req->transcript, &name);
		if (req->lang == ALIGN_LANG_EN) {
			dict = cmudict_load(req->dict);
			cmudict_text(dict, pron, text ? text : req->transcript, name ? name : "--text", 1);
		} else {
			g2p_text(pron, text ? text : req->transcript, name ? name : "--text", 1);
		}
		break;
	}
	pron_trim(pron);
	size_t real = 0;
	for (size_t i = 0; i < pron->count; i++)
		real += strcmp(pron->units[i].phone, "|") != 0;
	cmudict_free(dict);
	free(text);
	if (real == 0) {
		if (req->kind == TRANSCRIPT_FILE)
			die_input(name, 0, "the transcript is empty (no phones to align)");
		die_usage("the transcript is empty (no phones to align)");
	}
	free((char *)name);
}

/* The units of pron as a phone list, a leading pause dropped; origin (if
 * not NULL) follows the same dropping. */
static size_t pron_to_list(const struct pron *pron, const size_t *origin, char ***phones, size_t **origins)
{
	size_t n = 0;
	*phones = xmalloc(sizeof(char *) * (pron->count ? pron->count : 1));
	if (origins)
		*origins = xmalloc(sizeof(size_t) * (pron->count ? pron->count : 1));
	for (size_t i = 0; i < pron->count; i++) {
		if (n == 0 && strcmp(pron->units[i].phone, "|") == 0)
			continue;
		if (origins)
			(*origins)[n] = origin[i];
		(*phones)[n++] = xstrdup(pron->units[i].phone);
	}
	return n;
}

/* A model whose phones are ARPAbet (the CMU Sphinx English model). */
static bool english_model(const struct hmm_set *set) { return strcmp(set->frontend, "sphinx") == 0; }

/* The phones one model aligns: the transcript's, or for Japanese and an
 * English model the phone map's, with the Japanese unit each stands for. */
struct model_phones {
	char **phones;
	size_t n;
	size_t *origin;     /* NULL unless mapped */
};

static void model_phones_for(const struct pron *pron, bool map, struct model_phones *mp)
{
	memset(mp, 0, sizeof *mp);
	if (!map) {
		mp->n = pron_to_list(pron, NULL, &mp->phones, NULL);
		return;
	}
	struct pron en = { 0 };
	size_t *origin = NULL;
	phonemap_ja_to_en(pron, &en, &origin);
	pron_trim(&en);
	mp->n = pron_to_list(&en, origin, &mp->phones, &mp->origin);
	free(origin);
	pron_free(&en);
}

static void model_phones_free(struct model_phones *mp)
{
	for (size_t i = 0; i < mp->n; i++)
		free(mp->phones[i]);
	free(mp->phones);
	free(mp->origin);
}

/* An alignment of mapped English phones back in the Japanese ones: the
 * segments of one Japanese unit joined (score: mean per frame), silences
 * named silB, sp and silE as the Julius models name them. */
static void relabel_japanese(struct align_result *r, const struct model_phones *mp, const struct pron *ja)
{
	size_t out = 0, next = 0, prev = (size_t)-1;
	for (size_t i = 0; i < r->count; i++) {
		struct align_seg g = r->segs[i];
		while (next < mp->n && strcmp(mp->phones[next], "|") == 0)
			next++;
		if (next < mp->n && strcmp(g.name, mp->phones[next]) == 0) {
			size_t o = mp->origin[next++];
			if (out && o == prev) {   /* more of the same Japanese unit */
				struct align_seg *p = &r->segs[out - 1];
				p->score = (p->score * (double)p->frames + g.score * (double)g.frames) / (double)(p->frames + g.frames);
				p->frames += g.frames;
				continue;
			}
			snprintf(g.name, sizeof g.name, "%s", ja->units[o].phone);
			prev = o;
		} else {
			snprintf(g.name, sizeof g.name, "%s", i == 0 ? "silB" : i + 1 == r->count ? "silE" : "sp");
			prev = (size_t)-1;
		}
		r->segs[out++] = g;
	}
	r->count = out;
}

/* Free mode's grammar: the bigram file named, none, or the installed one. */
static void free_grammar(struct align_request *req, struct phone_grammar *g)
{
	if (req->kind != TRANSCRIPT_NONE)
		die_usage("--free takes no transcript (-t, --text, -p)");
	if (req->bigram && strcmp(req->bigram, "none") == 0) {
		phone_grammar_build(g, NULL, NULL);
		return;
	}
	char *installed = req->bigram ? NULL : data_path_or_die(DEFAULT_BIGRAM);
	grammarimage_load(g, installed ? installed : req->bigram);   /* its compiled image when there is one */
	free(installed);
}

/* A silent input in free mode: one silence over all of it. */
static void silent_result(struct align_result *r, size_t nframes)
{
	memset(r, 0, sizeof *r);
	r->segs = xcalloc(1, sizeof *r->segs);
	r->count = 1;
	snprintf(r->segs[0].name, sizeof r->segs[0].name, "silB");
	r->segs[0].frames = (long)nframes;
}

struct job {
	const struct hmm_set *set;
	size_t model_index;
	double warp;
	struct mfcc_config cfg;
	struct mfcc_features feat;
	const char *const *phones;
	size_t nphones;
	const struct free_net *net;            /* free mode: the model's search network */
	struct free_options free_opt;
	const float *energy;
	struct align_options opt;
	struct align_result res;
};

static void *run_job(void *arg)
{
	struct job *j = arg;
	if (j->net)
		free_decode(j->set, j->net, j->feat.data, j->feat.nframes, &j->free_opt, &j->res);
	else
		align_run(j->set, j->feat.data, j->feat.nframes, j->phones, j->nphones, j->energy, &j->opt, &j->res);
	return NULL;
}

static const char *base_name(const char *path)
{
	const char *s = strrchr(path, '/');
	return s ? s + 1 : path;
}

/* Phones whose mean log-likelihood per frame is far below the utterance's
 * typical phone (the median, by more than ALIGN_BAD_MARGIN or three robust
 * standard deviations, whichever is more): named on stderr so that a user
 * can check them. */
static void report_bad(const struct align_result *r, const struct mfcc_config *cfg)
{
	size_t n = r->count;
	if (n == 0)
		return;
	double *s = xmalloc(sizeof(double) * n);
	for (size_t i = 0; i < n; i++)
		s[i] = r->segs[i].score;
	sort_doubles(s, n);
	double median = s[n / 2];
	for (size_t i = 0; i < n; i++)
		s[i] = fabs(s[i] - median);
	sort_doubles(s, n);
	double margin = 3 * 1.4826 * s[n / 2];
	if (margin < ALIGN_BAD_MARGIN)
		margin = ALIGN_BAD_MARGIN;
	free(s);
	for (size_t i = 0; i < n; i++) {
		const struct align_seg *g = &r->segs[i];
		if (g->score < median - margin)
			warn("phone %zu '%s' at %.3f s scored badly (%.1f per frame, typical %.1f): check the transcript there",
			     i + 1, g->name, (double)g->first * cfg->shift / cfg->rate, g->score, median);
	}
}

/* Log-likelihoods of one model under different VTLN warps are densities
 * of different features of the same audio: comparable only with the
 * log-Jacobian of the feature transform, T log |det A|, added (without it
 * a warp that squeezes the features together scores higher for that
 * alone, which made adult voices choose 0.94).  The warps differ, to first
 * order, by a linear map A of the cepstra, so that the features'
 * covariances are A S Aᵀ and S: log |det A| is the difference of their log
 * volumes (mfcc_log_volume), measured on this utterance against the
 * model's warp nearest 1.  (The analytic A of the warped filterbank,
 * Pitz & Ney's, was tried too: it penalised every warp, children's as
 * well, and lost accuracy at 0 dB.)  jac[k] = 0 for the reference warp,
 * for a model decoded with one warp, and where a volume cannot be
 * measured. */
static void vtln_jacobians(const struct job *jobs, size_t njobs, double *jac)
{
	for (size_t k = 0; k < njobs; k++) {
		size_t ref = k;
		int same = 0;
		for (size_t i = 0; i < njobs; i++)
			if (jobs[i].model_index == jobs[k].model_index) {
				same++;
				if (fabs(jobs[i].warp - 1) < fabs(jobs[ref].warp - 1))
					ref = i;
			}
		jac[k] = 0;
		if (same < 2 || ref == k || jobs[k].res.fallback)
			continue;
		double v = mfcc_log_volume(&jobs[k].feat), v0 = mfcc_log_volume(&jobs[ref].feat);
		if (isfinite(v) && isfinite(v0))
			jac[k] = (double)jobs[k].feat.nframes * (v - v0);
	}
}

/* The winner adapted: MLLR of its model from its own segmentation, the
 * decoding done again with the adapted copy, opt->iterations times (each
 * round's statistics under the previous round's model, its transform of
 * the original means).  Writes what was done into note. */
static void adapt_winner(struct job *j, const struct mllr_options *opt, char *note, size_t note_size)
{
	struct hmm_set prev = { 0 };
	bool have_prev = false;
	int done = 0;
	char kinds[MLLR_MAX_CLASSES + 1] = "";
	double frames = 0;
	for (int it = 0; it < (opt->iterations > 0 ? opt->iterations : 1); it++) {
		struct hmm_set adapted;
		struct mllr_transform xf;
		bool ok = mllr_adapt(j->set, have_prev ? &prev : j->set, j->feat.data, j->feat.nframes, &j->res, opt,
		                     &adapted, &xf);
		memcpy(kinds, xf.kind, (size_t)xf.classes);
		kinds[xf.classes] = 0;
		frames = 0;
		for (int c = 0; c < xf.classes; c++)
			frames += xf.occ[c];
		mllr_transform_free(&xf);
		if (!ok)
			break;
		struct job again = *j;
		again.set = &adapted;
		memset(&again.res, 0, sizeof again.res);
		run_job(&again);
		if (have_prev)
			mllr_model_free(&prev);
		prev = adapted;
		have_prev = true;
		if (again.res.fallback) {
			align_result_free(&again.res);
			break;
		}
		align_result_free(&j->res);
		j->res = again.res;
		done++;
	}
	if (have_prev)
		mllr_model_free(&prev);
	snprintf(note, note_size, "adapt=mllr rounds=%d classes=%s frames=%.0f", done, kinds[0] ? kinds : "-", frames);
}

/* The winner decoded again with its silence and pause models fitted to
 * the take's noise (noiseadapt.h), opt->rounds times, each round's noise
 * frames from the previous round's alignment.  A round whose noise frames
 * are those of the round before it would fit the same model and decode
 * the same alignment again (accepted, as it changes nothing): it and the
 * rounds after it are counted as done without decoding.  The job keeps
 * the original model and features: MLLR (--adapt), if asked, adapts the
 * original from the noise-adapted segmentation.  Writes what was done
 * into note. */
static void noise_adapt_winner(struct job *j, const struct noise_adapt_options *opt, char *note, size_t note_size)
{
	int done = 0;
	size_t frames = 0, nframes = j->feat.nframes;
	bool *mark = xmalloc(nframes ? nframes : 1), *fitted = xmalloc(nframes ? nframes : 1);
	for (int it = 0; it < opt->rounds; it++) {
		struct noise_model nm;
		noise_adapt_frames(j->set, j->energy, nframes, &j->res, opt, mark);
		if (done > 0 && memcmp(mark, fitted, nframes) == 0) {
			done = opt->rounds;
			break;
		}
		if (!noise_adapt_model(j->set, j->feat.data, j->energy, nframes, mark, opt, &nm))
			break;
		struct job again = *j;
		again.set = &nm.set;
		if (nm.frames)
			again.feat.data = nm.frames;
		memset(&again.res, 0, sizeof again.res);
		run_job(&again);
		size_t fitted_frames = nm.noise_frames;
		noise_model_free(&nm);
		if (again.res.fallback || !noise_adapt_plausible(j->set, j->energy, j->feat.nframes, &j->res, &again.res)) {
			align_result_free(&again.res);
			break;
		}
		align_result_free(&j->res);
		j->res = again.res;
		frames = fitted_frames;
		memcpy(fitted, mark, nframes);
		done++;
	}
	free(mark);
	free(fitted);
	snprintf(note, note_size, "noise_adapt=silence+energy rounds=%d frames=%zu components=%d weight=%.2f energy=%.2f",
	         done, frames, opt->components, opt->weight, opt->energy_weight);
}

/* One run's working state, from the transcript to the chosen alignment:
 * what the steps below hand on to each other. */
struct align_work {
	struct pron pron;                 /* the transcript (not in free mode) */
	struct phone_grammar grammar;     /* free mode */
	struct free_net **nets;           /* free mode: per model */
	struct model_phones *mp;          /* per model */
	struct job *jobs;                 /* model x warp */
	size_t njobs;
	struct audio_stream stream;       /* the audio, read block by block */
	float **energy;                   /* per model: per frame, at its rate */
	struct speech_span *spans;        /* per model: the speech-span prior (forced alignment) */
	double duration;                  /* of the audio, seconds */
	bool silent;                      /* free mode and nothing louder than -60 dBFS */
	double *jac, *cmp;                /* per job: VTLN log-Jacobian, compared score */
	size_t best;
	double first_total;               /* the winner's first-pass log-likelihood */
	char adapt_note[96];
	char noise_note[128];
	/* CPU times (seconds): start, after the text, audio reading, after
	 * the features, after the search, around the adaptation */
	double t0, t_text, t_audio, t_feat, t_search, t_adapt0, t_adapt;
	double t_net;                     /* free mode: building the search networks */
};

/* Prepare, 1: the transcript's phones (or free mode's grammar), the
 * models, each model's phone list checked against it, the warning when
 * Japanese goes through the English model. */
static void prepare_phones(struct align_request *req, struct align_work *w)
{
	w->t0 = cpu_seconds();
	if (req->free_mode)
		free_grammar(req, &w->grammar);
	else
		transcript_pron(req, &w->pron);
	w->t_text = cpu_seconds();
	align_request_load_models(req);
	w->mp = xcalloc(req->nmodels, sizeof *w->mp);
	bool mapped = false;
	for (size_t m = 0; m < req->nmodels; m++) {
		if (req->free_mode) {
			free_check_model(&req->models[m]);
			double tn = cpu_seconds();
			if (!w->nets)
				w->nets = xcalloc(req->nmodels, sizeof *w->nets);
			w->nets[m] = free_net_build(&req->models[m], &w->grammar, &req->free_opt);
			w->t_net += cpu_seconds() - tn;
			continue;
		}
		bool map = req->lang == ALIGN_LANG_JA && english_model(&req->models[m]);
		mapped |= map;
		model_phones_for(&w->pron, map, &w->mp[m]);
		align_check_phones(&req->models[m], (const char *const *)w->mp[m].phones, w->mp[m].n);
		char missing[32], used[32];
		size_t nmissing = align_missing_contexts(&req->models[m], (const char *const *)w->mp[m].phones,
		                                         w->mp[m].n, missing, used);
		if (nmissing && !req->quiet)
			warn("%zu phone%s in a context that %s does not list (first %s): aligned with the nearest it has"
			     " (%s; p+r, l-p or p, see iface-align(1))", nmissing, nmissing == 1 ? "" : "s",
			     base_name(req->models[m].source), missing, used);
	}
	if (mapped) {
		const char *env = getenv("IFACE_DATADIR");
		if (req->japanese_missing)
			warn("no Japanese model (%s in %s; 'make models' installs it): aligning with the English"
			     " model (%s) through the Japanese-to-English phone map, less accurate", DEFAULT_MODEL,
			     env && *env ? env : "the data directories beside the program", ALIGN_SPHINX_EN);
		else
			warn("aligning Japanese with the English model (%s) through the Japanese-to-English phone map:"
			     " less accurate than a Japanese model", ALIGN_SPHINX_EN);
	}
}

/* Prepare, 2: model m's features for every warp, and its frames' log
 * energies into w->energy[m].  The audio is read block by block (its
 * samples are not kept: an hour of them is 230 MB), once for each model at
 * the model's rate; a model with a front end of its own (CMU Sphinx) gets
 * them whole for that step. */
static struct mfcc_features *model_features(struct align_request *req, struct align_work *w,
                                            const struct mfcc_config *base, size_t m)
{
	struct mfcc_features *feat = xcalloc((size_t)req->nwarps, sizeof *feat);
	double read_before = w->stream.read_seconds;
	if (!w->stream.source)
		audio_stream_open(&w->stream, req->audio_path, base->rate);
	else
		audio_stream_rewind(&w->stream, base->rate);
	size_t count;
	if (!base->own)
		mfcc_compute_stream(base, req->warps, req->nwarps, &w->stream, 32768.0f, feat, &w->energy[m], &count);
	else {
		struct audio a;
		audio_stream_read_all(&w->stream, &a);
		for (size_t i = 0; i < a.count; i++)
			a.samples[i] *= 32768.0f;  /* Julius works on 16-bit samples */
		count = a.count;
		size_t T = count < (size_t)base->window ? 0 : (count - (size_t)base->window) / (size_t)base->shift + 1;
		w->energy[m] = xmalloc(sizeof(float) * (T ? T : 1));
		mfcc_frame_energy(base, a.samples, a.count, w->energy[m]);
		mfcc_compute_warps(base, req->warps, req->nwarps, a.samples, a.count, feat);
		audio_free(&a);
	}
	w->duration = (double)count / base->rate;
	w->t_audio += w->stream.read_seconds - read_before;
	return feat;
}

/* Prepare, 3: the checks that the audio can be aligned against model m's
 * phones (T frames of log energy e). */
static void check_audio(struct align_request *req, struct align_work *w, const struct mfcc_config *base, size_t m,
                        const float *e, size_t T)
{
	if (T == 0)
		die_input(req->audio_path, 0, "the audio is empty or shorter than one %.0f ms frame",
		          1000.0 * base->window / base->rate);
	float peak = e[0];
	for (size_t t = 0; t < T; t++)
		if (e[t] > peak) peak = e[t];
	/* loudest frame's RMS below -60 dBFS: nothing to align */
	double rms_db = 10 * log10(exp(peak) / base->window) - 20 * log10(32768.0);
	if (rms_db < -60 && req->free_mode)
		w->silent = true;
	else if (rms_db < -60)
		die_input(req->audio_path, 0, "the audio is silent (loudest frame %.0f dBFS): nothing to align", rms_db);
	long need = req->free_mode ? 0 : align_min_frames(&req->models[m], (const char *const *)w->mp[m].phones, w->mp[m].n);
	if ((long)T < need)
		die_input(req->audio_path, 0, "the audio (%.3f s) is too short for the transcript's phones (at least %.3f s)",
		          w->duration, ((double)(need - 1) * base->shift + base->window) / base->rate);
}

/* Prepare, 4: one job per model and warp, with its features. */
static void prepare_jobs(struct align_request *req, struct align_work *w)
{
	w->njobs = req->nmodels * (size_t)req->nwarps;
	w->jobs = xcalloc(w->njobs, sizeof *w->jobs);
	w->energy = xcalloc(req->nmodels, sizeof *w->energy);
	w->spans = xcalloc(req->nmodels, sizeof *w->spans);
	for (size_t m = 0, k = 0; m < req->nmodels; m++) {
		struct mfcc_config base;
		mfcc_config_for_model(&base, &req->models[m]);
		/* all warps of the model in one pass (one spectrum per frame) */
		struct mfcc_features *feat = model_features(req, w, &base, m);
		check_audio(req, w, &base, m, w->energy[m], feat[0].nframes);
		if (!req->free_mode)
			speech_span_find(w->energy[m], feat[0].nframes, (double)base.rate / base.shift, &req->span_opt,
			                 &w->spans[m]);
		for (int v = 0; v < req->nwarps; v++, k++) {
			struct job *j = &w->jobs[k];
			j->set = &req->models[m];
			j->model_index = m;
			j->warp = req->warps[v];
			j->cfg = base;
			j->cfg.warp = req->warps[v];
			j->feat = feat[v];
			j->phones = (const char *const *)w->mp[m].phones;
			j->nphones = w->mp[m].n;
			j->energy = w->energy[m];
			j->opt.beam = req->beam;
			j->opt.duration = req->duration;
			j->opt.phone_cost = w->spans[m].cost;
			j->opt.end_cost = w->spans[m].end_cost;
			j->net = req->free_mode ? w->nets[m] : NULL;
			j->free_opt = req->free_opt;
			if (req->beam > 0)
				j->free_opt.beam = req->beam;
		}
		free(feat);
	}
	audio_stream_close(&w->stream);
	w->t_feat = cpu_seconds();
}

/* Run: every job, the first on this thread and the others on their own. */
static void run_jobs(struct align_work *w)
{
	pthread_t *th = xcalloc(w->njobs, sizeof *th);
	for (size_t k = 1; k < w->njobs && !w->silent; k++)
		if (pthread_create(&th[k], NULL, run_job, &w->jobs[k]) != 0)
			die("cannot start a decoding thread");
	if (w->silent)
		silent_result(&w->jobs[0].res, w->jobs[0].feat.nframes);
	else
		run_job(&w->jobs[0]);
	for (size_t k = 1; k < w->njobs && !w->silent; k++)
		pthread_join(th[k], NULL);
	free(th);
	w->t_search = cpu_seconds();
}

/* Choose: the best comparable score (log-likelihood plus the VTLN
 * Jacobian; free mode's at a common language-model weight), adapted if
 * asked, its phones named in the transcript's phone set. */
static void choose_winner(struct align_request *req, struct align_work *w)
{
	size_t njobs = w->njobs;
	struct job *jobs = w->jobs;
	w->jac = xcalloc(njobs, sizeof *w->jac);
	if (!w->silent)
		vtln_jacobians(jobs, njobs, w->jac);
	/* free mode: the models' own language-model weights may differ, so
	 * they are compared at the largest of them */
	double lmw = 0;
	for (size_t k = 0; k < njobs && req->free_mode; k++)
		lmw = fmax(lmw, free_lm_weight(&req->free_opt, jobs[k].set));
	w->cmp = xcalloc(njobs, sizeof *w->cmp);
	for (size_t k = 0; k < njobs; k++)
		w->cmp[k] = (req->free_mode ? free_compare_score(&jobs[k].res, &req->free_opt, jobs[k].set, lmw) : jobs[k].res.total) + w->jac[k];
	size_t best = 0;
	for (size_t k = 1; k < njobs && !w->silent; k++)
		if (w->cmp[k] > w->cmp[best])
			best = k;
	w->best = best;
	w->t_adapt0 = cpu_seconds();
	w->first_total = jobs[best].res.total;   /* the candidate lines': the first pass's */
	bool noise = req->noise_adapt == ALIGN_ADAPT_DEFAULT ? !req->free_mode : req->noise_adapt != 0;
	if (noise && !w->silent && !jobs[best].res.fallback) {
		if (noise_adapt_supported(jobs[best].set))
			noise_adapt_winner(&jobs[best], &req->noise_opt, w->noise_note, sizeof w->noise_note);
		else if (req->noise_adapt == 1)
			warn("--noise-adapt: the model %s has no Gaussians of its own (CMU Sphinx): not adapted",
			     base_name(req->model_paths[jobs[best].model_index]));
	}
	bool adapt = req->adapt == ALIGN_ADAPT_DEFAULT ? req->free_mode : req->adapt != 0;
	if (adapt && !w->silent && !jobs[best].res.fallback) {
		if (mllr_supported(jobs[best].set))
			adapt_winner(&jobs[best], &req->adapt_opt, w->adapt_note, sizeof w->adapt_note);
		else if (req->adapt == 1)
			warn("--adapt: the model %s has no Gaussians of its own (CMU Sphinx): not adapted",
			     base_name(req->model_paths[jobs[best].model_index]));
	}
	w->t_adapt = cpu_seconds();
	if (w->mp[jobs[best].model_index].origin)
		relabel_japanese(&jobs[best].res, &w->mp[jobs[best].model_index], &w->pron);
}

/* Report, 1: the winner as a phone sequence with its meta lines (the
 * decoder's settings in free mode, the winner, adaptation, candidates). */
static void report_sequence(const struct align_request *req, const struct align_work *w, struct phone_seq *seq)
{
	const struct job *j = &w->jobs[w->best];
	const struct align_result *r = &j->res;
	phonemes_init(seq);
	double half = 0.5 * (j->cfg.window - j->cfg.shift);
	for (size_t i = 0; i < r->count; i++) {
		const struct align_seg *g = &r->segs[i];
		double start = i == 0 ? 0 : (g->first * (double)j->cfg.shift + half) / j->cfg.rate;
		double end = i + 1 < r->count ? (r->segs[i + 1].first * (double)j->cfg.shift + half) / j->cfg.rate : w->duration;
		phonemes_add(seq, start, end, g->name);
		seq->phones[seq->count - 1].score = g->score;
		seq->phones[seq->count - 1].has_score = true;
	}
	if (req->free_mode)
		phonemes_add_meta(seq, "mode=free grammar=syllable bigram=%s lm_weight=%.2f penalty=%.2f vowel_penalty=%.2f "
		                  "stay_cap=%d contexts=%s beam=%.0f%s",
		                  w->grammar.source, free_lm_weight(&req->free_opt, j->set), req->free_opt.penalty,
		                  req->free_opt.vowel_penalty, req->free_opt.stay_cap, req->free_opt.pseudo_contexts ? "pseudo" : "exact", free_beam(&req->free_opt, j->set),
		                  w->silent ? " silent=yes" : "");
	phonemes_add_meta(seq, "model=%s warp=%.2f loglik=%.1f", base_name(req->model_paths[j->model_index]), j->warp, r->total);
	if (w->noise_note[0])
		phonemes_add_meta(seq, "%s", w->noise_note);
	if (w->adapt_note[0])
		phonemes_add_meta(seq, "%s", w->adapt_note);
	if (w->njobs > 1 && !w->silent) {
		for (size_t k = 0; k < w->njobs; k++) {
			char compared[48] = "";   /* free mode: the score at the common weight */
			if (req->free_mode)
				snprintf(compared, sizeof compared, " compared=%.1f", w->cmp[k] - w->jac[k]);
			phonemes_add_meta(seq, "candidate=%s warp=%.2f loglik=%.1f jacobian=%.1f%s",
			                  base_name(req->model_paths[w->jobs[k].model_index]), w->jobs[k].warp,
			                  k == w->best ? w->first_total : w->jobs[k].res.total, w->jac[k],
			                  compared);
		}
	}
}

/* A forced alignment whose silences at the two ends hold most of a long
 * take: one line saying how little of it the transcript covers. */
static void report_coverage(const struct align_work *w, const struct job *j)
{
	const struct align_result *r = &j->res;
	if (r->count < 2 || w->duration <= 0)
		return;
	double half = 0.5 * (j->cfg.window - j->cfg.shift);
	bool lead = align_edge_silence(r->segs[0].name, false), trail = align_edge_silence(r->segs[r->count - 1].name, true);
	double from = lead ? (r->segs[1].first * (double)j->cfg.shift + half) / j->cfg.rate : 0;
	double to = trail ? (r->segs[r->count - 1].first * (double)j->cfg.shift + half) / j->cfg.rate : w->duration;
	double silence = w->duration - (to - from);
	if (silence > ALIGN_EDGE_SILENCE_MIN && silence > ALIGN_EDGE_SILENCE_FRACTION * w->duration)
		warn("the transcript covers %.2f %% of the audio (%.3f to %.3f s of %.3f s), the rest is labelled as silence:"
		     " check that the transcript is all that is said", 100 * (to - from) / w->duration, from, to, w->duration);
}

/* Report, 2: the warnings on stderr (fallback, badly scoring phones, a
 * transcript that covers little of the take) and with --timing the CPU
 * time of each step. */
static void report_warnings(const struct align_request *req, const struct align_work *w)
{
	const struct job *j = &w->jobs[w->best];
	if (j->res.fallback && !req->free_mode)
		warn("no Viterbi path within the widest beam: phones spread evenly over the speech (check the transcript)");
	if (!req->free_mode && !j->res.fallback)
		report_coverage(w, j);
	if (!req->quiet && !req->free_mode)
		report_bad(&j->res, &j->cfg);
}

static void report_timing(const struct align_request *req, const struct align_work *w)
{
	if (!req->timing)
		return;
	double duration = w->duration;
	double before = req->load_seconds + w->t_audio + w->t_net;   /* between the text and the features */
	fprintf(stderr, "%s: timing: audio %.3f s, CPU: transcript %.2f ms, models %.2f ms, network %.2f ms, audio read %.2f ms,"
	        " features %.2f ms, search %.2f ms (%zu decodings, %.3f ms per second of audio per decoding), adaptation %.2f ms,"
	        " back-pointers %.1f MB\n",
	        progname(), duration, 1e3 * (w->t_text - w->t0), 1e3 * req->load_seconds, 1e3 * w->t_net,
	        1e3 * w->t_audio, 1e3 * (w->t_feat - w->t_text - before), 1e3 * (w->t_search - w->t_feat), w->njobs,
	        1e3 * (w->t_search - w->t_text - before) / (duration > 0 ? duration : 1) / (double)w->njobs,
	        1e3 * (w->t_adapt - w->t_adapt0), w->jobs[w->best].res.peak_bytes / 1e6);
}

static void align_work_free(const struct align_request *req, struct align_work *w)
{
	free(w->jac);
	free(w->cmp);
	for (size_t k = 0; k < w->njobs; k++) {
		mfcc_features_free(&w->jobs[k].feat);
		align_result_free(&w->jobs[k].res);
	}
	free(w->jobs);
	for (size_t m = 0; m < req->nmodels; m++)
		model_phones_free(&w->mp[m]);
	free(w->mp);
	pron_free(&w->pron);
	for (size_t m = 0; w->nets && m < req->nmodels; m++)
		free_net_free(w->nets[m]);
	free(w->nets);
	phone_grammar_free(&w->grammar);
	for (size_t m = 0; w->energy && m < req->nmodels; m++)
		free(w->energy[m]);
	free(w->energy);
	for (size_t m = 0; w->spans && m < req->nmodels; m++)
		speech_span_free(&w->spans[m]);
	free(w->spans);
}

void align_request_run(struct align_request *req, struct phone_seq *seq)
{
	struct align_work w = { 0 };
	prepare_phones(req, &w);
	prepare_jobs(req, &w);
	run_jobs(&w);
	choose_winner(req, &w);
	report_warnings(req, &w);
	report_sequence(req, &w, seq);
	report_timing(req, &w);
	align_work_free(req, &w);
}

void align_request_free(struct align_request *req)
{
	for (size_t i = 0; i < req->nmodels && req->models; i++)
		hmm_free(&req->models[i]);
	free(req->models);
	free(req->model_paths);
	free(req->default_model);
	for (size_t i = 0; i < req->nowned; i++)
		free(req->owned_paths[i]);
	free(req->owned_paths);
	memset(req, 0, sizeof *req);
}
