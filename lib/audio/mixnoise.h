/* mixnoise.h - noise added to speech at a signal-to-noise ratio: the noisy
 * test material of the benchmarks (iface-mixnoise, scripts/bench-lib.sh's
 * bench_mix).
 *
 * SNR = 10 log10(P_speech / P_noise) over the whole file, P the mean square
 * of the samples; the noise is read from an offset and looped to the
 * speech's length.  For a 16-bit file a mix that would clip is scaled down
 * as a whole, which keeps the SNR.
 */
#ifndef IFACE_MIXNOISE_H
#define IFACE_MIXNOISE_H

#include <stdbool.h>

#include "audio/audio.h"

/* added = what mixing at snr_db adds to speech: noise (at speech's rate)
 * from offset_seconds on, looped to speech's length, scaled to the SNR.
 * False (added silent, speech to be left as it is) where speech or noise
 * is empty or the noise is all zeros. */
bool mixnoise_scaled(const struct audio *speech, const struct audio *noise, double snr_db, double offset_seconds,
                     struct audio *added);
/* speech += added; with fit_16bit, both scaled down as a whole by the same
 * factor where the mix would clip (so that added stays what was added). */
void mixnoise_add(struct audio *speech, struct audio *added, bool fit_16bit);

#endif
