/* tests/unit/g2p.c - the kana rules on their own (no MeCab), the number
 * readings, multi-line text and the append rules of g2p_text, phone
 * strings and the phone sets. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "text/cmudict.h"
#include "text/g2p.h"
#include "text/kana.h"
#include "text/phonemap.h"
#include "text/yomi.h"

static char *str(const struct pron *p)
{
	static char buf[4096];
	memset(buf, 0, sizeof buf);
	FILE *f = fmemopen(buf, sizeof buf, "w");
	pron_print(p, f);
	fclose(f);
	return buf;
}

static void kana(const char *in, const char *want)
{
	struct pron p = { 0 };
	char name[256];
	size_t n = kana_to_pron(&p, in, strlen(in));
	snprintf(name, sizeof name, "kana %s -> %s", in, want);
	CHECK(name, n == strlen(in) && !strcmp(str(&p), want));
	if (n != strlen(in) || strcmp(str(&p), want))
		printf("# got: %s\n", str(&p));
	pron_free(&p);
}

static void number(const char *in, const char *want, bool kanji)
{
	char *got = kanji ? yomi_kanji_number(in, strlen(in)) : yomi_number(in, strlen(in));
	char name[256];
	snprintf(name, sizeof name, "number %s -> %s", in, want);
	CHECK(name, got && !strcmp(got, want));
	if (got && strcmp(got, want))
		printf("# got: %s\n", got);
	free(got);
}

static void text(struct pron *p, const char *in, const char *want)
{
	char name[256];
	g2p_text(p, in, "test", 1);
	snprintf(name, sizeof name, "text %s -> %s", in, want);
	for (char *c = name; *c; c++)
		if (*c == '\n')
			*c = '/';
	CHECK(name, !strcmp(str(p), want));
	if (strcmp(str(p), want))
		printf("# got: %s\n", str(p));
}

static void phones(const char *in, const char *want)
{
	struct pron p = { 0 };
	char name[256];
	g2p_phones(&p, in, "test");
	snprintf(name, sizeof name, "phones %s -> %s", in, want);
	CHECK(name, !strcmp(str(&p), want));
	pron_free(&p);
}

int main(void)
{
	/* single kana and the special ones */
	kana("しちつふじぢずづ", "sh i ch i ts u f u j i j i z u z u");
	kana("をゐゑん", "o i e N");
	kana("ヲヰヱン", "o i e N");
	kana("ヴ", "b u");
	/* palatal and loan-word combinations */
	kana("きゃしゅちょじぇにゃ", "ky a sh u ch o j e ny a");
	kana("ティディデュトゥドゥテュ", "t i d i dy u t u d u ch u");
	kana("ツァフィフュウィイェスィズィ", "ts a f i hy u w i y e s i z i");
	kana("ヴァヴィヴェヴォヴュ", "b a b i b e b o by u");
	kana("クァグォ", "k a g o");
	/* long vowels: ー, same small vowel; written vowel pairs stay */
	kana("きょー", "ky o:");
	kana("ラーメン", "r a: m e N");
	kana("ねぇ", "n e:");
	kana("すごぉい", "s u g o: i");
	kana("おう", "o u");
	kana("えい", "e i");
	kana("いい", "i i");
	kana("あーー", "a:");
	kana("んー", "N");
	kana("ー", "");
	/* っ and lone small kana */
	kana("きって", "k i q t e");
	kana("まっっか", "m a q k a");
	kana("あっ", "a q");
	kana("ゃゅょゎヵヶ", "y a y u y o w a k a k e");
	kana("ホァ", "h o a");
	/* normalisation: half-width, sound marks, iteration marks */
	kana("ｶﾀｶﾅ", "k a t a k a n a");
	kana("ﾊﾟﾋﾞ", "p a b i");
	kana("か゛は゜う゛", "g a p a b u");
	kana("こゝろ", "k o k o r o");
	kana("みすゞ", "m i s u z u");
	kana("ぶゞ", "b u b u");
	/* pauses in the kana string */
	kana("|あ||い|", "a | i |");
	{
		struct pron p = { 0 };
		CHECK("kana rejects a kanji", kana_to_pron(&p, "あ漢", strlen("あ漢")) == 3 && p.count == 0);
		pron_free(&p);
	}

	/* numbers */
	number("0", "ゼロ", false);
	number("10", "ジュー", false);
	number("11", "ジューイチ", false);
	number("300", "サンビャク", false);
	number("600", "ロッピャク", false);
	number("800", "ハッピャク", false);
	number("3000", "サンゼン", false);
	number("8000", "ハッセン", false);
	number("10000", "イチマン", false);
	number("1,234,567", "ヒャクニジューサンマンヨンセンゴヒャクロクジューナナ", false);
	number("100000000", "イチオク", false);
	number("1000000000000", "イッチョー", false);
	number("8000000000000", "ハッチョー", false);
	number("10000000000000", "ジュッチョー", false);
	number("３．１４", "サンテンイチヨン", false);
	number("007", "ゼロゼロナナ", false);
	number("三百六十五", "サンビャクロクジューゴ", true);
	number("二〇二六", "ニセンニジューロク", true);
	number("一万二千", "イチマンニセン", true);
	number("千", "セン", true);
	number("百万", "ヒャクマン", true);
	{
		static const struct { const char *digits, *counter, *want; } cases[] = {
			{ "1", "本", "イッポン" }, { "3", "本", "サンボン" }, { "4", "本", "ヨンホン" },
			{ "6", "本", "ロッポン" }, { "8", "本", "ハッポン" }, { "10", "本", "ジュッポン" },
			{ "100", "本", "ヒャッポン" }, { "1000", "本", "センボン" }, { "2", "本", "ニホン" },
			{ "3", "分", "サンプン" }, { "4", "分", "ヨンプン" }, { "5", "分", "ゴフン" },
			{ "3", "階", "サンガイ" }, { "4", "階", "ヨンカイ" }, { "6", "回", "ロッカイ" },
			{ "6", "歳", "ロクサイ" }, { "8", "歳", "ハッサイ" }, { "20", "歳", "ハタチ" },
			{ "1", "人", "ヒトリ" }, { "2", "人", "フタリ" }, { "4", "人", "ヨニン" },
			{ "1", "日", "ツイタチ" }, { "8", "日", "ヨーカ" }, { "24", "日", "ニジューヨッカ" },
			{ "11", "日", "ジューイチニチ" }, { "4", "月", "シガツ" }, { "9", "月", "クガツ" },
			{ "7", "時", "シチジ" }, { "4", "年", "ヨネン" }, { "4", "円", "ヨエン" },
		};
		for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
			char *got = yomi_counted(cases[i].digits, cases[i].counter, strlen(cases[i].counter));
			char name[128];
			snprintf(name, sizeof name, "counter %s%s -> %s", cases[i].digits, cases[i].counter, cases[i].want);
			CHECK(name, got && !strcmp(got, cases[i].want));
			if (got && strcmp(got, cases[i].want))
				printf("# got: %s\n", got);
			free(got);
		}
		CHECK("not a counter", yomi_counted("3", "犬", strlen("犬")) == NULL);
		char d[17];
		CHECK("integer digits 1,500", yomi_integer_digits("1,500", 5, d) && !strcmp(d, "1500"));
		CHECK("integer digits 三百五", yomi_integer_digits("三百五", strlen("三百五"), d) && !strcmp(d, "305"));
		CHECK("integer digits not 3.5", !yomi_integer_digits("3.5", 3, d));
	}
	CHECK("not a kanji number", yomi_kanji_number("三人", strlen("三人")) == NULL);
	CHECK("number length stops at 1,23", yomi_number_length("1,23", 4) == 1);
	CHECK("number length takes 1,500.5", yomi_number_length("1,500.5", 7) == 7);
	CHECK("letter names", !strcmp(yomi_letter('k'), "ケー") && !strcmp(yomi_letter(0xff3a), "ゼット"));

	/* text: lines, pauses, appending */
	{
		struct pron p = { 0 };
		text(&p, "「あ」。\nい\n\n", "a | i");
		pron_free(&p);
		text(&p, "あ", "a");
		text(&p, "い", "a i");
		text(&p, "、う。", "a i | u");
		text(&p, "", "a i | u");
		pron_free(&p);
		text(&p, "王様と先生", "o: s a m a t o s e N s e:");
		pron_free(&p);
		text(&p, "Ｋはきいた", "k e: w a k i i t a");
		pron_free(&p);
		text(&p, "ｶﾞｷﾞ", "g a g i");
		pron_free(&p);
	}

	/* phone strings */
	phones("ky o: | w a", "ky o: | w a");
	phones("silB a - , i sp silE", "a: | i");
	phones("|a,,i|", "a | i");
	phones("", "");
	CHECK("phone_valid a:", phone_valid("a:", PHONESET_JULIUS));
	CHECK("phone_valid ts", phone_valid("ts", PHONESET_JULIUS));
	CHECK("phone_valid not t s", !phone_valid("t s", PHONESET_JULIUS));
	CHECK("phone_valid not s:", !phone_valid("s:", PHONESET_JULIUS));
	CHECK("phone_valid not silB", !phone_valid("silB", PHONESET_JULIUS));
	CHECK("phone_valid NG", phone_valid("NG", PHONESET_ARPABET));
	CHECK("phone_valid not ng", !phone_valid("ng", PHONESET_ARPABET));
	{
		struct pron p = { 0 };
		g2p_phones_in(&p, "hh ah0 l ow1", "test", PHONESET_ARPABET);
		CHECK("arpabet phones", !strcmp(str(&p), "HH AH L OW"));
		pron_free(&p);
	}
	/* the Japanese -> English map and its origins */
	{
		struct pron ja = { 0 }, en = { 0 };
		size_t *origin = NULL;
		g2p_phones(&ja, "s a N p o | ts u q t e N", "test");
		phonemap_ja_to_en(&ja, &en, &origin);
		CHECK("phonemap phones", !strcmp(str(&en), "S AA M P OW | T S UW T T EH NG"));
		static const size_t want[] = { 0, 1, 2, 3, 4, 5, 6, 6, 7, 8, 9, 10, 11 };
		bool same = en.count == sizeof want / sizeof want[0];
		for (size_t i = 0; same && i < en.count; i++)
			same = origin[i] == want[i];
		CHECK("phonemap origins", same);
		free(origin);
		pron_free(&ja);
		pron_free(&en);
	}

	/* the CMU dictionary (skipped where pocketsphinx-en-us is not installed) */
	if (access(CMUDICT_DEFAULT, R_OK) == 0) {
		struct cmudict *d = cmudict_load(NULL);
		size_t n;
		const char *p = cmudict_lookup(d, "Hello", 5, &n);
		CHECK("cmudict hello", p && n == strlen("HH AH L OW") && !strncmp(p, "HH AH L OW", n));
		CHECK("cmudict first of many", (p = cmudict_lookup(d, "a", 1, &n)) && n == 2 && !strncmp(p, "AH", 2));
		CHECK("cmudict apostrophe first", cmudict_lookup(d, "'bout", 5, &n) != NULL);
		CHECK("cmudict miss", cmudict_lookup(d, "zyxwvut", 7, &n) == NULL);
		CHECK("cmudict one's after one(2)", (p = cmudict_lookup(d, "one's", 5, &n)) && !strncmp(p, "W AH N Z", n));
		/* every word of the file is found, with its first pronunciation */
		FILE *f = fopen(CMUDICT_DEFAULT, "r");
		char line[512], last[256] = "";
		size_t words = 0, found = 0;
		while (f && fgets(line, sizeof line, f)) {
			size_t w = strcspn(line, " \t\n");
			if (w == 0 || line[w - 1] == ')' || w >= sizeof last)
				continue;
			line[strcspn(line, "\r\n")] = '\0';
			const char *ph = line + w + strspn(line + w, " \t");
			words++;
			if ((p = cmudict_lookup(d, line, w, &n)) && n == strlen(ph) && !strncmp(p, ph, n))
				found++;
			else if (!last[0])
				snprintf(last, sizeof last, "%.*s", (int)w, line);
		}
		if (f)
			fclose(f);
		printf("# %zu of %zu words found%s%s\n", found, words, last[0] ? ", first miss: " : "", last);
		CHECK("cmudict finds every word", words > 100000 && found == words);
		struct pron e = { 0 };
		cmudict_text(d, &e, "Hi there,\nworld", "test", 1);
		CHECK("cmudict text", !strcmp(str(&e), "HH AY | DH EH R | W ER L D"));
		pron_free(&e);
		cmudict_free(d);
	} else {
		printf("skip cmudict (no %s)\n", CMUDICT_DEFAULT);
	}
	return CHECK_DONE();
}
