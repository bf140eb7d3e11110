/* phonemap.c - the Japanese -> English phone map (see phonemap.h).
 *
 * The English model is American English (CMUdict, pocketsphinx en-us), so
 * each Japanese phone takes the English phone that sounds nearest:
 *   a AA, i IY, u UW, e EH, o OW; long vowels the same phone (the HMM's
 *   self-loops take the length; doubling it would put a boundary inside the
 *   vowel), except e: EY, the English vowel closest to a long Japanese e;
 *   k K, g G, s S, z Z, t T, d D, n N, h HH, f F (ふ is bilabial [ɸ], F the
 *   nearest weak fricative), b B, p P, m M, y Y, w W, j JH, ch CH, sh SH,
 *   ts T S;
 *   r D: the Japanese r is a tap [ɾ], which American English has as the
 *   flap in "butter, ladder", and CMUdict writes the flap as T or D, so D's
 *   model has been trained on it (English R is a retroflex approximant with a
 *   very low F3, nothing like [ɾ]);
 *   palatalised consonants are the consonant + Y (ky K Y, gy G Y, ny N Y,
 *   hy HH Y, my M Y, ry D Y, by B Y, py P Y, dy D Y);
 *   N (moraic nasal) takes the place of the next consonant: M before
 *   p b m (and py by my), NG before k g (ky gy), N before the other
 *   consonants, NG before a vowel, y, w, h, a pause or the end (where it is
 *   the uvular [ɴ]);
 *   q (geminate) is the closure or frication of the next consonant: K, G,
 *   T (before t ts ch), D (before d j dy), P, B, S, SH, Z, F, HH; before
 *   anything else (a vowel, a nasal, a pause, the end: a glottal stop) SIL.
 *   "|" stays "|".
 */
#include "text/phonemap.h"

#include <stdlib.h>
#include <string.h>

#include "util/die.h"

static const struct { const char *ja, *en; } map[] = {
	{ "a", "AA" }, { "i", "IY" }, { "u", "UW" }, { "e", "EH" }, { "o", "OW" },
	{ "a:", "AA" }, { "i:", "IY" }, { "u:", "UW" }, { "e:", "EY" }, { "o:", "OW" },
	{ "k", "K" }, { "g", "G" }, { "s", "S" }, { "z", "Z" }, { "t", "T" }, { "d", "D" },
	{ "n", "N" }, { "h", "HH" }, { "f", "F" }, { "b", "B" }, { "p", "P" }, { "m", "M" },
	{ "y", "Y" }, { "w", "W" }, { "r", "D" }, { "j", "JH" }, { "ch", "CH" }, { "sh", "SH" },
	{ "ts", "T S" },
	{ "ky", "K Y" }, { "gy", "G Y" }, { "ny", "N Y" }, { "hy", "HH Y" }, { "my", "M Y" },
	{ "ry", "D Y" }, { "by", "B Y" }, { "py", "P Y" }, { "dy", "D Y" },
	{ "|", "|" },
};

static const char *lookup(const char *ja)
{
	for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
		if (!strcmp(map[i].ja, ja))
			return map[i].en;
	return NULL;
}

static bool in(const char *phone, const char *const *set)
{
	for (; *set; set++)
		if (!strcmp(phone, *set))
			return true;
	return false;
}

/* The English of N before next (NULL at the end). */
static const char *moraic_nasal(const char *next)
{
	static const char *const labial[] = { "p", "b", "m", "py", "by", "my", NULL };
	static const char *const velar[] = { "k", "g", "ky", "gy", NULL };
	static const char *const open[] = { "a", "i", "u", "e", "o", "a:", "i:", "u:", "e:",
		"o:", "y", "w", "h", "hy", "N", "q", "|", NULL };
	if (!next || in(next, open))
		return "NG";
	if (in(next, labial))
		return "M";
	if (in(next, velar))
		return "NG";
	return "N";
}

/* The English of q before next (NULL at the end). */
static const char *geminate(const char *next)
{
	static const struct { const char *next, *en; } closure[] = {
		{ "k", "K" }, { "ky", "K" }, { "g", "G" }, { "gy", "G" },
		{ "t", "T" }, { "ts", "T" }, { "ch", "T" }, { "d", "D" }, { "j", "D" }, { "dy", "D" },
		{ "p", "P" }, { "py", "P" }, { "b", "B" }, { "by", "B" },
		{ "s", "S" }, { "sh", "SH" }, { "z", "Z" }, { "f", "F" }, { "h", "HH" }, { "hy", "HH" },
	};
	for (size_t i = 0; next && i < sizeof closure / sizeof closure[0]; i++)
		if (!strcmp(closure[i].next, next))
			return closure[i].en;
	return PHONE_EN_GLOTTAL_STOP;
}

void phonemap_ja_to_en(const struct pron *ja, struct pron *en, size_t **origin)
{
	size_t first = en->count, cap = 0;
	size_t *orig = NULL;
	for (size_t i = 0; i < ja->count; i++) {
		const char *p = ja->units[i].phone;
		const char *next = i + 1 < ja->count ? ja->units[i + 1].phone : NULL;
		const char *e = !strcmp(p, "N") ? moraic_nasal(next)
		              : !strcmp(p, "q") ? geminate(next) : lookup(p);
		if (!e)
			die("phonemap: '%s' is not a Julius phone", p);
		size_t before = en->count;
		char one[16];
		for (const char *s = e; *s;) {
			size_t n = strcspn(s, " ");
			memcpy(one, s, n);
			one[n] = '\0';
			GROW(en->units, en->cap, en->count + 1);
			strcpy(en->units[en->count++].phone, one);   /* not pron_add: keep every "|" */
			s += n + (s[n] == ' ');
		}
		if (origin) {
			GROW(orig, cap, en->count - first);
			for (size_t k = before; k < en->count; k++)
				orig[k - first] = i;
		}
	}
	if (origin)
		*origin = orig;
}
