/* pron.h - a pronunciation: the sequence of phones (and optional pauses)
 * that a transcript becomes, and the phone sets it can be in.  Built by the
 * readers of g2p.h (text, phone strings), kana.h (kana) and cmudict.h
 * (English words); read by the aligner's grammar.
 */
#ifndef IFACE_PRON_H
#define IFACE_PRON_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

struct pron_unit { char phone[16]; };   /* a phone of the set, or "|" = optional pause */
struct pron { struct pron_unit *units; size_t count, cap; };

/* The phone sets a pron can be in. */
enum phone_set {
	PHONESET_JULIUS,    /* a i u e o a: ... N q k s t ... (the Julius Japanese models) */
	PHONESET_ARPABET,   /* AA AE AH ... ZH without stress (CMUdict, pocketsphinx en-us) */
};

void pron_free(struct pron *p);

/* Append one phone ("|" for a pause: never first, never two in a row). */
void pron_add(struct pron *p, const char *phone);
/* Drop a pause at the end, if any. */
void pron_trim(struct pron *p);
/* True when name is a phone of the set (not "|"). */
bool phone_valid(const char *name, enum phone_set set);
/* The ARPAbet stand-in for a glottal stop (q before a vowel, a pause or the
 * end in the Japanese-to-English map): the English model's silence;
 * phone_valid accepts it in the ARPAbet set, so the map's output reads back. */
#define PHONE_EN_GLOTTAL_STOP "SIL"
/* The phones of a set, space-separated, for messages and --help. */
const char *phone_set_list(enum phone_set set);
/* Write the units separated by single spaces (no newline). */
void pron_print(const struct pron *p, FILE *f);

#endif
