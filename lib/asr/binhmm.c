/* binhmm.c - Julius binary HMM reader (format in binhmm.h). */
#include "asr/binhmm.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/mapfile.h"

#define MAXSTREAMNUM 50

struct rd {
	const unsigned char *p, *end;
	const char *path;
	const char *what;     /* table being read, for messages */
};

static _Noreturn void corrupt(const struct rd *r, const char *why)
{
	die_input(r->path, 0, "corrupt or truncated binhmm file (%s in %s)", why, r->what);
}

static void need(struct rd *r, size_t n)
{
	if ((size_t)(r->end - r->p) < n)
		corrupt(r, "unexpected end of file");
}

static uint32_t rd_u32(struct rd *r)
{
	need(r, 4);
	uint32_t v = (uint32_t)r->p[0] << 24 | (uint32_t)r->p[1] << 16 | (uint32_t)r->p[2] << 8 | r->p[3];
	r->p += 4;
	return v;
}

static int rd_short(struct rd *r)
{
	need(r, 2);
	int v = (int16_t)((uint16_t)(r->p[0] << 8 | r->p[1]));
	r->p += 2;
	return v;
}

static float rd_float(struct rd *r)
{
	uint32_t u = rd_u32(r);
	float f;
	memcpy(&f, &u, 4);
	if (!isfinite(f) && !(isinf(f) && f < 0))
		corrupt(r, "a number that is not finite");
	return f;
}

static void rd_floats(struct rd *r, float *v, int n)
{
	for (int i = 0; i < n; i++)
		v[i] = rd_float(r);
}

/* A NUL-terminated string (at most 4096 bytes). */
static const char *rd_str(struct rd *r)
{
	const unsigned char *z = memchr(r->p, 0, (size_t)(r->end - r->p) < 4096 ? (size_t)(r->end - r->p) : 4096);
	if (!z)
		corrupt(r, "an unterminated name");
	const char *s = (const char *)r->p;
	r->p = z + 1;
	return s;
}

/* A table size, bounded by what the rest of the file could hold. */
static uint32_t rd_count(struct rd *r, size_t min_entry)
{
	uint32_t n = rd_u32(r);
	if ((size_t)n * min_entry > (size_t)(r->end - r->p))
		corrupt(r, "a table larger than the file");
	return n;
}

static uint32_t rd_id(struct rd *r, uint32_t limit, bool none_ok)
{
	uint32_t id = rd_u32(r);
	if (id > limit || (id == limit && !none_ok))
		corrupt(r, "an index out of range");
	return id;
}

bool binhmm_sniff(const char *path) { return file_has_magic(path, "JBINHMM", 7); }

/* What binhmm_read keeps between the sections of one file. */
struct reader {
	struct rd r;
	struct hmm_set *set;
	bool embed, varinv, mpdf_macro;  /* the V2 qualifiers _P _V _M */
	int vec_size;
	uint32_t ntrans;
	uint32_t nvar;
	float **var;                 /* the variances (not inverted), per file id */
	uint32_t ngauss;             /* gaussians in the file */
	const unsigned char **gauss_at;  /* where each one's mean starts in the file */
	int *gauss_map;              /* file gaussian id -> set index */
	uint32_t ncode;              /* codebooks */
	int **code;                  /* codebook -> gaussian ids (set indices) */
	int *code_size;
	uint32_t npdf;               /* mixture PDFs as macros (_M) */
	int *pdf_state;              /* PDF id -> state index */
	uint32_t nstates;
	int *state_map;              /* file state id -> state index */
};

/* The header: "JBINHMM\n", or "JBINHMMV2" and its qualifiers. */
static void read_header(struct reader *b)
{
	const char *path = b->r.path;
	if ((size_t)(b->r.end - b->r.p) < 8 || memcmp(b->r.p, "JBINHMM", 7) != 0)
		die_input(path, 0, "not a Julius binary HMM file (no JBINHMM header)");
	const char *head = rd_str(&b->r);
	if (strcmp(head, "JBINHMM\n") == 0)
		return;   /* version 1: nothing more */
	if (strcmp(head, "JBINHMMV2") != 0)
		die_input(path, 0, "binhmm: unknown header version");
	for (const char *q = rd_str(&b->r); *q == '_'; q += 2)
		switch (q[1]) {
		case 'P': b->embed = true; break;
		case 'V': b->varinv = true; break;
		case 'M': b->mpdf_macro = true; break;
		default: die_input(path, 0, "binhmm: unknown format qualifier '%c'", q[1]);
		}
}

/* The embedded analysis parameters (_P). */
static void read_analysis(struct reader *b)
{
	struct rd *r = &b->r;
	r->what = "embedded analysis parameters";
	int version = rd_short(r);
	if (version > 3)
		die_input(r->path, 0, "binhmm: unknown analysis parameter version %d", version);
	struct hmm_analysis *a = &b->set->analysis;
	int smp_period = (int)rd_u32(r), smp_freq = (int)rd_u32(r);
	int framesize = (int)rd_u32(r), frameshift = (int)rd_u32(r);
	if (smp_period == 0 && framesize == 0 && smp_freq != 0 && frameshift != 0) {
		/* written by a 64-bit Julius with 8-byte longs */
		smp_freq = frameshift;
		framesize = (int)rd_u32(r);
		frameshift = (int)rd_u32(r);
	}
	a->rate = smp_freq;
	a->window = framesize;
	a->shift = frameshift;
	a->preemph = rd_float(r);
	a->lifter = (int)rd_u32(r);
	a->nchan = (int)rd_u32(r);
	a->delta_window = (int)rd_u32(r);
	a->accel_window = (int)rd_u32(r);
	a->sil_floor = rd_float(r);
	a->escale = rd_float(r);
	int hipass = (int)rd_u32(r), lopass = (int)rd_u32(r);
	a->lo_hz = hipass;      /* Julius: hipass = low cut-off, -1 none */
	a->hi_hz = lopass;
	a->enormal = rd_u32(r) != 0;
	a->raw_energy = rd_u32(r) != 0;
	if (version == 1) {
		rd_float(r);
		rd_float(r);
	}
	a->zero_mean = rd_u32(r) != 0;
	if (version >= 3)
		a->use_power = rd_u32(r) != 0;
	a->nceps = 12;
	b->set->has_analysis = true;
}

/* The options: streams, vector size, covariance and parameter kinds, the
 * tied-mixture flag. */
static void read_options(struct reader *b)
{
	struct rd *r = &b->r;
	r->what = "options";
	int nstream = rd_short(r);
	int vsize[MAXSTREAMNUM];
	for (int i = 0; i < MAXSTREAMNUM; i++)
		vsize[i] = rd_short(r);
	int vec_size = rd_short(r);
	int cov_type = rd_short(r);
	rd_short(r);   /* duration kind: unused */
	int param_type = rd_short(r) & 0xffff;
	if (nstream != 1)
		die_input(r->path, 0, "binhmm: %d feature streams (only single-stream models are supported)", nstream);
	if (vec_size <= 0 || vec_size > 1024 || vsize[0] != vec_size)
		corrupt(r, "a bad vector size");
	if (cov_type != 0)  /* C_DIAG_C */
		die_input(r->path, 0, "binhmm: covariance kind %d (only diagonal covariances are supported)", cov_type);
	b->vec_size = vec_size;
	b->set->dim = vec_size;
	b->set->param_kind = (unsigned)param_type;
	need(r, 1);
	b->set->tied_mixture = *r->p++ != 0;
	rd_u32(r);  /* largest mixture count */
}

static void read_transitions(struct reader *b)
{
	struct rd *r = &b->r;
	r->what = "transition matrices";
	b->ntrans = rd_count(r, 3);
	for (uint32_t i = 0; i < b->ntrans; i++) {
		const char *name = rd_str(r);
		int n = rd_short(r);
		if (n < 2 || n > 64)
			corrupt(r, "a bad state count");
		need(r, (size_t)n * (size_t)n * 4);
		float a[64 * 64];
		for (int k = 0; k < n * n; k++) {
			float v = rd_float(r);
			/* log10 in memory, LOG_ZERO (-1000000) for no arc */
			a[k] = v <= -1e5f ? -INFINITY : (float)(v * M_LN10);
		}
		hmm_add_trans(b->set, name, n, a);
	}
}

static void read_variances(struct reader *b)
{
	struct rd *r = &b->r;
	r->what = "variances";
	b->nvar = rd_count(r, 3);
	b->var = xcalloc(b->nvar ? b->nvar : 1, sizeof(float *));
	for (uint32_t i = 0; i < b->nvar; i++) {
		rd_str(r);
		int len = rd_short(r);
		if (len != b->vec_size)
			corrupt(r, "a variance of the wrong length");
		need(r, (size_t)len * 4);
		b->var[i] = xmalloc(sizeof(float) * (size_t)len);
		rd_floats(r, b->var[i], len);
		for (int k = 0; k < len; k++) {
			if (b->varinv)
				b->var[i][k] = b->var[i][k] > 0 ? 1.0f / b->var[i][k] : 0;
			if (!(b->var[i][k] > 0))
				corrupt(r, "a variance that is not positive");
		}
	}
}

/* The gaussians' table, checked and remembered by position: they enter
 * the set in place_gaussians, once the codebooks are known. */
static void read_gaussians(struct reader *b)
{
	struct rd *r = &b->r;
	r->what = "gaussians";
	b->ngauss = rd_count(r, 11);
	b->gauss_at = xmalloc(sizeof *b->gauss_at * (b->ngauss ? b->ngauss : 1));
	for (uint32_t i = 0; i < b->ngauss; i++) {
		rd_str(r);
		int len = rd_short(r);
		if (len != b->vec_size)
			corrupt(r, "a mean of the wrong length");
		need(r, (size_t)len * 4);
		b->gauss_at[i] = r->p;
		for (int k = 0; k < len; k++)
			rd_float(r);
		rd_id(r, b->nvar, false);
		rd_float(r);   /* gconst */
	}
}

/* The tied-mixture codebooks, as file gaussian ids for now. */
static void read_codebooks(struct reader *b)
{
	struct rd *r = &b->r;
	r->what = "codebooks";
	b->ncode = rd_count(r, 5);
	b->code = xcalloc(b->ncode ? b->ncode : 1, sizeof(int *));
	b->code_size = xcalloc(b->ncode ? b->ncode : 1, sizeof(int));
	for (uint32_t i = 0; i < b->ncode; i++) {
		rd_str(r);
		int n = (int)rd_u32(r);
		if (n <= 0 || (size_t)n * 4 > (size_t)(r->end - r->p))
			corrupt(r, "a bad codebook size");
		b->code[i] = xmalloc(sizeof(int) * (size_t)n);
		b->code_size[i] = n;
		for (int k = 0; k < n; k++) {
			uint32_t id = rd_id(r, b->ngauss, true);
			b->code[i][k] = id == b->ngauss ? -1 : (int)id;
		}
	}
}

/* One gaussian of the file into the set (its record was checked). */
static int add_gaussian(struct reader *b, uint32_t id)
{
	struct rd g = b->r;
	g.p = b->gauss_at[id];
	float mean[1024];
	rd_floats(&g, mean, b->vec_size);
	uint32_t vid = rd_u32(&g);
	float gconst = rd_float(&g);
	return hmm_add_gauss(b->set, mean, b->var[vid], gconst);
}

/* The gaussians into the set: each codebook's members side by side (in
 * the order of the codebooks), then the others in file order.  A
 * codebook's gaussians then fill whole blocks of HMM_BLOCK instead of
 * lying scattered over 50 of them (the segmentation kit's PTM model), so
 * a state's scorer computes its own gaussians, not 8 times as many. */
static void place_gaussians(struct reader *b)
{
	hmm_reserve_gauss(b->set, b->ngauss);
	b->gauss_map = xmalloc(sizeof(int) * (b->ngauss ? b->ngauss : 1));
	for (uint32_t i = 0; i < b->ngauss; i++)
		b->gauss_map[i] = -1;
	for (uint32_t c = 0; c < b->ncode; c++)
		for (int k = 0; k < b->code_size[c]; k++) {
			int id = b->code[c][k];
			if (id >= 0 && b->gauss_map[id] < 0)
				b->gauss_map[id] = add_gaussian(b, (uint32_t)id);
		}
	for (uint32_t i = 0; i < b->ngauss; i++)
		if (b->gauss_map[i] < 0)
			b->gauss_map[i] = add_gaussian(b, i);
	/* the codebooks in set indices: as the file lists them ("none" as -1:
	 * a PDF's weights follow that order), and into the set without the
	 * nones */
	int *members = xmalloc(sizeof(int) * (b->ngauss ? b->ngauss : 1));
	for (uint32_t c = 0; c < b->ncode; c++) {
		int n = 0;
		for (int k = 0; k < b->code_size[c]; k++)
			if (b->code[c][k] >= 0)
				members[n++] = b->code[c][k] = b->gauss_map[b->code[c][k]];
		hmm_add_codebook(b->set, n, members);
	}
	free(members);
	if (b->ncode)
		b->set->tmix = HMM_TMIX_DEFAULT;
}

/* One mixture PDF (rd_pdf_sub in Julius): returns a new state index. */
static int read_pdf(struct reader *b, const char *name)
{
	struct rd *r = &b->r;
	int n = rd_short(r), c = -1;
	int *g;
	if (n == -1) {
		c = (int)rd_id(r, b->ncode, false);
		n = b->code_size[c];
		g = xmalloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
		memcpy(g, b->code[c], sizeof(int) * (size_t)n);
	} else {
		if (n <= 0)
			corrupt(r, "a mixture with no component");
		g = xmalloc(sizeof(int) * (size_t)n);
		for (int i = 0; i < n; i++) {
			uint32_t id = rd_id(r, b->ngauss, true);
			g[i] = id == b->ngauss ? -1 : b->gauss_map[id];
		}
	}
	need(r, (size_t)n * 4);
	float *w = xmalloc(sizeof(float) * (size_t)(n > 0 ? n : 1));
	rd_floats(r, w, n);
	for (int i = 0; i < n; i++)
		if (w[i] <= -1e5f)  /* Julius' LOG_ZERO: a pruned component */
			w[i] = -INFINITY;
	int s = hmm_add_state(b->set, name, n, g, w);
	b->set->states[s].codebook = c;
	free(g);
	free(w);
	return s;
}

/* Mixture PDFs as macros (V2 "_M"): the states then point at them. */
static void read_mixture_pdfs(struct reader *b)
{
	struct rd *r = &b->r;
	r->what = "mixture PDFs";
	b->npdf = rd_count(r, 5);
	b->pdf_state = xmalloc(sizeof(int) * (b->npdf ? b->npdf : 1));
	for (uint32_t i = 0; i < b->npdf; i++) {
		const char *name = rd_str(r);
		rd_short(r);  /* stream id */
		b->pdf_state[i] = read_pdf(b, name);
	}
}

static void read_states(struct reader *b)
{
	struct rd *r = &b->r;
	r->what = "states";
	b->nstates = rd_count(r, 3);
	b->state_map = xmalloc(sizeof(int) * (b->nstates ? b->nstates : 1));
	for (uint32_t i = 0; i < b->nstates; i++) {
		const char *name = rd_str(r);
		if (!b->mpdf_macro) {
			b->state_map[i] = read_pdf(b, name);
			continue;
		}
		uint32_t id = rd_id(r, b->npdf, false);
		struct hmm_state *st = &b->set->states[b->pdf_state[id]];
		b->state_map[i] = b->pdf_state[id];
		if (*name && !st->name)
			st->name = xstrdup(name);
	}
}

static void read_models(struct reader *b)
{
	struct rd *r = &b->r;
	r->what = "HMMs";
	uint32_t nmodel = rd_count(r, 7);
	for (uint32_t i = 0; i < nmodel; i++) {
		const char *name = rd_str(r);
		if (!*name)
			corrupt(r, "an HMM without a name");
		int n = rd_short(r);
		if (n < 3 || n > 64)
			corrupt(r, "a bad state count");
		int st[64];
		for (int k = 0; k < n; k++) {
			uint32_t sid = rd_u32(r);
			/* entry and exit states are written as "none" (id >= count) */
			if (k > 0 && k < n - 1) {
				if (sid >= b->nstates)
					corrupt(r, "an emitting state that does not exist");
				st[k - 1] = b->state_map[sid];
			}
		}
		uint32_t tid = rd_id(r, b->ntrans, false);
		if (b->set->trans[tid].n != n)
			corrupt(r, "a transition matrix of the wrong size");
		hmm_add_model(b->set, name, n, st, (int)tid);
	}
	if (r->p != r->end)
		corrupt(r, "data after the last HMM");
}

static void reader_free(struct reader *b)
{
	for (uint32_t i = 0; i < b->nvar; i++)
		free(b->var[i]);
	free(b->var);
	for (uint32_t i = 0; i < b->ncode; i++)
		free(b->code[i]);
	free(b->code);
	free(b->code_size);
	free(b->gauss_at);
	free(b->gauss_map);
	free(b->pdf_state);
	free(b->state_map);
}

void binhmm_read(struct hmm_set *set, const char *path)
{
	struct mapfile file;
	if (!mapfile_open(&file, path))
		die_input(path, 0, "cannot open acoustic model: %s", strerror(errno));
	hmm_init(set, path);
	struct reader b = { .r = { file.data, file.data + file.size, path, "header" }, .set = set };
	read_header(&b);
	if (b.embed)
		read_analysis(&b);
	read_options(&b);
	read_transitions(&b);
	read_variances(&b);
	read_gaussians(&b);
	if (set->tied_mixture)
		read_codebooks(&b);
	place_gaussians(&b);
	if (b.mpdf_macro)
		read_mixture_pdfs(&b);
	read_states(&b);
	read_models(&b);
	reader_free(&b);
	mapfile_close(&file);
	hmm_finish(set);
}
