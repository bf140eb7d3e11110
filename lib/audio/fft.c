/* fft.c - real FFT through KissFFT's kiss_fftr (see fft.h). */
#include "audio/fft.h"

#include <kiss_fftr.h>
#include <string.h>

#include "util/die.h"

_Static_assert(sizeof(kiss_fft_scalar) == sizeof(float), "KissFFT must be built for float");
_Static_assert(sizeof(kiss_fft_cpx) == 2 * sizeof(float), "kiss_fft_cpx must be two floats");

void rfft_init(struct rfft *f, int n)
{
	memset(f, 0, sizeof *f);
	if (n < 4 || n % 2)
		die("rfft: size %d is not even and >= 4", n);
	f->n = n;
	f->cfg = kiss_fftr_alloc(n, 0, NULL, NULL);
	if (!f->cfg)
		die("rfft: cannot plan a %d-point FFT", n);
}

void rfft_free(struct rfft *f)
{
	kiss_fftr_free(f->cfg);
	memset(f, 0, sizeof *f);
}

void rfft_forward(const struct rfft *f, const float *x, float (*out)[2])
{
	kiss_fftr((kiss_fftr_cfg)f->cfg, x, (kiss_fft_cpx *)out);
}
