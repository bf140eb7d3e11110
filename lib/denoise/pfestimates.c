/* pfestimates.c - write and read iface-denoise-estimates 1 (see
 * pfestimates.h): three header lines, then one line per frame: its start
 * in seconds and 3 x PF_BANDS numbers (observed, noise, clean). */
#include "denoise/pfestimates.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "denoise/pfdenoise.h"
#include "util/die.h"
#include "util/output.h"

static const char magic[] = "# iface-denoise-estimates 1";

void pf_estimates_write(const struct pf_estimates *est, const char *path)
{
	struct output out;
	output_open(&out, path);
	fprintf(out.mem, "%s\n# frames=%zu bands=%d hop=%.3f frame=%.3f unit=ln(mel band power)\n"
	        "# columns: start_s observed[%d] noise[%d] clean[%d]\n",
	        magic, est->nframes, PF_BANDS, (double)PF_HOP / PF_RATE, (double)PF_FRAME / PF_RATE,
	        PF_BANDS, PF_BANDS, PF_BANDS);
	const float *cols[3] = { est->observed, est->noise, est->clean };
	for (size_t t = 0; t < est->nframes; t++) {
		/* frame t covers samples [t hop - (frame - hop), t hop + hop) */
		fprintf(out.mem, "%.3f", ((double)t * PF_HOP - (PF_FRAME - PF_HOP)) / PF_RATE);
		for (int c = 0; c < 3; c++)
			for (int d = 0; d < PF_BANDS; d++)
				fprintf(out.mem, " %.3f", cols[c][t * PF_BANDS + d]);
		fputc('\n', out.mem);
	}
	output_commit(&out);
}

void pf_estimates_read(struct pf_estimates *est, const char *path)
{
	memset(est, 0, sizeof *est);
	FILE *f = fopen(path, "r");
	if (!f)
		die_input(path, 0, "%s", strerror(errno));
	char *line = NULL;
	size_t cap = 0, room = 0;
	long lineno = 0;
	while (getline(&line, &cap, f) != -1) {
		lineno++;
		if (lineno == 1 && strncmp(line, magic, sizeof magic - 1) != 0)
			die_input(path, lineno, "not an iface-denoise-estimates 1 file");
		if (line[0] == '#')
			continue;
		if (est->nframes == room) {
			room = room ? 2 * room : 1024;
			est->observed = xrealloc(est->observed, sizeof(float) * PF_BANDS * room);
			est->noise = xrealloc(est->noise, sizeof(float) * PF_BANDS * room);
			est->clean = xrealloc(est->clean, sizeof(float) * PF_BANDS * room);
		}
		float *cols[3] = { est->observed, est->noise, est->clean };
		char *p = line, *end;
		strtod(p, &end);
		if (end == p)
			die_input(path, lineno, "no frame time");
		for (int c = 0; c < 3; c++)
			for (int d = 0; d < PF_BANDS; d++) {
				p = end;
				double v = strtod(p, &end);
				if (end == p)
					die_input(path, lineno, "%d numbers after the time, want %d", c * PF_BANDS + d, 3 * PF_BANDS);
				cols[c][est->nframes * PF_BANDS + (size_t)d] = (float)v;
			}
		while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r')
			end++;
		if (*end)
			die_input(path, lineno, "more than %d numbers after the time", 3 * PF_BANDS);
		est->nframes++;
	}
	if (lineno == 0)
		die_input(path, 0, "empty");
	free(line);
	fclose(f);
}

void pf_estimates_free(struct pf_estimates *est)
{
	free(est->observed);
	free(est->noise);
	free(est->clean);
	memset(est, 0, sizeof *est);
}
