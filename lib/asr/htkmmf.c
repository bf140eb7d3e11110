/* htkmmf.c - HTK MMF text reader (see htkmmf.h). */
#include "asr/htkmmf.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "util/die.h"
#include "util/textin.h"

struct lex {
	const char *path;
	char *text;
	const char *p;
	long line;
	char tok[512];       /* current token; "" at the end */
	long tok_line;
};

struct macro { char kind; char *name; int index; float *vec; int len; };

struct mmf {
	struct lex lx;
	struct hmm_set *set;
	struct macro *macros;
	size_t nmacros, cap;
};

static _Noreturn void bad(const struct lex *lx, const char *what)
{
	die_input(lx->path, lx->tok_line, "HTK MMF: %s (at '%s')", what, lx->tok[0] ? lx->tok : "end of file");
}

/* Next token: <KEYWORD>, ~x, a "quoted string" (quotes removed) or a word. */
static void next(struct lex *lx)
{
	const char *p = lx->p;
	for (;;) {
		while (*p && isspace((unsigned char)*p)) {
			if (*p == '\n') lx->line++;
			p++;
		}
		break;
	}
	lx->tok_line = lx->line;
	size_t n = 0;
	if (!*p) {
		lx->tok[0] = 0;
	} else if (*p == '<') {
		while (*p && *p != '>' && n < sizeof lx->tok - 2) lx->tok[n++] = *p++;
		if (*p != '>') { lx->tok[n] = 0; bad(lx, "unterminated keyword"); }
		lx->tok[n++] = *p++;
		lx->tok[n] = 0;
	} else if (*p == '"') {
		p++;
		while (*p && *p != '"' && *p != '\n' && n < sizeof lx->tok - 1) lx->tok[n++] = *p++;
		if (*p != '"') { lx->tok[n] = 0; bad(lx, "unterminated string"); }
		p++;
		lx->tok[n] = 0;
	} else {
		while (*p && !isspace((unsigned char)*p) && *p != '<' && n < sizeof lx->tok - 1) lx->tok[n++] = *p++;
		lx->tok[n] = 0;
	}
	lx->p = p;
}

static bool is(const struct lex *lx, const char *kw) { return strcasecmp(lx->tok, kw) == 0; }

static void expect(struct lex *lx, const char *kw)
{
	if (!is(lx, kw)) {
		char msg[64];
		snprintf(msg, sizeof msg, "expected %s", kw);
		bad(lx, msg);
	}
	next(lx);
}

static long integer(struct lex *lx)
{
	long v;
	if (!parse_long(lx->tok, &v)) bad(lx, "expected an integer");
	next(lx);
	return v;
}

static double number(struct lex *lx)
{
	double v;
	if (!parse_double(lx->tok, &v)) bad(lx, "expected a number");
	next(lx);
	return v;
}

static struct macro *find_macro(struct mmf *m, char kind, const char *name)
{
	for (size_t i = 0; i < m->nmacros; i++)
		if (m->macros[i].kind == kind && strcmp(m->macros[i].name, name) == 0)
			return &m->macros[i];
	return NULL;
}

static struct macro *add_macro(struct mmf *m, char kind, const char *name)
{
	if (find_macro(m, kind, name))
		bad(&m->lx, "macro defined twice");
	GROW(m->macros, m->cap, m->nmacros + 1);
	struct macro *mc = &m->macros[m->nmacros++];
	memset(mc, 0, sizeof *mc);
	mc->kind = kind;
	mc->name = xstrdup(name);
	return mc;
}

/* ~x "name" as a reference: the macro */
static struct macro *ref(struct mmf *m, char kind)
{
	next(&m->lx);
	struct macro *mc = find_macro(m, kind, m->lx.tok);
	if (!mc) bad(&m->lx, "undefined macro");
	next(&m->lx);
	return mc;
}

static void set_dim(struct mmf *m, long n)
{
	if (n <= 0 || n > 4096) bad(&m->lx, "bad vector size");
	if (m->set->dim == 0) m->set->dim = (int)n;
	if (m->set->dim != n) bad(&m->lx, "vector size differs from the model's");
}

/* <MEAN> n v... or <VARIANCE> n v... (the keyword is current) */
static float *vector(struct mmf *m, int *len)
{
	next(&m->lx);
	long n = integer(&m->lx);
	set_dim(m, n);
	float *v = xmalloc(sizeof(float) * (size_t)n);
	for (long i = 0; i < n; i++) {
		double x = number(&m->lx);
		if (!(fabs(x) <= FLT_MAX))   /* HTK's are floats: 1e39 became inf, and inf - inf NaN scores */
			bad(&m->lx, "a number beyond single precision");
		v[i] = (float)x;
	}
	*len = (int)n;
	return v;
}

static void options(struct mmf *m)
{
	struct lex *lx = &m->lx;
	while (lx->tok[0] == '<') {
		char kw[512];
		snprintf(kw, sizeof kw, "%.*s", (int)strlen(lx->tok) - 2, lx->tok + 1);
		unsigned kind;
		if (is(lx, "<VECSIZE>")) {
			next(lx);
			set_dim(m, integer(lx));
		} else if (is(lx, "<STREAMINFO>")) {
			next(lx);
			if (integer(lx) != 1) bad(lx, "several streams are not supported");
			integer(lx);
		} else if (is(lx, "<DIAGC>") || is(lx, "<NULLD>")) {
			next(lx);
		} else if (is(lx, "<FULLC>") || is(lx, "<INVDIAGC>") || is(lx, "<LLTC>") || is(lx, "<XFORMC>")) {
			bad(lx, "only diagonal covariances (<DIAGC>) are supported");
		} else if (hmm_kind_parse(kw, &kind)) {
			m->set->param_kind = kind;
			next(lx);
		} else {
			break;
		}
	}
}

/* A gaussian: <MEAN>/~u then <VARIANCE>/~v, optional <GCONST>; or ~m. */
static int gaussian(struct mmf *m)
{
	struct lex *lx = &m->lx;
	if (is(lx, "~m"))
		return ref(m, 'm')->index;
	float *mean = NULL, *var = NULL;
	int len;
	bool own_mean = true, own_var = true;
	if (is(lx, "~u")) { mean = ref(m, 'u')->vec; own_mean = false; }
	else if (is(lx, "<MEAN>")) mean = vector(m, &len);
	else bad(lx, "expected <MEAN>");
	if (is(lx, "~v")) { var = ref(m, 'v')->vec; own_var = false; }
	else if (is(lx, "<VARIANCE>")) var = vector(m, &len);
	else bad(lx, "expected <VARIANCE>");
	for (int i = 0; i < m->set->dim; i++)
		if (!(var[i] > 0)) bad(lx, "a variance that is not positive");
	double gconst = -1;
	if (is(lx, "<GCONST>")) {
		next(lx);
		gconst = number(lx);
		if (gconst < 0) gconst = -1;  /* recomputed: hmm.h's convention */
	}
	int g = hmm_add_gauss(m->set, mean, var, gconst);
	if (own_mean) free(mean);
	if (own_var) free(var);
	return g;
}

/* A state body: [<NUMMIXES> n] (<MIXTURE> k w gaussian)... | gaussian | ~s */
static int state(struct mmf *m, const char *name)
{
	struct lex *lx = &m->lx;
	if (is(lx, "~s"))
		return ref(m, 's')->index;
	if (is(lx, "<TMIX>") || is(lx, "<DPROB>"))
		bad(lx, "tied-mixture and discrete MMFs are not supported");
	if (is(lx, "<NUMSTREAMS>") || is(lx, "<SWEIGHTS>") || is(lx, "<STREAM>"))
		bad(lx, "several streams are not supported");
	long nmix = 1;
	if (is(lx, "<NUMMIXES>")) {
		next(lx);
		nmix = integer(lx);
		if (nmix < 1 || nmix > 100000) bad(lx, "bad number of mixtures");
	}
	int *g = xmalloc(sizeof(int) * (size_t)nmix);
	float *w = xmalloc(sizeof(float) * (size_t)nmix);
	long got = 0;
	if (!is(lx, "<MIXTURE>")) {
		g[0] = gaussian(m);
		w[0] = 0;
		got = 1;
	} else {
		for (long k = 0; k < nmix; k++) w[k] = -INFINITY, g[k] = -1;
		while (is(lx, "<MIXTURE>")) {
			next(lx);
			long k = integer(lx);
			if (k < 1 || k > nmix) bad(lx, "mixture number out of range");
			double wt = number(lx);
			g[k - 1] = gaussian(m);
			w[k - 1] = wt > 0 ? (float)log(wt) : -INFINITY;
			got++;
		}
	}
	if (got == 0) bad(lx, "a state without a gaussian");
	int s = hmm_add_state(m->set, name, (int)nmix, g, w);
	free(g);
	free(w);
	return s;
}

static int transp(struct mmf *m, const char *name)
{
	struct lex *lx = &m->lx;
	if (is(lx, "~t"))
		return ref(m, 't')->index;
	expect(lx, "<TRANSP>");
	long n = integer(lx);
	if (n < 3 || n > 64) bad(lx, "bad transition matrix size");
	float *a = xmalloc(sizeof(float) * (size_t)(n * n));
	for (long i = 0; i < n * n; i++) {
		double p = number(lx);
		if (p < 0 || p > 1.0001) bad(lx, "a transition probability outside [0, 1]");
		a[i] = p > 0 ? (float)log(p) : -INFINITY;
	}
	int t = hmm_add_trans(m->set, name, (int)n, a);
	free(a);
	return t;
}

static void hmm_body(struct mmf *m, const char *name)
{
	struct lex *lx = &m->lx;
	expect(lx, "<BEGINHMM>");
	options(m);
	expect(lx, "<NUMSTATES>");
	long n = integer(lx);
	if (n < 3 || n > 64) bad(lx, "bad number of states");
	int st[64];
	for (long i = 0; i < n - 2; i++) st[i] = -1;
	while (is(lx, "<STATE>")) {
		next(lx);
		long i = integer(lx);
		if (i < 2 || i > n - 1) bad(lx, "state number out of range");
		st[i - 2] = state(m, NULL);
	}
	for (long i = 0; i < n - 2; i++)
		if (st[i] < 0) bad(lx, "an emitting state is missing");
	int t = transp(m, NULL);
	if (m->set->trans[t].n != n) bad(lx, "transition matrix size differs from <NUMSTATES>");
	if (is(lx, "<DURATION>")) bad(lx, "duration models are not supported");
	expect(lx, "<ENDHMM>");
	if (hmm_find_physical(m->set, name) >= 0) bad(lx, "HMM defined twice");
	hmm_add_model(m->set, name, (int)n, st, t);
}

void htkmmf_read(struct hmm_set *set, const char *path)
{
	struct mmf m = { 0 };
	FILE *f = fopen(path, "rb");
	if (!f)
		die_input(path, 0, "cannot open acoustic model: %s", strerror(errno));
	size_t len = 0, cap = 1 << 16;
	char *text = xmalloc(cap);
	for (size_t got; (got = fread(text + len, 1, cap - len - 1, f)) > 0;) {
		len += got;
		if (len + 1 >= cap) text = xrealloc(text, cap *= 2);
	}
	fclose(f);
	text[len] = 0;
	if (memchr(text, 0, len))
		die_input(path, 0, "not an acoustic model this program reads (binary data, and not a Julius binhmm)");
	hmm_init(set, path);
	m.set = set;
	m.lx = (struct lex){ .path = path, .text = text, .p = text, .line = 1 };
	struct lex *lx = &m.lx;
	next(lx);
	if (!lx->tok[0] || lx->tok[0] != '~')
		die_input(path, 0, "not an acoustic model this program reads (no HTK macro at the start)");
	while (lx->tok[0]) {
		if (lx->tok[0] != '~' || strlen(lx->tok) != 2) bad(lx, "expected a macro (~o, ~h, ~s, ...)");
		char kind = (char)tolower((unsigned char)lx->tok[1]);
		next(lx);
		if (kind == 'o') {
			options(&m);
			continue;
		}
		char name[512];
		snprintf(name, sizeof name, "%s", lx->tok);
		if (!name[0]) bad(lx, "a macro without a name");
		next(lx);
		struct macro *mc = NULL;
		int vlen;
		switch (kind) {
		case 'v':
			if (!is(lx, "<VARIANCE>")) bad(lx, "expected <VARIANCE>");
			mc = add_macro(&m, 'v', name);
			mc->vec = vector(&m, &vlen);
			break;
		case 'u':
			if (!is(lx, "<MEAN>")) bad(lx, "expected <MEAN>");
			mc = add_macro(&m, 'u', name);
			mc->vec = vector(&m, &vlen);
			break;
		case 'm': mc = add_macro(&m, 'm', name); mc->index = gaussian(&m); break;
		case 's': mc = add_macro(&m, 's', name); mc->index = state(&m, name); break;
		case 't': mc = add_macro(&m, 't', name); mc->index = transp(&m, name); break;
		case 'h': hmm_body(&m, name); break;
		default: bad(lx, "unsupported macro type");
		}
	}
	for (size_t i = 0; i < m.nmacros; i++) {
		free(m.macros[i].name);
		free(m.macros[i].vec);
	}
	free(m.macros);
	free(text);
	if (set->param_kind == 0)
		die_input(path, 0, "HTK MMF: no parameter kind (~o <MFCC_...>)");
	hmm_finish(set);
}

void htkmmf_write(const struct hmm_set *set, FILE *out)
{
	char kind[64];
	int d = set->dim;
	fprintf(out, "~o\n<STREAMINFO> 1 %d\n<VECSIZE> %d<NULLD><%s><DIAGC>\n", d, d, hmm_kind_name(set->param_kind, kind));
	for (size_t t = 0; t < set->ntrans; t++) {
		const struct hmm_trans *tr = &set->trans[t];
		fprintf(out, "~t \"T%zu\"\n<TRANSP> %d\n", t, tr->n);
		for (int i = 0; i < tr->n; i++)
			for (int j = 0; j < tr->n; j++)
				fprintf(out, "%.8e%c", tr->logp[i * tr->n + j] > -INFINITY ? exp(tr->logp[i * tr->n + j]) : 0.0,
				        j + 1 < tr->n ? ' ' : '\n');
	}
	for (size_t s = 0; s < set->nstates; s++) {
		const struct hmm_state *st = &set->states[s];
		fprintf(out, "~s \"S%zu\"\n<NUMMIXES> %d\n", s, st->ncomp);
		for (int k = 0; k < st->ncomp; k++) {
			int g = st->gauss[k];
			fprintf(out, "<MIXTURE> %d %.8e\n<MEAN> %d\n", k + 1, exp(st->logw[k]), d);
			for (int i = 0; i < d; i++)
				fprintf(out, "%.8e%c", hmm_gauss_mean(set, g, i), i + 1 < d ? ' ' : '\n');
			fprintf(out, "<VARIANCE> %d\n", d);
			for (int i = 0; i < d; i++)
				fprintf(out, "%.8e%c", 1.0 / hmm_gauss_ivar(set, g, i), i + 1 < d ? ' ' : '\n');
			fprintf(out, "<GCONST> %.8e\n", set->gconst[g]);
		}
	}
	for (size_t h = 0; h < set->nmodels; h++) {
		const struct hmm_model *m = &set->models[h];
		fprintf(out, "~h \"%s\"\n<BEGINHMM>\n<NUMSTATES> %d\n", m->name, m->n);
		for (int i = 0; i < m->n - 2; i++)
			fprintf(out, "<STATE> %d ~s \"S%d\"\n", i + 2, m->state[i]);
		fprintf(out, "~t \"T%d\"\n<ENDHMM>\n", m->trans);
	}
}
