/* g2p.h - transcripts to phone sequences for the aligner: Japanese as people
 * write it (kanji through MeCab + IPADIC pronunciations, kana through our own
 * rules in kana.h, digits, Latin letters, punctuation) or a phone string
 * typed by hand ("-p"), into the phone set of the Julius Japanese models.
 * "|" marks an optional pause (the aligner puts its short-pause model
 * there).  The rules and their reasons are in man/iface-g2p.1.
 */
#ifndef IFACE_G2P_H
#define IFACE_G2P_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "text/pron.h"

/* Japanese text (UTF-8, may hold several lines) to Julius phones, appended
 * to out (which starts zeroed: struct pron p = {0}).  Punctuation, spaces
 * and line breaks give one "|" each run; there is none at the end of what
 * this call adds, and none at its start unless out already held units and
 * the text starts with a pause character.  source_name and first_line (the
 * line number of the text's first line) are for messages: a character that
 * cannot be read dies with "prog: source:line:col: unknown character 'X'"
 * (column in characters, from 1), exit 2. */
void g2p_text(struct pron *out, const char *utf8, const char *source_name, long first_line);

/* A phone string as "-p" takes it: phones separated by blanks, "|" or ","
 * (each an optional pause; "sp" too); "-" after a vowel makes it long
 * (paper Table 4); silB/silE at the ends are accepted and dropped (the
 * aligner adds its own).  Names are checked against the Julius set; an
 * unknown one dies naming it and its column, exit 2. */
void g2p_phones(struct pron *out, const char *spec, const char *source_name);
/* The same for either phone set (ARPAbet: case-insensitive, stress digits
 * dropped). */
void g2p_phones_in(struct pron *out, const char *spec, const char *source_name, enum phone_set set);

/* True for the characters read as an optional pause: blanks, line breaks,
 * punctuation (ASCII, full-width and Japanese). */
bool g2p_is_pause(uint32_t cp);

/* "prog: source:line:col: message" (fmt takes one string), exit 2: the
 * message of every transcript reader. */
_Noreturn void g2p_die_at(const char *source, long line, size_t col, const char *fmt, const char *arg);

/* Seconds MeCab took to start in this process (0 before the first use of
 * g2p_text that needed it): for the aligner's start-up report. */
double g2p_mecab_startup_seconds(void);

#endif
