/* kana.c - kana to Julius phones by our own rules (see kana.h).
 *
 * The text is first normalised to full-width katakana: hiragana map one to
 * one, half-width katakana are widened, a sound mark (゛゜, combining or
 * half-width) voices the kana before it, and ゝゞヽヾ repeat the kana before
 * them (ゞヾ voiced).  Then, left to right, the longest entry of the table
 * below wins:
 *   - two-kana combinations: palatal ones (キャ ky a, シェ sh e, チョ ch o,
 *     ジャ j a, ニュ ny u ...) and the loan-word ones (ティ t i, ディ d i,
 *     デュ dy u, トゥ t u, ドゥ d u, ツァ ts a, ファ f a, フィ f i, フュ hy u,
 *     ウィ w i, ウェ w e, ウォ w o, イェ y e, スィ s i, ズィ z i, ヴァ b a,
 *     ヴュ by u ...).  The Julius set has no v, ty, kw or gw: ヴ is read
 *     b (as Julius' own yomi2voca does), テュ as ch u (the older spelling
 *     チュ of the same sound), クァ as k a (the labial glide dropped);
 *   - single kana: the standard Hepburn-like reading in the Julius set
 *     (し sh i, ち ch i, つ ts u, ふ f u, じ/ぢ j i, ず/づ z u, を o, ゐ i,
 *     ゑ e, ん N, っ q);
 *   - っ gives one q however many there are; ー lengthens the vowel before
 *     it (o -> o:; after ん, っ or a pause it is dropped);
 *   - a small vowel (ぁぃぅぇぉ) that no combination takes lengthens the
 *     vowel before it when it is the same vowel (ねぇ n e:, すごぉい), and
 *     is a plain vowel otherwise; a lone small ゃゅょ is y a/y u/y o, ゎ w a,
 *     ヵ k a, ヶ k e.
 * Two written vowels stay two vowels (おう o u, えい e i, いい i i): whether
 * they are one long vowel depends on the word (思う omou, 王 ō), and the
 * words where they are long come through MeCab, whose pronunciation field
 * writes おう with ー (王 オー); for えい, which IPADIC leaves as written
 * (先生 センセイ), kana_put_sino lengthens it inside kanji words, where it is
 * said [e:] (the exception, a word boundary inside the word as in 毛糸
 * ke-ito, is rare).
 */
#include "text/kana.h"

#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/utf8.h"

#define LONG_MARK 0x30fc   /* ー */
#define SOKUON    0x30c3   /* ッ */
#define PAUSE     '|'

/* Longest match first: the two-kana entries come before the single ones. */
static const struct { const char *kana, *phones; } rules[] = {
	/* palatal consonants: i-column kana + small ゃゅょぇ */
	{ "キャ", "ky a" }, { "キュ", "ky u" }, { "キョ", "ky o" }, { "キェ", "ky e" },
	{ "ギャ", "gy a" }, { "ギュ", "gy u" }, { "ギョ", "gy o" }, { "ギェ", "gy e" },
	{ "シャ", "sh a" }, { "シュ", "sh u" }, { "ショ", "sh o" }, { "シェ", "sh e" },
	{ "ジャ", "j a" },  { "ジュ", "j u" },  { "ジョ", "j o" },  { "ジェ", "j e" },
	{ "チャ", "ch a" }, { "チュ", "ch u" }, { "チョ", "ch o" }, { "チェ", "ch e" },
	{ "ヂャ", "j a" },  { "ヂュ", "j u" },  { "ヂョ", "j o" },  { "ヂェ", "j e" },
	{ "ニャ", "ny a" }, { "ニュ", "ny u" }, { "ニョ", "ny o" }, { "ニェ", "ny e" },
	{ "ヒャ", "hy a" }, { "ヒュ", "hy u" }, { "ヒョ", "hy o" }, { "ヒェ", "hy e" },
	{ "ビャ", "by a" }, { "ビュ", "by u" }, { "ビョ", "by o" }, { "ビェ", "by e" },
	{ "ピャ", "py a" }, { "ピュ", "py u" }, { "ピョ", "py o" }, { "ピェ", "py e" },
	{ "ミャ", "my a" }, { "ミュ", "my u" }, { "ミョ", "my o" }, { "ミェ", "my e" },
	{ "リャ", "ry a" }, { "リュ", "ry u" }, { "リョ", "ry o" }, { "リェ", "ry e" },
	/* loan-word combinations */
	{ "ティ", "t i" },  { "テュ", "ch u" }, { "テャ", "ch a" }, { "テョ", "ch o" },
	{ "ディ", "d i" },  { "デュ", "dy u" }, { "デャ", "dy a" }, { "デョ", "dy o" },
	{ "トゥ", "t u" },  { "ドゥ", "d u" },
	{ "ツァ", "ts a" }, { "ツィ", "ts i" }, { "ツェ", "ts e" }, { "ツォ", "ts o" },
	{ "ツュ", "ch u" },
	{ "ファ", "f a" },  { "フィ", "f i" },  { "フェ", "f e" },  { "フォ", "f o" },
	{ "フャ", "hy a" }, { "フュ", "hy u" }, { "フョ", "hy o" },
	{ "ウァ", "w a" },  { "ウィ", "w i" },  { "ウェ", "w e" },  { "ウォ", "w o" },
	{ "イェ", "y e" },  { "スィ", "s i" },  { "ズィ", "z i" },
	{ "ヴァ", "b a" },  { "ヴィ", "b i" },  { "ヴェ", "b e" },  { "ヴォ", "b o" },
	{ "ヴャ", "by a" }, { "ヴュ", "by u" }, { "ヴョ", "by o" },
	{ "クァ", "k a" },  { "クィ", "k i" },  { "クェ", "k e" },  { "クォ", "k o" },
	{ "クヮ", "k a" },
	{ "グァ", "g a" },  { "グィ", "g i" },  { "グェ", "g e" },  { "グォ", "g o" },
	{ "グヮ", "g a" },
	/* single kana */
	{ "ア", "a" },   { "イ", "i" },    { "ウ", "u" },    { "エ", "e" },   { "オ", "o" },
	{ "カ", "k a" }, { "キ", "k i" },  { "ク", "k u" },  { "ケ", "k e" }, { "コ", "k o" },
	{ "ガ", "g a" }, { "ギ", "g i" },  { "グ", "g u" },  { "ゲ", "g e" }, { "ゴ", "g o" },
	{ "サ", "s a" }, { "シ", "sh i" }, { "ス", "s u" },  { "セ", "s e" }, { "ソ", "s o" },
	{ "ザ", "z a" }, { "ジ", "j i" },  { "ズ", "z u" },  { "ゼ", "z e" }, { "ゾ", "z o" },
	{ "タ", "t a" }, { "チ", "ch i" }, { "ツ", "ts u" }, { "テ", "t e" }, { "ト", "t o" },
	{ "ダ", "d a" }, { "ヂ", "j i" },  { "ヅ", "z u" },  { "デ", "d e" }, { "ド", "d o" },
	{ "ナ", "n a" }, { "ニ", "n i" },  { "ヌ", "n u" },  { "ネ", "n e" }, { "ノ", "n o" },
	{ "ハ", "h a" }, { "ヒ", "h i" },  { "フ", "f u" },  { "ヘ", "h e" }, { "ホ", "h o" },
	{ "バ", "b a" }, { "ビ", "b i" },  { "ブ", "b u" },  { "ベ", "b e" }, { "ボ", "b o" },
	{ "パ", "p a" }, { "ピ", "p i" },  { "プ", "p u" },  { "ペ", "p e" }, { "ポ", "p o" },
	{ "マ", "m a" }, { "ミ", "m i" },  { "ム", "m u" },  { "メ", "m e" }, { "モ", "m o" },
	{ "ヤ", "y a" }, { "ユ", "y u" },  { "ヨ", "y o" },
	{ "ラ", "r a" }, { "リ", "r i" },  { "ル", "r u" },  { "レ", "r e" }, { "ロ", "r o" },
	{ "ワ", "w a" }, { "ヰ", "i" },    { "ヱ", "e" },    { "ヲ", "o" },   { "ン", "N" },
	{ "ヴ", "b u" }, { "ヷ", "b a" },  { "ヸ", "b i" },  { "ヹ", "b e" }, { "ヺ", "b o" },
	/* small kana that no combination took */
	{ "ャ", "y a" }, { "ュ", "y u" },  { "ョ", "y o" },  { "ヮ", "w a" },
	{ "ヵ", "k a" }, { "ヶ", "k e" },
};

/* Half-width katakana U+FF66..U+FF9D, in code point order. */
static const char halfwidth[] =
	"ヲァィゥェォャュョッーアイウエオカキクケコサシスセソタチツテト"
	"ナニヌネノハヒフヘホマミムメモヤユヨラリルレロワン";

bool kana_is_kana(uint32_t cp)
{
	return (cp >= 0x3041 && cp <= 0x3096) || (cp >= 0x3099 && cp <= 0x309e) ||
	       (cp >= 0x30a1 && cp <= 0x30fa) || (cp >= 0x30fc && cp <= 0x30fe) ||
	       (cp >= 0xff66 && cp <= 0xff9f);
}

static uint32_t voiced(uint32_t cp, bool semi)
{
	if (cp >= 0x30cf && cp <= 0x30dd && (cp - 0x30cf) % 3 == 0)
		return cp + (semi ? 2 : 1);                     /* ハ -> バ / パ */
	if (semi)
		return cp;
	if (cp >= 0x30ab && cp <= 0x30c2 && (cp - 0x30ab) % 2 == 0)
		return cp + 1;                                  /* カ..チ -> ガ..ヂ */
	if (cp >= 0x30c4 && cp <= 0x30c9 && (cp - 0x30c4) % 2 == 0)
		return cp + 1;                                  /* ツテト -> ヅデド */
	if (cp == 0x30a6)
		return 0x30f4;                                  /* ウ -> ヴ */
	if (cp >= 0x30ef && cp <= 0x30f2)
		return cp + 8;                                  /* ワヰヱヲ -> ヷヸヹヺ */
	return cp;
}

uint32_t kana_widen(uint32_t cp)
{
	if (cp < 0xff66 || cp > 0xff9d)
		return cp;
	const char *s = halfwidth;
	uint32_t k = 0;
	for (uint32_t i = 0; i <= cp - 0xff66; i++)
		s += utf8_decode(s, 4, &k);
	return k;
}

int kana_sound_mark(uint32_t cp)
{
	if (cp == 0x3099 || cp == 0x309b || cp == 0xff9e)
		return 1;
	if (cp == 0x309a || cp == 0x309c || cp == 0xff9f)
		return 2;
	return 0;
}

uint32_t kana_compose(uint32_t base, uint32_t mark)
{
	int kind = kana_sound_mark(mark);
	bool hira = base >= 0x3041 && base <= 0x3096;
	uint32_t k = hira ? base + 0x60 : base, v;
	if (!kind || !(v = voiced(k, kind == 2)) || v == k)
		return 0;
	if (hira)
		return v - 0x60 <= 0x3096 ? v - 0x60 : v;   /* ゔ is hiragana; ヷ.. are not */
	return v;
}

/* Normalise to katakana code points (and PAUSE); returns the count, or
 * (size_t)-1 with *bad set to the byte offset of a character that is not
 * kana. */
static size_t normalise(const char *s, size_t len, uint32_t *cps, size_t *bad)
{
	size_t n = 0;
	for (size_t i = 0; i < len;) {
		uint32_t cp;
		size_t step = utf8_decode(s + i, len - i, &cp);
		if (step == 0 || (cp != PAUSE && !kana_is_kana(cp))) {
			*bad = i;
			return (size_t)-1;
		}
		i += step;
		if (cp >= 0x3041 && cp <= 0x3096)
			cp += 0x60;
		else if (cp == 0x309d || cp == 0x309e)
			cp += 0x60;                     /* ゝゞ -> ヽヾ */
		else
			cp = kana_widen(cp);
		if (kana_sound_mark(cp)) {
			uint32_t v = n > 0 ? kana_compose(cps[n - 1], cp) : 0;
			if (v)
				cps[n - 1] = v;
			continue;
		}
		if (cp == 0x30fd || cp == 0x30fe) {     /* ヽヾ: repeat */
			if (n == 0 || cps[n - 1] == PAUSE || cps[n - 1] == LONG_MARK)
				continue;
			cp = cp == 0x30fe ? voiced(cps[n - 1], false) : cps[n - 1];
		}
		cps[n++] = cp;
	}
	return n;
}

/* The vowel letter of a phone ("ky o:" has 'o'), or 0. */
static char vowel_of(const char *phone)
{
	if (strchr("aiueo", phone[0]) && phone[0] && (!phone[1] || phone[1] == ':'))
		return phone[0];
	return 0;
}

static void lengthen(struct pron *out)
{
	if (out->count == 0)
		return;
	char *last = out->units[out->count - 1].phone;
	if (vowel_of(last) && !last[1]) {
		last[1] = ':';
		last[2] = '\0';
	}
}

static void add_phones(struct pron *out, const char *phones)
{
	char one[16];
	while (*phones) {
		size_t n = strcspn(phones, " ");
		memcpy(one, phones, n);
		one[n] = '\0';
		pron_add(out, one);
		phones += n;
		while (*phones == ' ')
			phones++;
	}
}

/* The rule whose kana start cps[i..n) (the first in the table, so the
 * longest), or -1.  Every kana of the table is 3 bytes of UTF-8. */
static int match(const uint32_t *cps, size_t i, size_t n)
{
	for (size_t r = 0; r < sizeof rules / sizeof rules[0]; r++) {
		const char *k = rules[r].kana;
		size_t klen = strlen(k), j = i, pos = 0;
		while (pos < klen) {
			uint32_t cp;
			pos += utf8_decode(k + pos, klen - pos, &cp);
			if (j >= n || cps[j] != cp)
				break;
			j++;
		}
		if (pos == klen && j - i == klen / 3)
			return (int)r;
	}
	return -1;
}

static size_t rule_length(int r) { return strlen(rules[r].kana) / 3; }

static bool small_vowel(uint32_t cp, char *vowel)
{
	static const char small[] = { 'a', 'i', 'u', 'e', 'o' };
	if (cp >= 0x30a1 && cp <= 0x30aa && (cp - 0x30a1) % 2 == 0) {
		*vowel = small[(cp - 0x30a1) / 2];
		return true;
	}
	return false;
}

size_t kana_to_pron(struct pron *out, const char *utf8, size_t len)
{
	uint32_t stackbuf[256], *cps = len <= 256 ? stackbuf : xmalloc(len * sizeof *cps);
	size_t bad = len, n = normalise(utf8, len, cps, &bad);
	if (n == (size_t)-1)
		goto done;
	for (size_t i = 0; i < n;) {
		uint32_t cp = cps[i];
		char v;
		if (cp == PAUSE) {
			pron_add(out, "|");
			i++;
		} else if (cp == LONG_MARK) {
			lengthen(out);
			i++;
		} else if (cp == SOKUON) {
			if (out->count == 0 || strcmp(out->units[out->count - 1].phone, "q"))
				pron_add(out, "q");
			i++;
		} else {
			int r = match(cps, i, n);
			if (r < 0) {
				/* a small vowel no combination took */
				if (small_vowel(cp, &v)) {
					char last = out->count ? vowel_of(out->units[out->count - 1].phone) : 0;
					if (last == v)
						lengthen(out);
					else
						add_phones(out, (char[]){ v, '\0' });
					i++;
					continue;
				}
				die("kana: no rule for U+%04X", (unsigned)cp);   /* the table covers every kana */
			}
			add_phones(out, rules[r].phones);
			i += rule_length(r);
		}
	}
	bad = len;
done:
	if (cps != stackbuf)
		free(cps);
	return bad;
}

void kana_put_sino(FILE *f, const char *s, size_t len)
{
	/* katakana whose vowel is e: エェケゲセゼテデネヘベペメレヱヹ */
	static const uint32_t e_column[] = { 0x30a8, 0x30a7, 0x30b1, 0x30b2, 0x30bb, 0x30bc,
		0x30c6, 0x30c7, 0x30cd, 0x30d8, 0x30d9, 0x30da, 0x30e1, 0x30ec, 0x30f1, 0x30f9 };
	bool after_e = false;
	for (size_t i = 0; i < len;) {
		uint32_t cp;
		size_t step = utf8_decode(s + i, len - i, &cp);
		if (!step)
			step = 1;
		if (cp == 0x30a4 && after_e) {         /* イ after an e mora */
			fputs("ー", f);
			after_e = false;
		} else {
			fwrite(s + i, 1, step, f);
			after_e = false;
			for (size_t k = 0; k < sizeof e_column / sizeof e_column[0]; k++)
				after_e |= e_column[k] == cp;
		}
		i += step;
	}
}
