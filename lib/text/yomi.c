/* yomi.c - readings of numbers, Latin letters and symbols (see yomi.h).
 *
 * Numbers: groups of four digits with マン, オク, チョー; in a group セン,
 * ヒャク, ジュー with the usual sound changes (サンゼン, ハッセン, サンビャク,
 * ロッピャク, ハッピャク; イッチョー, ハッチョー, ジュッチョー); 4 is ヨン, 7
 * ナナ, 9 キュー, 0 ゼロ.  A number followed by a counter we know is read
 * with the counter's sound changes (yomi_counted: 一本 イッポン, 三本 サンボン,
 * 二日 フツカ, 四月 シガツ); other counters keep the plain number.
 */
#include "text/yomi.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/utf8.h"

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

/* The value of kanji numerals: false when s is not one.  *positional is set
 * when there is no unit (二〇二六): then digits holds them as written. */
static bool kanji_value(const char *s, size_t len, unsigned long long *value,
                        bool *positional, char digits[32])
{
	static const char numerals[] = "〇一二三四五六七八九";
	unsigned long long total = 0, section = 0;
	long long cur = -1;
	bool any_unit = false;
	size_t count = 0, nd = 0;
	for (size_t i = 0; i < len; count++) {
		uint32_t cp;
		size_t step = utf8_decode(s + i, len - i, &cp);
		const char *hit;
		char one[5] = { 0 };
		if (!step)
			return false;
		memcpy(one, s + i, step);
		i += step;
		if (step == 3 && (hit = strstr(numerals, one)) && (hit - numerals) % 3 == 0) {
			int d = (int)((hit - numerals) / 3);
			if (nd >= 31)
				return false;
			digits[nd++] = (char)('0' + d);
			cur = cur < 0 ? d : cur * 10 + d;
			if (cur > 9999 && any_unit)
				return false;
		} else if (cp == 0x5341 || cp == 0x767e || cp == 0x5343) {   /* 十 百 千 */
			unsigned u = cp == 0x5341 ? 10 : cp == 0x767e ? 100 : 1000;
			if (cur > 9999)
				return false;
			section += (unsigned long long)(cur < 0 ? 1 : cur) * u;
			cur = -1;
			any_unit = true;
		} else if (cp == 0x4e07 || cp == 0x5104 || cp == 0x5146) {   /* 万 億 兆 */
			unsigned long long u = cp == 0x4e07 ? 10000ULL : cp == 0x5104 ? 100000000ULL
				: 1000000000000ULL;
			if (cur > 9999)
				return false;
			section += (unsigned long long)(cur < 0 ? 0 : cur);
			if (section == 0)
				section = 1;
			if (section > 9999)
				return false;
			total += section * u;
			section = 0;
			cur = -1;
			any_unit = true;
		} else {
			return false;
		}
	}
	if (count == 0)
		return false;
	digits[nd] = '\0';
	*positional = !any_unit;
	total += section + (unsigned long long)(cur < 0 ? 0 : cur);
	*value = total;
	return total < 10000000000000000ULL;
}

char *yomi_kanji_number(const char *s, size_t len)
{
	unsigned long long v;
	bool positional;
	char digits[32];
	if (!kanji_value(s, len, &v, &positional, digits))
		return NULL;
	if (positional)   /* 二〇二六: the digits as written */
		return yomi_number(digits, strlen(digits));
	snprintf(digits, sizeof digits, "%llu", v);
	return yomi_number(digits, strlen(digits));
}

bool yomi_integer_digits(const char *s, size_t len, char digits[17])
{
	unsigned long long v;
	bool positional;
	char kd[32];
	size_t n = 0;
	if (len == 0)
		return false;
	if (yomi_number_length(s, len) == len) {
		for (size_t i = 0; i < len;) {
			uint32_t cp;
			size_t step = utf8_decode(s + i, len - i, &cp);
			int d = yomi_digit(cp);
			if (cp == '.' || cp == 0xff0e || n >= 16)
				return false;
			if (d >= 0)
				digits[n++] = (char)('0' + d);
			i += step;
		}
		digits[n] = '\0';
		return n > 0 && !(n > 1 && digits[0] == '0');
	}
	if (!kanji_value(s, len, &v, &positional, kd))
		return false;
	if (positional && strlen(kd) > 1 && kd[0] == '0')
		return false;
	snprintf(digits, 17, "%llu", v);
	return true;
}

/* ---- counters -------------------------------------------------------- */

enum counter_class {
	K_H,        /* h-row counter: 1 6 8 10 100 geminate, p after them, b (or p) after ン */
	K_K,        /* k-row: 1 6 8 10 100 geminate; voiced after ン for some */
	K_S,        /* s/t-row: 1 8 10 100 geminate */
	K_PERSON, K_DAY, K_MONTH, K_HOUR, K_YEAR, K_YEN,
};

static const struct counter {
	const char *surface;
	enum counter_class cls;
	const char *plain, *after_geminate, *after_n;   /* readings of the counter */
} counters[] = {
	{ "本", K_H, "ホン", "ポン", "ボン" },
	{ "杯", K_H, "ハイ", "パイ", "バイ" },
	{ "匹", K_H, "ヒキ", "ピキ", "ビキ" },
	{ "分", K_H, "フン", "プン", "プン" },
	{ "分間", K_H, "フンカン", "プンカン", "プンカン" },
	{ "歩", K_H, "ホ", "ポ", "ポ" },
	{ "泊", K_H, "ハク", "パク", "パク" },
	{ "発", K_H, "ハツ", "パツ", "パツ" },
	{ "回", K_K, "カイ", "カイ", "カイ" },
	{ "個", K_K, "コ", "コ", "コ" },
	{ "階", K_K, "カイ", "カイ", "ガイ" },
	{ "件", K_K, "ケン", "ケン", "ケン" },
	{ "軒", K_K, "ケン", "ケン", "ゲン" },
	{ "ヶ月", K_K, "カゲツ", "カゲツ", "カゲツ" },
	{ "か月", K_K, "カゲツ", "カゲツ", "カゲツ" },
	{ "カ月", K_K, "カゲツ", "カゲツ", "カゲツ" },
	{ "ヵ月", K_K, "カゲツ", "カゲツ", "カゲツ" },
	{ "ヶ所", K_K, "カショ", "カショ", "カショ" },
	{ "か所", K_K, "カショ", "カショ", "カショ" },
	{ "カ所", K_K, "カショ", "カショ", "カショ" },
	{ "ヵ所", K_K, "カショ", "カショ", "カショ" },
	{ "箇所", K_K, "カショ", "カショ", "カショ" },
	{ "曲", K_K, "キョク", "キョク", "キョク" },
	{ "缶", K_K, "カン", "カン", "カン" },
	{ "巻", K_K, "カン", "カン", "カン" },
	{ "歳", K_S, "サイ", "サイ", "サイ" },
	{ "才", K_S, "サイ", "サイ", "サイ" },
	{ "冊", K_S, "サツ", "サツ", "サツ" },
	{ "頭", K_S, "トー", "トー", "トー" },
	{ "通", K_S, "ツー", "ツー", "ツー" },
	{ "着", K_S, "チャク", "チャク", "チャク" },
	{ "足", K_S, "ソク", "ソク", "ゾク" },
	{ "点", K_S, "テン", "テン", "テン" },
	{ "週", K_S, "シュー", "シュー", "シュー" },
	{ "週間", K_S, "シューカン", "シューカン", "シューカン" },
	{ "社", K_S, "シャ", "シャ", "シャ" },
	{ "人", K_PERSON, "ニン", NULL, NULL },
	{ "日", K_DAY, "ニチ", NULL, NULL },
	{ "日間", K_DAY, "ニチカン", NULL, NULL },
	{ "月", K_MONTH, "ガツ", NULL, NULL },
	{ "時", K_HOUR, "ジ", NULL, NULL },
	{ "時間", K_HOUR, "ジカン", NULL, NULL },
	{ "年", K_YEAR, "ネン", NULL, NULL },
	{ "年間", K_YEAR, "ネンカン", NULL, NULL },
	{ "年生", K_YEAR, "ネンセイ", NULL, NULL },
	{ "円", K_YEN, "エン", NULL, NULL },
};

/* If the reading in buf ends with from, replace that ending with to. */
static bool replace_end(char *buf, const char *from, const char *to)
{
	size_t n = strlen(buf), f = strlen(from);
	if (n < f || strcmp(buf + n - f, from))
		return false;
	strcpy(buf + n - f, to);
	return true;
}

static bool ends_with(const char *buf, const char *tail)
{
	size_t n = strlen(buf), t = strlen(tail);
	return n >= t && !strcmp(buf + n - t, tail);
}

/* After ン the counter is voiced (三本 サンボン, 三階 サンガイ), but not after
 * ヨン (四本 ヨンホン, 四階 ヨンカイ), except 分 (三分 サンプン, 四分 ヨンプン). */
static bool voiced_after(const char *buf, const struct counter *c)
{
	return ends_with(buf, "ン") && (!ends_with(buf, "ヨン") || !strcmp(c->surface, "分"));
}

/* 1 6 8 10 100 (and, when six is false, not 6) made geminate at the end of
 * the number's reading in buf; true when it was. */
static bool geminate(char *buf, bool six)
{
	return replace_end(buf, "イチ", "イッ") || (six && replace_end(buf, "ロク", "ロッ")) ||
	       replace_end(buf, "ハチ", "ハッ") || replace_end(buf, "ジュー", "ジュッ") ||
	       replace_end(buf, "ヒャク", "ヒャッ");
}

char *yomi_counted(const char *digits, const char *counter, size_t clen)
{
	const struct counter *c = NULL;
	for (size_t i = 0; i < sizeof counters / sizeof counters[0]; i++)
		if (strlen(counters[i].surface) == clen && !memcmp(counters[i].surface, counter, clen))
			c = &counters[i];
	if (!c)
		return NULL;
	static const char *const days[] = { NULL, "ツイタチ", "フツカ", "ミッカ", "ヨッカ", "イツカ",
		"ムイカ", "ナノカ", "ヨーカ", "ココノカ", "トーカ" };
	unsigned long v = strtoul(digits, NULL, 10);
	const char *special = NULL;
	if (c->cls == K_PERSON && v == 1) special = "ヒトリ";
	if (c->cls == K_PERSON && v == 2) special = "フタリ";
	bool span = c->cls == K_DAY && !strcmp(c->surface, "日間");   /* 二日間 フツカカン */
	if (c->cls == K_DAY && v >= 1 && v <= 10) special = days[v];
	if (c->cls == K_DAY && v == 14) special = "ジューヨッカ";
	if (c->cls == K_DAY && v == 20) special = "ハツカ";
	if (c->cls == K_DAY && v == 24) special = "ニジューヨッカ";
	if (span && v == 1) special = "イチニチ";                  /* the length, not the date */
	if (special && span) {
		char *r = xmalloc(strlen(special) + sizeof "カン");
		strcpy(r, special);
		strcat(r, "カン");
		return r;
	}
	if ((c->cls == K_S && !strcmp(c->surface, "歳")) && v == 20) special = "ハタチ";
	if (special)
		return xstrdup(special);

	char *num = yomi_number(digits, strlen(digits));
	char *buf = xmalloc(strlen(num) + 64);
	strcpy(buf, num);
	free(num);
	const char *tail = c->plain;
	switch (c->cls) {
	case K_H:
		if (geminate(buf, true))
			tail = c->after_geminate;
		else if (voiced_after(buf, c))
			tail = c->after_n;
		break;
	case K_K:
		if (!geminate(buf, true) && voiced_after(buf, c))
			tail = c->after_n;
		break;
	case K_S:
		if (!geminate(buf, false) && voiced_after(buf, c))
			tail = c->after_n;
		break;
	case K_PERSON:
	case K_HOUR:
	case K_YEAR:
	case K_YEN:
		replace_end(buf, "ヨン", "ヨ");
		if (c->cls == K_HOUR && !replace_end(buf, "ナナ", "シチ"))
			replace_end(buf, "キュー", "ク");
		break;
	case K_MONTH:
		if (!replace_end(buf, "ヨン", "シ") && !replace_end(buf, "ナナ", "シチ"))
			replace_end(buf, "キュー", "ク");
		break;
	case K_DAY:
		break;
	}
	strcat(buf, tail);
	return buf;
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
