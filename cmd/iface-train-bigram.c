/* iface-train-bigram - estimate the mora bigram and trigram of iface-align --free
 * (phonegrammar.h) from the entries of a MeCab IPADIC dictionary: each
 * entry's pronunciation through our kana rules, weighted by its word cost,
 * and optionally running text (iface-g2p phone lines, -p, each file with
 * a weight of its own).
 * See man/iface-train-bigram.1; `make bigram` runs it on Debian's
 * mecab-ipadic sources. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "asr/phonegrammar.h"
#include "text/kana.h"
#include "util/cli.h"
#include "util/die.h"
#include "util/output.h"
#include "util/textin.h"
#include "util/utf8.h"

static const char usage[] =
"usage: iface-train-bigram [-F FACTOR] [-d W] [-T W] [-p PHONES [-w W]]... [-o OUT] [CSV...]\n"
"\n"
"Read MeCab IPADIC dictionary entries (UTF-8 CSV: surface, left id, right id,\n"
"cost, six part-of-speech fields, base form, reading, pronunciation; default\n"
"stdin), turn each pronunciation into Julius phones by iface-g2p's kana rules,\n"
"weight the entry by exp(-cost / FACTOR) and write the weighted mora bigram\n"
"and trigram counts of morae within words, with word starts and ends\n"
"(iface-mora-bigram 1).\n"
"\n"
"  -F, --cost-factor F  scale of the word costs (default 2000)\n"
"  -d, --dict-weight W  the mean weight of a dictionary entry (default 1)\n"
"  -T, --min-trigram W  write the trigrams whose weight is W or more (default\n"
"                       2; 'inf': none, a bigram alone)\n"
"  -p, --phones FILE    also count running text: iface-g2p's phone lines,\n"
"                       each stretch between pauses ('|') as one word; may\n"
"                       be given up to 8 times\n"
"  -w, --phones-weight W  the weight of each stretch of the -p FILE given\n"
"                       just before it (default 1)\n"
"  -o, --output OUT     write to OUT (atomically) instead of stdout\n"
"  -h, --help           show this help\n"
"      --version        show the version\n";

/* The n-th comma-separated field of line (n from 0) into buf, or false. */
static bool field(const char *line, int n, char *buf, size_t size)
{
	for (; n > 0; n--) {
		line = strchr(line, ',');
		if (!line) return false;
		line++;
	}
	size_t len = strcspn(line, ",");
	if (len == 0 || len >= size) return false;
	memcpy(buf, line, len);
	buf[len] = 0;
	return true;
}

/* True when the surface is not all kana: a kanji word, whose えい is long. */
static bool has_kanji(const char *s)
{
	for (size_t i = 0, len = strlen(s); i < len;) {
		uint32_t cp;
		size_t step = utf8_decode(s + i, len - i, &cp);
		if (!step) return true;
		if (!kana_is_kana(cp)) return true;
		i += step;
	}
	return false;
}

/* Count the stretches between pauses of the phone lines of path, each
 * with weight w. */
static void count_phones(struct phone_counts *pc, const char *path, double w, long *chunks, long *bad)
{
	struct textin in;
	textin_open(&in, path);
	char *line;
	while ((line = textin_next(&in))) {
		struct pron p = { 0 };
		for (char *save = NULL, *t = strtok_r(line, " \t", &save);; t = strtok_r(NULL, " \t", &save)) {
			if (!t || strcmp(t, "|") == 0) {
				if (p.count > 0)
					*(phone_counts_add(pc, &p, w) ? chunks : bad) += 1;
				p.count = 0;
				if (!t)
					break;
				continue;
			}
			pron_add(&p, t);
		}
		pron_free(&p);
	}
	textin_close(&in);
}

int main(int argc, char **argv)
{
	static const struct option options[] = {
		{ "cost-factor", required_argument, 0, 'F' },
		{ "dict-weight", required_argument, 0, 'd' },
		{ "min-trigram", required_argument, 0, 'T' },
		{ "phones", required_argument, 0, 'p' },
		{ "phones-weight", required_argument, 0, 'w' },
		{ "output", required_argument, 0, 'o' },
		CLI_OPTIONS_END,
	};
	enum { MAX_TEXTS = 8 };
	double factor = 2000, min_tri = 2, dweight = 1, pweight[MAX_TEXTS];
	const char *out_path = "-", *phones[MAX_TEXTS];
	int ntexts = 0;
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "F:d:T:p:w:o:h", options, NULL)) != -1;) {
		switch (c) {
		case 'F': factor = cli_number("--cost-factor", optarg, 1, 1e6); break;
		case 'd': dweight = cli_number("--dict-weight", optarg, 1e-6, 1e6); break;
		case 'T': min_tri = strcmp(optarg, "inf") == 0 ? INFINITY : cli_number("--min-trigram", optarg, 0, 1e9); break;
		case 'p':
			if (ntexts == MAX_TEXTS)
				die_usage("--phones: at most %d files", MAX_TEXTS);
			phones[ntexts] = optarg;
			pweight[ntexts++] = 1;
			break;
		case 'w':
			if (ntexts == 0)
				die_usage("--phones-weight: give it after the --phones file it weighs");
			pweight[ntexts - 1] = cli_number("--phones-weight", optarg, 0, 1e6);
			break;
		case 'o': out_path = optarg; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	struct phone_counts *pc = xmalloc(sizeof *pc);
	phone_counts_init(pc);
	long used = 0, skipped = 0;
	for (int a = optind; a < argc || a == optind; a++) {
		struct textin in;
		textin_open(&in, a < argc ? argv[a] : "-");
		char *line, surface[256], cost_s[32], pronun[256];
		while ((line = textin_next(&in))) {
			double cost;
			if (!field(line, 0, surface, sizeof surface) || !field(line, 3, cost_s, sizeof cost_s)
			    || !parse_double(cost_s, &cost))
				die_input(in.name, in.line, "not an IPADIC entry (surface,left,right,cost,...)");
			if (!field(line, 12, pronun, sizeof pronun)) { skipped++; continue; }
			char *pbuf = NULL;
			size_t plen = 0;
			if (has_kanji(surface)) {
				FILE *m = open_memstream(&pbuf, &plen);
				kana_put_sino(m, pronun, strlen(pronun));
				fclose(m);
			} else {
				pbuf = xstrdup(pronun);
				plen = strlen(pbuf);
			}
			struct pron p = { 0 };
			if (kana_to_pron(&p, pbuf, plen) == plen && phone_counts_add(pc, &p, exp(-cost / factor)))
				used++;
			else
				skipped++;
			pron_free(&p);
			free(pbuf);
		}
		textin_close(&in);
		if (a >= argc) break;
	}
	if (used == 0)
		die_usage("no dictionary entry with a kana pronunciation was read");
	/* scale so that the mean entry weighs dweight (the smoothing adds 0.5 a pair) */
	phone_counts_scale(pc, dweight * (double)used / pc->words);
	/* one comment line a text file: its base name (at most 100 bytes) and figures */
	char ptext[MAX_TEXTS * 192] = "", ttext[96] = "# no trigrams\n";
	size_t plen = 0;
	for (int t = 0; t < ntexts; t++) {
		long chunks = 0, bad = 0;
		count_phones(pc, phones[t], pweight[t], &chunks, &bad);
		const char *base = strrchr(phones[t], '/') ? strrchr(phones[t], '/') + 1 : phones[t];
		plen += (size_t)snprintf(ptext + plen, sizeof ptext - plen,
		                         "# and %ld stretches between pauses of running text (%.100s; %ld skipped), weight %g each\n",
		                         chunks, base, bad, pweight[t]);
	}
	if (isfinite(min_tri))
		snprintf(ttext, sizeof ttext, "# PREV2 PREV NEXT WEIGHT: trigrams of weight %g or more\n", min_tri);
	char comment[sizeof ptext + 512];  /* room for the fixed text and both parts */
	snprintf(comment, sizeof comment,
	         "# weighted mora bigram counts from %ld IPADIC entries (%ld skipped: no kana pronunciation),\n"
	         "# weight exp(-cost/%g), scaled to a mean of %g per entry; made by iface-train-bigram (make bigram)\n%s"
	         "# PREV NEXT WEIGHT: morae C_V, V, N, q; <w> = word start, </w> = word end\n%s",
	         used, skipped, factor, dweight, ptext, ttext);
	struct output out;
	output_open(&out, out_path);
	phone_counts_write(pc, out.mem, comment, min_tri);
	output_commit(&out);
	phone_counts_free(pc);
	free(pc);
	return 0;
}
