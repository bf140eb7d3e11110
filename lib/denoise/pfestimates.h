/* pfestimates.h - the particle filter's per-frame estimates as a stream
 * (iface-denoise --estimates; the format is in man/iface-denoise.1), for
 * measuring the noise tracking (scripts/tracking-error.c). */
#ifndef IFACE_PFESTIMATES_H
#define IFACE_PFESTIMATES_H

#include <stddef.h>

/* What the gain is formed from, per frame t: the observed log-mel spectrum
 * y, the noise estimate n^ and the clean estimate x^, PF_BANDS values each
 * (natural log of mel band power; frame t is STFT frame t of the denoiser's
 * front end). */
struct pf_estimates {
	size_t nframes;
	float *observed, *noise, *clean;
};

/* est as text (iface-denoise-estimates 1), written atomically to path
 * ("-": standard output). */
void pf_estimates_write(const struct pf_estimates *est, const char *path);
/* Read such a file; dies with one line (file:line: what) on a malformed one. */
void pf_estimates_read(struct pf_estimates *est, const char *path);
void pf_estimates_free(struct pf_estimates *est);

#endif
