/* yomi.c - readings of numbers, Latin letters and symbols (see yomi.h).
 *
 * Numbers: groups of four digits with マン, オク, チョー; in a group セン,
 * ヒャク, ジュー with the usual sound changes (サンゼン, ハッセン, サンビャク,
 * ロッピャク, ハッピャク; イッチョー, ハッチョー, ジュッチョー); 4 is ヨン, 7
 * ナナ, 9 キュー, 0 ゼロ.  Counter sound changes (一本 イッポン) are not made:
 * the number is read on its own.
 */
#include "yomi.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "die.h"
#include "utf8.h"

static const char *const digit_name[10] = {
	"ゼロ", "イチ", "ニ", "サン", "ヨン", "ゴ", "ロク", "ナナ", "ハチ", "キュー",
};

int yomi_digit(uint32_t cp)
{
	if (cp >= '0' && cp <= '9')
		return (int)(cp - '0');
	if (cp >= 0xff10 && cp <= 0xff19)
		return (int)(cp - 0xff10);
	return -1;
}

/* Digits at s: their count in characters, *bytes their length. */
static size_t digits_at(const char *s, size_t len, size_t *bytes)
{
	size_t n = 0, i = 0, step;
	uint32_t cp;
	while (i < len && (step = utf8_decode(s + i, len - i, &cp)) && yomi_digit(cp) >= 0) {
		i += step;
		n++;
	}
	*bytes = i;
	return n;
}

/* A separator (, or . and their full-width forms) at s: its length or 0. */
static size_t separator_at(const char *s, size_t len, uint32_t ascii)
{
	uint32_t cp;
	size_t step = utf8_decode(s, len, &cp);
	return step && (cp == ascii || cp == ascii + 0xfee0) ? step : 0;
}

size_t yomi_number_length(const char *s, size_t len)
{
	size_t i, b, sep;
	if (digits_at(s, len, &i) == 0)
		return 0;
	/* ",ddd" groups: exactly three digits each */
	while ((sep = separator_at(s + i, len - i, ',')) &&
	       digits_at(s + i + sep, len - i - sep, &b) == 3)
		i += sep + b;
	if ((sep = separator_at(s + i, len - i, '.')) &&
	    digits_at(s + i + sep, len - i - sep, &b) > 0)
		i += sep + b;
	return i;
}

/* One group of four digits (1..9999); before_cho makes the sound changes
 * that チョー asks for. */
static void read_group(FILE *f, int n, bool before_cho)
{
	int th = n / 1000, hu = n / 100 % 10, te = n / 10 % 10, on = n % 10;
	static const char *const sen[10] = { "", "セン", "ニセン", "サンゼン", "ヨンセン",
		"ゴセン", "ロクセン", "ナナセン", "ハッセン", "キューセン" };
	static const char *const hyaku[10] = { "", "ヒャク", "ニヒャク", "サンビャク",
		"ヨンヒャク", "ゴヒャク", "ロッピャク", "ナナヒャク", "ハッピャク", "キューヒャク" };
	fputs(sen[th], f);
	fputs(hyaku[hu], f);
	if (te) {
		if (te > 1)
			fputs(digit_name[te], f);
		fputs(before_cho && on == 0 ? "ジュッ" : "ジュー", f);
	}
	if (on)
		fputs(before_cho && on == 1 ? "イッ" : before_cho && on == 8 ? "ハッ" : digit_name[on], f);
}

/* An integer given as its decimal digits (no leading zero, at most 16). */
static void read_integer(FILE *f, const char *digits)
{
	static const char *const unit[4] = { "チョー", "オク", "マン", "" };
	size_t n = strlen(digits);
	char padded[17];
	if (n == 1 && digits[0] == '0') {
		fputs(digit_name[0], f);
		return;
	}
	memset(padded, '0', 16);
	memcpy(padded + 16 - n, digits, n);
	for (int g = 0; g < 4; g++) {
		int v = 0;
		for (int k = 0; k < 4; k++)
			v = v * 10 + (padded[4 * g + k] - '0');
		if (v) {
			read_group(f, v, g == 0);
			fputs(unit[g], f);
		}
	}
}

static void read_digit_by_digit(FILE *f, const char *digits)
{
	for (const char *d = digits; *d; d++)
		fputs(digit_name[*d - '0'], f);
}

char *yomi_number(const char *s, size_t len)
{
	char *intpart = xmalloc(len + 1), *frac = xmalloc(len + 1);
	size_t ni = 0, nf = 0;
	bool in_frac = false;
	for (size_t i = 0; i < len;) {
		uint32_t cp;
		size_t step = utf8_decode(s + i, len - i, &cp);
		int d = yomi_digit(cp);
		if (d >= 0) {
			if (in_frac)
				frac[nf++] = (char)('0' + d);
			else
				intpart[ni++] = (char)('0' + d);
		} else if (cp == '.' || cp == 0xff0e) {
			in_frac = true;
		}
		i += step ? step : 1;
	}
	intpart[ni] = frac[nf] = '\0';

	char *out = NULL;
	size_t size = 0;
	FILE *f = open_memstream(&out, &size);
	if (!f)
		die_errno("open_memstream");
	if (ni > 16 || (ni > 1 && intpart[0] == '0'))
		read_digit_by_digit(f, intpart);
	else
		read_integer(f, intpart);
	if (nf) {
		fputs("テン", f);
		read_digit_by_digit(f, frac);
	}
	fclose(f);
	free(intpart);
	free(frac);
	return out;
}

char *yomi_kanji_number(const char *s, size_t len)
{
	static const char numerals[] = "〇一二三四五六七八九";
	unsigned long long total = 0, section = 0;
	long long cur = -1;
	bool any_unit = false;
	size_t count = 0;
	char digits[32];
	size_t nd = 0;
	for (size_t i = 0; i < len; count++) {
		uint32_t cp;
		size_t step = utf8_decode(s + i, len - i, &cp);
		const char *hit;
		char one[5] = { 0 };
		if (!step)
			return NULL;
		memcpy(one, s + i, step);
		i += step;
		if (step == 3 && (hit = strstr(numerals, one)) && (hit - numerals) % 3 == 0) {
			int d = (int)((hit - numerals) / 3);
			if (nd < sizeof digits - 1)
				digits[nd++] = (char)('0' + d);
			cur = cur < 0 ? d : cur * 10 + d;
			if (cur > 9999)
				return NULL;
		} else if (cp == 0x5341 || cp == 0x767e || cp == 0x5343) {   /* 十 百 千 */
			unsigned u = cp == 0x5341 ? 10 : cp == 0x767e ? 100 : 1000;
			section += (unsigned long long)(cur < 0 ? 1 : cur) * u;
			cur = -1;
			any_unit = true;
		} else if (cp == 0x4e07 || cp == 0x5104 || cp == 0x5146) {   /* 万 億 兆 */
			unsigned long long u = cp == 0x4e07 ? 10000ULL : cp == 0x5104 ? 100000000ULL
				: 1000000000000ULL;
			section += (unsigned long long)(cur < 0 ? 0 : cur);
			if (section == 0)
				section = 1;
			if (section > 9999)
				return NULL;
			total += section * u;
			section = 0;
			cur = -1;
			any_unit = true;
		} else {
			return NULL;
		}
	}
	if (count == 0)
		return NULL;
	digits[nd] = '\0';
	if (!any_unit)   /* 二〇二六: positional digits */
		return yomi_number(digits, nd);
	total += section + (unsigned long long)(cur < 0 ? 0 : cur);
	if (total >= 10000000000000000ULL)
		return NULL;
	snprintf(digits, sizeof digits, "%llu", total);
	return yomi_number(digits, strlen(digits));
}

const char *yomi_letter(uint32_t cp)
{
	static const char *const names[26] = {
		"エー", "ビー", "シー", "ディー", "イー", "エフ", "ジー", "エイチ", "アイ",
		"ジェー", "ケー", "エル", "エム", "エヌ", "オー", "ピー", "キュー", "アール",
		"エス", "ティー", "ユー", "ブイ", "ダブリュー", "エックス", "ワイ", "ゼット",
	};
	if (cp >= 0xff21 && cp <= 0xff5a)
		cp -= 0xfee0;                   /* full-width -> ASCII */
	if (cp >= 'a' && cp <= 'z')
		cp -= 'a' - 'A';
	return cp >= 'A' && cp <= 'Z' ? names[cp - 'A'] : NULL;
}

const char *yomi_symbol(uint32_t cp)
{
	if (cp >= 0xff01 && cp <= 0xff5e)
		cp -= 0xfee0;
	switch (cp) {
	case '%': return "パーセント";
	case '&': return "アンド";
	case '+': return "プラス";
	case '=': return "イコール";
	case '@': return "アット";
	default: return NULL;
	}
}
