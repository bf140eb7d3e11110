/* scripts/mouth-metrics.c - what a viewer sees of a key stream around its
 * silences, for scripts/bench-mouth (built by it against libiface.a):
 *   mouth-metrics [--list] [--fps F] [--lead MS] [--release MS] PHONES KEYS [PHONES KEYS ...]
 * PHONES is the timing of the sound (the alignment the keys were made from,
 * or an independent reference such as espeak-ng's own phoneme times), KEYS
 * a key stream (iface-keys 1).  Silences are the phones of the installed
 * viseme table's "silence" rows; vowels a i u e o (long, devoiced).  Over
 * all pairs, one line of "name=value":
 *   sil_frames, sil_open, sil_max: frames (n/F) inside silences farther
 *     than the release from the sound before and the lead from the sound
 *     after, the mean and the largest mouth opening (sum of the weights)
 *     on them;
 *   onsets, never_closed, closed_first: sounds that follow a silence, how
 *     many of them had no closed mouth before them in that silence, and
 *     how many start closed (b m p N: the mouth opens at a later key);
 *   lead_p10/p50/p90/min/max (ms): for the others, sound onset minus mouth
 *     onset, the mouth onset being the last closed key before the first
 *     open key after the silence's start; in_lead: the share within the
 *     lead +- one frame;
 *   vlead_p10/p50/p90 (ms), vwindow: the same for the first vowel after
 *     the silence, and the share inside the sync window (mouth onset minus
 *     vowel onset in [-125, +45] ms);
 *   flickers: one-frame shapes, frames whose shape (the largest weight,
 *     or rest when every weight is below 0.2) differs from both
 *     neighbours' (what a switch layer would show for one frame);
 *   pops: frames whose pose goes out and back within that frame, some
 *     weight more than 0.6 from the mean of the two neighbouring frames'
 *     (keys one frame apart reach 1.0; two frames apart at most 0.5);
 *   seconds: of the frames looked at;
 *   keys, vowel_keys: the keys, and those of vowel phones (and "-").
 * --list first prints each onset, each open silence frame, each one-frame
 * shape and each pop. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "anim/visemes.h"
#include "streams/keys.h"
#include "streams/phonemes.h"
#include "util/cli.h"
#include "util/die.h"

#define SHAPE_VISIBLE 0.2
#define POP 0.6
#define CLOSED 1e-6

static double *leads, *vleads;
static size_t nleads, cap_leads, nvleads, cap_vleads;

static double opening_at(const struct key_seq *k, double t)
{
	double w[MAX_SHAPES], sum = 0;
	keys_at(k, t, w);
	for (int i = 0; i < k->nshapes; i++)
		sum += w[i];
	return sum;
}

static double key_opening(const struct key_seq *k, size_t i)
{
	double sum = 0;
	for (int s = 0; s < k->nshapes; s++)
		sum += k->keys[i].w[s];
	return sum;
}

static bool is_vowel(const char *p)
{
	return strchr("aiueoIU", p[0]) && (!p[1] || (p[1] == ':' && !p[2]));
}

static int cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static double pct(double *v, size_t n, double p)
{
	if (!n)
		return NAN;
	return v[(size_t)fmin((double)n - 1, floor(p * (double)n))];
}

int main(int argc, char **argv)
{
	set_progname(argv[0]);
	double fps = 30, lead = 0.040, release = 0.080;
	bool list = false;
	int a = 1;
	for (; a + 1 < argc && argv[a][0] == '-' && argv[a][1] == '-'; a += 2) {
		if (!strcmp(argv[a], "--list")) {
			list = true;
			a--;
		} else if (!strcmp(argv[a], "--fps"))
			fps = cli_number("--fps", argv[a + 1], 1, 240);
		else if (!strcmp(argv[a], "--lead"))
			lead = cli_number("--lead", argv[a + 1], 0, 1000) / 1000;
		else if (!strcmp(argv[a], "--release"))
			release = cli_number("--release", argv[a + 1], 0, 1000) / 1000;
		else
			die_usage("unknown option %s", argv[a]);
	}
	if (a >= argc || (argc - a) % 2)
		die_usage("usage: mouth-metrics [--list] [--fps F] [--lead MS] [--release MS] PHONES KEYS [PHONES KEYS ...]");
	struct viseme_table table;
	viseme_table_read(&table, NULL);
	double sil_sum = 0, sil_max = 0, seconds = 0;
	long sil_frames = 0, onsets = 0, never_closed = 0, closed_first = 0, flickers = 0, pops = 0, nkeys = 0, vowel_keys = 0;
	for (; a < argc; a += 2) {
		struct phone_seq ph;
		struct key_seq k;
		phonemes_read(&ph, argv[a]);
		keys_read(&k, argv[a + 1]);
		for (size_t i = 0; i < k.count; i++) {
			nkeys++;
			vowel_keys += is_vowel(k.keys[i].phone) || !strcmp(k.keys[i].phone, "-");
		}
		for (size_t p = 0; p < ph.count; p++) {
			const struct viseme_row *r = viseme_lookup(&table, ph.phones[p].name);
			if (!r || r->kind != VISEME_SILENCE)
				continue;
			size_t q = p;
			while (q + 1 < ph.count && (r = viseme_lookup(&table, ph.phones[q + 1].name)) && r->kind == VISEME_SILENCE)
				q++;
			double t0 = ph.phones[p].start, t1 = ph.phones[q].end;
			bool before = p > 0, after = q + 1 < ph.count;
			double from = t0 + (before ? release : 0), to = t1 - (after ? lead : 0);
			for (long n = (long)ceil(from * fps - 1e-9); n / fps <= to + 1e-9; n++) {
				double o = opening_at(&k, n / fps);
				if (list && o > 0.0005)
					printf("open %s frame %ld (%.3f s in the silence %.3f-%.3f): %.3f\n", argv[a], n, n / fps, t0, t1, o);
				sil_sum += o;
				sil_max = fmax(sil_max, o);
				sil_frames++;
			}
			if (after) {
				onsets++;
				/* the first open key after the silence's start, and the
				 * closed key before it */
				size_t j = 0;
				while (j < k.count && (k.keys[j].time <= t0 + 0.5 / fps || key_opening(&k, j) <= CLOSED))
					j++;
				if (j == 0 || j == k.count || key_opening(&k, j - 1) > CLOSED || k.keys[j - 1].time < t0 - 1e-9)
					never_closed++;
				else if (!((r = viseme_lookup(&table, k.keys[j - 1].phone)) && r->kind == VISEME_SILENCE)) {
					/* the first sound is closed (b m p N): the mouth opens
					 * after the sound's onset, at a later key */
					closed_first++;
				} else {
					double tm = k.keys[j - 1].time;
					if (list)
						printf("onset %s %.3f: mouth onset %.3f, lead %.0f ms\n", argv[a], t1, tm, 1000 * (t1 - tm));
					GROW(leads, cap_leads, nleads + 1);
					leads[nleads++] = 1000 * (t1 - tm);
					size_t v = q + 1;
					while (v < ph.count && !is_vowel(ph.phones[v].name) &&
					       !((r = viseme_lookup(&table, ph.phones[v].name)) && r->kind == VISEME_SILENCE))
						v++;
					if (v < ph.count && is_vowel(ph.phones[v].name)) {
						GROW(vleads, cap_vleads, nvleads + 1);
						vleads[nvleads++] = 1000 * (ph.phones[v].start - tm);
					}
				}
			}
			p = q;
		}
		long last = (long)floor(k.keys[k.count - 1].time * fps + 1e-9);
		int prev2 = -2, prev = -2;
		double w[3][MAX_SHAPES];     /* frames n-2, n-1, n */
		for (long n = 0; n <= last; n++) {
			memmove(w[0], w[1], sizeof w[0] * 2);
			keys_at(&k, n / fps, w[2]);
			int label = -1;
			for (int s = 0; s < k.nshapes; s++)
				if (w[2][s] >= SHAPE_VISIBLE && (label < 0 || w[2][s] > w[2][label]))
					label = s;
			if (n >= 2 && prev != prev2 && prev != label) {
				flickers++;
				if (list)
					printf("one-frame shape %s frame %ld: %d %d %d\n", argv[a], n - 1, prev2, prev, label);
			}
			double out = 0;
			for (int s = 0; n >= 2 && s < k.nshapes; s++)
				out = fmax(out, fabs(w[1][s] - 0.5 * (w[0][s] + w[2][s])));
			if (out > POP) {
				pops++;
				if (list)
					printf("pop %s frame %ld: %.2f\n", argv[a], n - 1, out);
			}
			prev2 = prev;
			prev = label;
		}
		seconds += (double)(last + 1) / fps;
		keys_free(&k);
		phonemes_free(&ph);
	}
	qsort(leads, nleads, sizeof *leads, cmp);
	qsort(vleads, nvleads, sizeof *vleads, cmp);
	size_t in_lead = 0, in_window = 0;
	for (size_t i = 0; i < nleads; i++)
		in_lead += fabs(leads[i] - 1000 * lead) <= 1000 / fps + 1e-6;
	for (size_t i = 0; i < nvleads; i++)
		in_window += vleads[i] >= -45 && vleads[i] <= 125;
	printf("sil_frames=%ld sil_open=%.3f sil_max=%.3f onsets=%ld never_closed=%ld closed_first=%ld "
	       "lead_p10=%.0f lead_p50=%.0f lead_p90=%.0f lead_min=%.0f lead_max=%.0f in_lead=%.1f "
	       "vlead_p10=%.0f vlead_p50=%.0f vlead_p90=%.0f vwindow=%.1f vonsets=%zu "
	       "flickers=%ld pops=%ld seconds=%.1f keys=%ld vowel_keys=%ld\n",
	       sil_frames, sil_frames ? sil_sum / (double)sil_frames : 0.0, sil_max, onsets, never_closed, closed_first,
	       pct(leads, nleads, 0.1), pct(leads, nleads, 0.5), pct(leads, nleads, 0.9),
	       nleads ? leads[0] : NAN, nleads ? leads[nleads - 1] : NAN, nleads ? 100.0 * (double)in_lead / (double)nleads : 0.0,
	       pct(vleads, nvleads, 0.1), pct(vleads, nvleads, 0.5), pct(vleads, nvleads, 0.9),
	       nvleads ? 100.0 * (double)in_window / (double)nvleads : 0.0, nvleads,
	       flickers, pops, seconds, nkeys, vowel_keys);
	viseme_table_free(&table);
	free(leads);
	free(vleads);
	return 0;
}
