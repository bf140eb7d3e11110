/* kana.h - our kana-to-phoneme rules: hiragana, katakana (full and
 * half-width), the long-vowel mark, iteration marks and sound marks into the
 * phone set of the Julius Japanese models.  The rules, and why, are listed
 * in kana.c and man/iface-g2p.1.
 */
#ifndef IFACE_KANA_H
#define IFACE_KANA_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "text/pron.h"

/* True for the characters kana_to_pron reads: hiragana, katakana,
 * half-width katakana, ー, ゝゞヽヾ, ゛゜ and the combining sound marks. */
bool kana_is_kana(uint32_t cp);

/* Half-width katakana (U+FF66..U+FF9D) widened; any other cp unchanged. */
uint32_t kana_widen(uint32_t cp);
/* 1 for a voicing mark (゛, combining U+3099, half-width ﾞ), 2 for a
 * semi-voicing mark (゜ U+309A ﾟ), else 0. */
int kana_sound_mark(uint32_t cp);
/* The kana base with the sound mark applied (か+゛ が, は+゜ ぱ, う+゛ ゔ,
 * hiragana or katakana), or 0 when that kana takes no such mark. */
uint32_t kana_compose(uint32_t base, uint32_t mark);

/* Read utf8 (len bytes: kana as kana_is_kana accepts, and '|' for an
 * optional pause) and append its phones to out.  Returns len when all was
 * read, else the byte offset of the first character that is not kana
 * (nothing is appended then). */
size_t kana_to_pron(struct pron *out, const char *utf8, size_t len);

/* Write a kanji word's pronunciation (katakana from MeCab) to f with
 * Sino-Japanese えい made long: a mora in e followed by イ becomes e + ー
 * (先生 センセイ -> センセー, 映画 エイガ -> エーガ), which is how the words are
 * said and how the acoustic models' long e: was trained; IPADIC writes ー for
 * おう (王 オー) but not for えい. */
void kana_put_sino(FILE *f, const char *s, size_t len);

#endif
