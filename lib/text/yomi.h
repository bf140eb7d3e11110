/* yomi.h - how Japanese reads what is not kana or kanji: numbers written in
 * digits (ASCII or full-width, with thousands separators and a decimal
 * point) or in kanji numerals, Latin letters (by their Japanese letter
 * names) and a few symbols.  Readings are katakana for kana.h.
 */
#ifndef IFACE_YOMI_H
#define IFACE_YOMI_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* The value of a digit character (0-9 ASCII or full-width), or -1. */
int yomi_digit(uint32_t cp);
/* The length in bytes of the number that starts at s (digits, then groups
 * ",ddd" and a fraction ".d..." when they are there: both ASCII and
 * full-width separators); 0 when s does not start with a digit. */
size_t yomi_number_length(const char *s, size_t len);
/* The reading of such a number (malloc'd katakana): 1500 セン ゴヒャク,
 * 3.14 サン テン イチ ヨン, 007 ゼロ ゼロ ナナ (a leading zero or more than 16
 * digits: digit by digit). */
char *yomi_number(const char *s, size_t len);
/* Kanji numerals (〇一二三四五六七八九十百千万億兆, and 零 両 壱 弐 参 拾
 * not): the reading of the whole string, or NULL when s is not one. */
char *yomi_kanji_number(const char *s, size_t len);
/* The decimal digits (ASCII, NUL-terminated, at most 16) of an integer
 * written in digits (ASCII or full-width, ",ddd" groups allowed) or in
 * kanji numerals; false for anything else (a fraction, a leading zero, more
 * than 16 digits). */
bool yomi_integer_digits(const char *s, size_t len, char digits[17]);
/* The reading of an integer (digits as above) together with the counter
 * word that follows it (counter: clen bytes, MeCab's token), for the
 * counters whose sound changes we know (the table in yomi.c: 一本 イッポン,
 * 三本 サンボン, 六分 ロップン, 三階 サンガイ, 二十歳 ハタチ, 一人 ヒトリ, 二日
 * フツカ, 二日間 フツカカン, 四月 シガツ, 九時 クジ, 四年 ヨネン ...).  NULL
 * for another word. */
char *yomi_counted(const char *digits, const char *counter, size_t clen);
/* The Japanese name of a Latin letter (ASCII or full-width, either case):
 * A エー, B ビー, ... Z ゼット; NULL for anything else. */
const char *yomi_letter(uint32_t cp);
/* The reading of a symbol said as a word (% パーセント, & アンド, + プラス,
 * = イコール, @ アット; ASCII or full-width), or NULL. */
const char *yomi_symbol(uint32_t cp);

#endif
