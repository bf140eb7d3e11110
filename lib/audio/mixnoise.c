/* mixnoise.c - noise at a signal-to-noise ratio (see mixnoise.h). */
#include "audio/mixnoise.h"

#include <math.h>
#include <string.h>

#include "util/die.h"

bool mixnoise_scaled(const struct audio *speech, const struct audio *noise, double snr_db, double offset_seconds,
                     struct audio *added)
{
	memset(added, 0, sizeof *added);
	added->rate = speech->rate;
	added->source_rate = speech->rate;
	added->source_channels = 1;
	added->count = speech->count;
	added->samples = xcalloc(speech->count ? speech->count : 1, sizeof *added->samples);
	if (noise->count == 0 || speech->count == 0)
		return false;
	size_t off = (size_t)(offset_seconds * noise->rate) % noise->count;
	double ps = 0, pn = 0;
	for (size_t k = 0; k < speech->count; k++) {
		double n = noise->samples[(off + k) % noise->count];
		ps += (double)speech->samples[k] * speech->samples[k];
		pn += n * n;
	}
	if (pn <= 0)
		return false;
	double gain = sqrt(ps / pn / pow(10.0, snr_db / 10.0));
	for (size_t k = 0; k < speech->count; k++)
		added->samples[k] = (float)(gain * noise->samples[(off + k) % noise->count]);
	return true;
}

void mixnoise_add(struct audio *speech, struct audio *added, bool fit_16bit)
{
	float peak = 0;
	for (size_t k = 0; k < speech->count; k++) {
		speech->samples[k] += added->samples[k];
		if (fabsf(speech->samples[k]) > peak) peak = fabsf(speech->samples[k]);
	}
	if (!fit_16bit || peak <= 0.999f)
		return;
	for (size_t k = 0; k < speech->count; k++) {
		speech->samples[k] *= 0.999f / peak;
		added->samples[k] *= 0.999f / peak;
	}
}
