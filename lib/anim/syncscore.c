/* syncscore.c - vowel-onset sync accuracy (see syncscore.h). */
#include "anim/syncscore.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"

bool sync_is_vowel(const char *p)
{
	return p[0] && strchr("aiueo", p[0]) && (p[1] == 0 || (p[1] == ':' && p[2] == 0));
}

static size_t vowels_of(const struct phone_seq *s, const struct phone **out)
{
	size_t n = 0;
	for (size_t i = 0; i < s->count; i++)
		if (sync_is_vowel(s->phones[i].name))
			out[n++] = &s->phones[i];
	return n;
}

/* the vowel's quality without length: "o:" and "o" match */
static bool same_vowel(const struct phone *a, const struct phone *b) { return a->name[0] == b->name[0]; }

static bool in_window(double err_ms)
{
	/* times have 3 decimals: a hair of tolerance for binary rounding */
	return err_ms >= -SYNC_LEAD_MS - 1e-6 && err_ms <= SYNC_LAG_MS + 1e-6;
}

/* The phone before p in seq, or "-" at its start. */
static const char *phone_before(const struct phone_seq *seq, const struct phone *p)
{
	return p > seq->phones ? p[-1].name : "-";
}

/* One edit of the paper's alignment as a line of sync_score's errors
 * output (syncscore.h); ri, ej: the reference and estimated vowel, NULL
 * for a deletion's or an insertion's missing side. */
static void print_edit(FILE *out, char op, const struct phone_seq *ref, const struct phone *ri,
                       const struct phone_seq *est, const struct phone *ej)
{
	if (ri) fprintf(out, "%c %.3f ", op, ri->start); else fprintf(out, "%c - ", op);
	if (ej) fprintf(out, "%.3f ", ej->start); else fputs("- ", out);
	if (ri && ej) fprintf(out, "%+.1f ", 1000.0 * (ej->start - ri->start)); else fputs("- ", out);
	fprintf(out, "%s %s %s %s\n", ri ? ri->name : "-", ej ? ej->name : "-", ri ? phone_before(ref, ri) : "-",
	        ej ? phone_before(est, ej) : "-");
}

/* The paper's errors (syncscore.h): a minimum-cost edit alignment of the
 * vowel sequences, a pair costing 0 when its vowel and onset are right;
 * each edit printed on errors when it is not NULL. */
static void count_errors(const struct phone **r, size_t nr, const struct phone **e, size_t ne, struct sync_stats *acc,
                         const struct phone_seq *ref, const struct phone_seq *est, FILE *errors)
{
	size_t W = ne + 1;
	unsigned *C = xmalloc(sizeof *C * (nr + 1) * W);
	for (size_t i = 0; i <= nr; i++) C[i * W] = (unsigned)i;
	for (size_t j = 0; j <= ne; j++) C[j] = (unsigned)j;
	for (size_t i = 1; i <= nr; i++)
		for (size_t j = 1; j <= ne; j++) {
			bool right = same_vowel(r[i - 1], e[j - 1]) && in_window(1000.0 * (e[j - 1]->start - r[i - 1]->start));
			unsigned best = C[(i - 1) * W + j - 1] + !right;
			if (C[(i - 1) * W + j] + 1 < best) best = C[(i - 1) * W + j] + 1;
			if (C[i * W + j - 1] + 1 < best) best = C[i * W + j - 1] + 1;
			C[i * W + j] = best;
		}
	/* the traceback, its edits kept (last first) for the errors output:
	 * op C S D I, and the reference and estimated vowel of each */
	struct edit { char op; size_t i, j; } *ed = xmalloc(sizeof *ed * (nr + ne + 1));
	size_t ned = 0, i = nr, j = ne;
	while (i > 0 || j > 0) {
		if (i > 0 && j > 0) {
			bool right = same_vowel(r[i - 1], e[j - 1]) && in_window(1000.0 * (e[j - 1]->start - r[i - 1]->start));
			if (C[i * W + j] == C[(i - 1) * W + j - 1] + !right) {
				acc->subs += !right;
				ed[ned++] = (struct edit){ right ? 'C' : 'S', i - 1, j - 1 };
				i--, j--;
				continue;
			}
		}
		if (i > 0 && C[i * W + j] == C[(i - 1) * W + j] + 1) {
			acc->dels++;
			ed[ned++] = (struct edit){ 'D', i - 1, 0 };
			i--;
		} else {
			acc->ins++;
			ed[ned++] = (struct edit){ 'I', 0, j - 1 };
			j--;
		}
	}
	for (size_t k = ned; errors && k-- > 0;)
		print_edit(errors, ed[k].op, ref, ed[k].op == 'I' ? NULL : r[ed[k].i], est, ed[k].op == 'D' ? NULL : e[ed[k].j]);
	free(ed);
	free(C);
}

void sync_score(const struct phone_seq *ref, const struct phone_seq *est, struct sync_stats *acc, FILE *detail,
                FILE *errors)
{
	const struct phone **r = xmalloc(sizeof *r * (ref->count + 1)), **e = xmalloc(sizeof *e * (est->count + 1));
	size_t nr = vowels_of(ref, r), ne = vowels_of(est, e);
	/* longest common subsequence of the vowel qualities */
	size_t W = ne + 1;
	unsigned *L = xcalloc((nr + 1) * W, sizeof *L);
	for (size_t i = nr; i-- > 0;)
		for (size_t j = ne; j-- > 0;)
			L[i * W + j] = same_vowel(r[i], e[j]) ? L[(i + 1) * W + j + 1] + 1
			             : (L[(i + 1) * W + j] > L[i * W + j + 1] ? L[(i + 1) * W + j] : L[i * W + j + 1]);
	size_t i = 0, j = 0;
	while (i < nr) {
		if (j < ne && same_vowel(r[i], e[j]) && L[i * W + j] == L[(i + 1) * W + j + 1] + 1) {
			double err = 1000.0 * (e[j]->start - r[i]->start);
			acc->matched++;
			acc->sum_abs_ms += fabs(err);
			if (in_window(err)) acc->correct++;
			if (fabs(err) <= SYNC_TIGHT_MS + 1e-6) acc->tight++;
			if (detail) fprintf(detail, "%.3f %.3f %+.1f %s\n", r[i]->start, e[j]->start, err, r[i]->name);
			i++, j++;
		} else if (j < ne && L[i * W + j + 1] >= L[(i + 1) * W + j]) {
			j++;
		} else {
			if (detail) fprintf(detail, "%.3f - - %s\n", r[i]->start, r[i]->name);
			i++;
		}
	}
	acc->vowels += nr;
	count_errors(r, nr, e, ne, acc, ref, est, errors);
	free(L);
	free(r);
	free(e);
}

double sync_correct_pct(const struct sync_stats *s) { return s->vowels ? 100.0 * s->correct / s->vowels : 0; }
double sync_tight_pct(const struct sync_stats *s) { return s->vowels ? 100.0 * s->tight / s->vowels : 0; }
double sync_accuracy_pct(const struct sync_stats *s)
{
	return s->vowels ? 100.0 * ((double)s->vowels - (double)(s->subs + s->dels + s->ins)) / s->vowels : 0;
}
double sync_mae_ms(const struct sync_stats *s) { return s->matched ? s->sum_abs_ms / s->matched : 0; }
