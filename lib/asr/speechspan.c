/* speechspan.c - the line's span from the take's level envelope, and the
 * phone cost outside it (speechspan.h). */
#include "asr/speechspan.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/sortnum.h"

void speech_span_options_default(struct speech_span_options *opt)
{
	opt->weight = SPEECH_SPAN_WEIGHT;
	opt->level = SPEECH_SPAN_LEVEL;
	opt->smooth = SPEECH_SPAN_SMOOTH;
	opt->min_contrast = SPEECH_SPAN_MIN_CONTRAST;
	opt->lead_margin = SPEECH_SPAN_LEAD_MARGIN;
	opt->tail_margin = SPEECH_SPAN_TAIL_MARGIN;
	opt->ramp = SPEECH_SPAN_RAMP;
	opt->end_weight = SPEECH_SPAN_END_WEIGHT;
	opt->end_level = SPEECH_SPAN_END_LEVEL;
}

/* Step 1: env[t] = log of the mean power of frames [t - smooth, t + smooth]
 * (powers relative to the loudest frame, so that exp cannot overflow). */
static void envelope(const float *energy, size_t nframes, int smooth, float *env)
{
	float top = energy[0];
	for (size_t t = 1; t < nframes; t++)
		if (energy[t] > top)
			top = energy[t];
	double *power = xmalloc(sizeof(double) * nframes);
	for (size_t t = 0; t < nframes; t++)
		power[t] = exp((double)energy[t] - top);
	size_t w = smooth > 0 ? (size_t)smooth : 0;
	double sum = 0;
	size_t lo = 0, hi = 0;   /* sum = power[lo .. hi) */
	for (size_t t = 0; t < nframes; t++) {
		size_t want_lo = t > w ? t - w : 0, want_hi = t + w + 1 < nframes ? t + w + 1 : nframes;
		while (hi < want_hi)
			sum += power[hi++];
		while (lo < want_lo)
			sum -= power[lo++];
		double mean = sum / (double)(hi - lo);
		env[t] = (float)(log(mean > 1e-300 ? mean : 1e-300) + top);
	}
	free(power);
}

static float quantile(const float *sorted, size_t n, double q)
{
	size_t i = (size_t)(q * (double)(n - 1) + 0.5);
	return sorted[i < n ? i : n - 1];
}

/* Step 3: the runs of loud frames (env >= threshold; runs less than gap
 * frames apart merged into one), each with its loudness over the
 * threshold (the sum of env - threshold); *nruns of them, to be freed. */
struct loud_run { size_t from, to; double mass; };

static struct loud_run *loud_runs(const float *env, size_t nframes, double threshold, size_t gap, size_t *nruns)
{
	struct loud_run *runs = NULL;
	size_t n = 0, cap = 0;
	for (size_t t = 0; t < nframes; t++) {
		if (env[t] < threshold)
			continue;
		if (n == 0 || t > runs[n - 1].to + gap) {
			GROW(runs, cap, n + 1);
			runs[n++] = (struct loud_run){ t, t, 0 };
		}
		runs[n - 1].to = t;
		runs[n - 1].mass += env[t] - threshold;
	}
	*nruns = n;
	return runs;
}

/* The line's core: from the first to the last run with at least
 * SPEECH_SPAN_CORE_SHARE of the loudest run's loudness (its phrases, not
 * the short bursts of babble around them); false without runs. */
static bool core_of(const struct loud_run *runs, size_t n, size_t *from, size_t *to)
{
	double top = 0;
	for (size_t k = 0; k < n; k++)
		top = fmax(top, runs[k].mass);
	bool any = false;
	for (size_t k = 0; k < n; k++)
		if (runs[k].mass >= SPEECH_SPAN_CORE_SHARE * top) {
			if (!any)
				*from = runs[k].from;
			*to = runs[k].to;
			any = true;
		}
	return any;
}

/* Step 4: a frame's distance (frames) outside [from, to], into the cost. */
static float cost_at(double outside, double margin, double ramp, double weight)
{
	if (outside <= margin)
		return 0;
	if (ramp <= 0 || outside >= margin + ramp)
		return (float)weight;
	return (float)(weight * (outside - margin) / ramp);
}

void speech_span_find(const float *energy, size_t nframes, double frame_rate, const struct speech_span_options *opt,
                      struct speech_span *out)
{
	memset(out, 0, sizeof *out);
	if (nframes < SPEECH_SPAN_MIN_FRAMES || opt->weight <= 0 || !(frame_rate > 0))
		return;
	float *env = xmalloc(sizeof(float) * nframes), *sorted = xmalloc(sizeof(float) * nframes);
	envelope(energy, nframes, opt->smooth, env);
	/* the levels leave out digital silence (frames at the take's least
	 * energy: a take padded with zeros), which is no one's noise level */
	float least = energy[0];
	for (size_t t = 1; t < nframes; t++)
		if (energy[t] < least)
			least = energy[t];
	size_t n = 0;
	for (size_t t = 0; t < nframes; t++)
		if (energy[t] > least + SPEECH_SPAN_DIGITAL_SILENCE)
			sorted[n++] = env[t];
	if (n < SPEECH_SPAN_MIN_FRAMES) {
		free(env);
		free(sorted);
		return;
	}
	sort_floats(sorted, n);
	out->noise = quantile(sorted, n, SPEECH_SPAN_NOISE_QUANTILE);
	out->peak = quantile(sorted, n, SPEECH_SPAN_PEAK_QUANTILE);
	free(sorted);
	if (!(out->peak - out->noise >= opt->min_contrast)) {
		free(env);
		return;
	}
	/* the span's level, and the core's (the end silence's cost) */
	double depth = out->peak - SPEECH_SPAN_MAX_DEPTH;
	double level = fmax(out->noise + opt->level * (out->peak - out->noise), depth);
	double end_level = fmax(out->noise + opt->end_level * (out->peak - out->noise), depth);
	size_t gap = (size_t)lround(SPEECH_SPAN_GAP * frame_rate), nspan, ncore, core_from = 0, core_to = 0;
	/* neither is empty: the peak is a frame's envelope, and both levels
	 * are at most the peak */
	struct loud_run *span = loud_runs(env, nframes, level, gap, &nspan);
	struct loud_run *core = loud_runs(env, nframes, end_level, gap, &ncore);
	size_t first = nspan ? span[0].from : 0, last = nspan ? span[nspan - 1].to : 0;
	bool has_core = core_of(core, ncore, &core_from, &core_to);
	free(span);
	free(core);
	out->end_cost = xcalloc(nframes, sizeof(float));
	/* the envelope spreads a loud frame over `smooth` frames either side:
	 * the silence right after the line's last frame is not loud unless
	 * its own energy is */
	for (size_t t = core_from; has_core && t <= core_to; t++)
		if (env[t] >= end_level && energy[t] >= end_level)
			out->end_cost[t] = (float)(opt->end_weight * opt->weight);
	free(env);
	out->found = true;
	out->first = first;
	out->last = last;
	out->core_from = core_from;
	out->core_to = core_to;
	out->cost = xmalloc(sizeof(float) * nframes);
	double lead = opt->lead_margin * frame_rate, tail = opt->tail_margin * frame_rate, ramp = opt->ramp * frame_rate;
	for (size_t t = 0; t < nframes; t++) {
		if (t < first)
			out->cost[t] = cost_at((double)(first - t), lead, ramp, opt->weight);
		else if (t > last)
			out->cost[t] = cost_at((double)(t - last), tail, ramp, opt->weight);
		else
			out->cost[t] = 0;
	}
}

void speech_span_free(struct speech_span *s)
{
	free(s->cost);
	free(s->end_cost);
	memset(s, 0, sizeof *s);
}
