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

bool binhmm_sniff(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return false;
	char head[8] = { 0 };
	size_t n = fread(head, 1, sizeof head, f);
	fclose(f);
	return n == sizeof head && memcmp(head, "JBINHMM", 7) == 0;
}

struct pdf_tables {
	uint32_t ngauss;             /* gaussians in the file */
	uint32_t ncode;              /* codebooks */
	int **code;                  /* codebook -> gaussian ids (set indices) */
	int *code_size;
	int *gauss_map;              /* file gaussian id -> set index */
};

/* One mixture PDF (rd_pdf_sub in Julius): returns a new state index. */
static int rd_pdf(struct rd *r, struct hmm_set *set, const struct pdf_tables *t, const char *name)
{
	int n = rd_short(r);
	int *g;
	if (n == -1) {
		uint32_t c = rd_id(r, t->ncode, false);
		n = t->code_size[c];
		g = xmalloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
		memcpy(g, t->code[c], sizeof(int) * (size_t)n);
	} else {
		if (n <= 0)
			corrupt(r, "a mixture with no component");
		g = xmalloc(sizeof(int) * (size_t)n);
		for (int i = 0; i < n; i++) {
			uint32_t id = rd_id(r, t->ngauss, true);
			g[i] = id == t->ngauss ? -1 : t->gauss_map[id];
		}
	}
	need(r, (size_t)n * 4);
	float *w = xmalloc(sizeof(float) * (size_t)(n > 0 ? n : 1));
	rd_floats(r, w, n);
	for (int i = 0; i < n; i++)
		if (w[i] <= -1e5f)  /* Julius' LOG_ZERO: a pruned component */
			w[i] = -INFINITY;
	int s = hmm_add_state(set, name, n, g, w);
	free(g);
	free(w);
	return s;
}

void binhmm_read(struct hmm_set *set, const char *path)
{
	struct mapfile file;
	if (!mapfile_open(&file, path))
		die_input(path, 0, "cannot open acoustic model: %s", strerror(errno));
	const unsigned char *data = file.data;
	size_t size = file.size;
	struct rd r = { data, data + size, path, "header" };
	hmm_init(set, path);

	if (size < 8 || memcmp(data, "JBINHMM", 7) != 0)
		die_input(path, 0, "not a Julius binary HMM file (no JBINHMM header)");
	const char *head = rd_str(&r);
	bool embed = false, varinv = false, mpdf_macro = false;
	if (strcmp(head, "JBINHMM\n") == 0) {
		/* version 1: nothing more */
	} else if (strcmp(head, "JBINHMMV2") == 0) {
		const char *q = rd_str(&r);
		while (*q == '_') {
			switch (q[1]) {
			case 'P': embed = true; break;
			case 'V': varinv = true; break;
			case 'M': mpdf_macro = true; break;
			default: die_input(path, 0, "binhmm: unknown format qualifier '%c'", q[1]);
			}
			q += 2;
		}
	} else {
		die_input(path, 0, "binhmm: unknown header version");
	}
	if (embed) {
		r.what = "embedded analysis parameters";
		int version = rd_short(&r);
		if (version > 3)
			die_input(path, 0, "binhmm: unknown analysis parameter version %d", version);
		struct hmm_analysis *a = &set->analysis;
		int smp_period = (int)rd_u32(&r), smp_freq = (int)rd_u32(&r);
		int framesize = (int)rd_u32(&r), frameshift = (int)rd_u32(&r);
		if (smp_period == 0 && framesize == 0 && smp_freq != 0 && frameshift != 0) {
			/* written by a 64-bit Julius with 8-byte longs */
			smp_freq = frameshift;
			framesize = (int)rd_u32(&r);
			frameshift = (int)rd_u32(&r);
		}
		a->rate = smp_freq;
		a->window = framesize;
		a->shift = frameshift;
		a->preemph = rd_float(&r);
		a->lifter = (int)rd_u32(&r);
		a->nchan = (int)rd_u32(&r);
		a->delta_window = (int)rd_u32(&r);
		a->accel_window = (int)rd_u32(&r);
		a->sil_floor = rd_float(&r);
		a->escale = rd_float(&r);
		int hipass = (int)rd_u32(&r), lopass = (int)rd_u32(&r);
		a->lo_hz = hipass;      /* Julius: hipass = low cut-off, -1 none */
		a->hi_hz = lopass;
		a->enormal = rd_u32(&r) != 0;
		a->raw_energy = rd_u32(&r) != 0;
		if (version == 1) {
			rd_float(&r);
			rd_float(&r);
		}
		a->zero_mean = rd_u32(&r) != 0;
		if (version >= 3)
			a->use_power = rd_u32(&r) != 0;
		a->nceps = 12;
		set->has_analysis = true;
	}

	r.what = "options";
	int nstream = rd_short(&r);
	int vsize[MAXSTREAMNUM];
	for (int i = 0; i < MAXSTREAMNUM; i++)
		vsize[i] = rd_short(&r);
	int vec_size = rd_short(&r);
	int cov_type = rd_short(&r);
	int dur_type = rd_short(&r);
	int param_type = rd_short(&r) & 0xffff;
	if (nstream != 1)
		die_input(path, 0, "binhmm: %d feature streams (only single-stream models are supported)", nstream);
	if (vec_size <= 0 || vec_size > 1024 || vsize[0] != vec_size)
		corrupt(&r, "a bad vector size");
	if (cov_type != 0)  /* C_DIAG_C */
		die_input(path, 0, "binhmm: covariance kind %d (only diagonal covariances are supported)", cov_type);
	(void)dur_type;
	set->dim = vec_size;
	set->param_kind = (unsigned)param_type;
	need(&r, 1);
	set->tied_mixture = *r.p++ != 0;
	rd_u32(&r);  /* largest mixture count */

	r.what = "transition matrices";
	uint32_t ntr = rd_count(&r, 3);
	for (uint32_t i = 0; i < ntr; i++) {
		const char *name = rd_str(&r);
		int n = rd_short(&r);
		if (n < 2 || n > 64)
			corrupt(&r, "a bad state count");
		need(&r, (size_t)n * (size_t)n * 4);
		float *a = xmalloc(sizeof(float) * (size_t)n * (size_t)n);
		for (int k = 0; k < n * n; k++) {
			float v = rd_float(&r);
			/* log10 in memory, LOG_ZERO (-1000000) for no arc */
			a[k] = v <= -1e5f ? -INFINITY : (float)(v * M_LN10);
		}
		hmm_add_trans(set, name, n, a);
		free(a);
	}

	r.what = "variances";
	uint32_t nvar = rd_count(&r, 3);
	float **var = xcalloc(nvar ? nvar : 1, sizeof(float *));
	for (uint32_t i = 0; i < nvar; i++) {
		rd_str(&r);
		int len = rd_short(&r);
		if (len != vec_size)
			corrupt(&r, "a variance of the wrong length");
		need(&r, (size_t)len * 4);
		var[i] = xmalloc(sizeof(float) * (size_t)len);
		rd_floats(&r, var[i], len);
		for (int k = 0; k < len; k++) {
			if (varinv)
				var[i][k] = var[i][k] > 0 ? 1.0f / var[i][k] : 0;
			if (!(var[i][k] > 0))
				corrupt(&r, "a variance that is not positive");
		}
	}

	r.what = "gaussians";
	struct pdf_tables t = { 0 };
	t.ngauss = rd_count(&r, 11);
	t.gauss_map = xmalloc(sizeof(int) * (t.ngauss ? t.ngauss : 1));
	hmm_reserve_gauss(set, t.ngauss);
	float *mean = xmalloc(sizeof(float) * (size_t)vec_size);
	for (uint32_t i = 0; i < t.ngauss; i++) {
		rd_str(&r);
		int len = rd_short(&r);
		if (len != vec_size)
			corrupt(&r, "a mean of the wrong length");
		need(&r, (size_t)len * 4);
		rd_floats(&r, mean, len);
		uint32_t vid = rd_id(&r, nvar, false);
		float gconst = rd_float(&r);
		t.gauss_map[i] = hmm_add_gauss(set, mean, var[vid], gconst);
	}
	free(mean);
	for (uint32_t i = 0; i < nvar; i++)
		free(var[i]);
	free(var);

	if (set->tied_mixture) {
		r.what = "codebooks";
		t.ncode = rd_count(&r, 5);
		t.code = xcalloc(t.ncode ? t.ncode : 1, sizeof(int *));
		t.code_size = xcalloc(t.ncode ? t.ncode : 1, sizeof(int));
		for (uint32_t i = 0; i < t.ncode; i++) {
			rd_str(&r);
			int n = (int)rd_u32(&r);
			if (n <= 0 || (size_t)n * 4 > (size_t)(r.end - r.p))
				corrupt(&r, "a bad codebook size");
			t.code[i] = xmalloc(sizeof(int) * (size_t)n);
			t.code_size[i] = n;
			for (int k = 0; k < n; k++) {
				uint32_t id = rd_id(&r, t.ngauss, true);
				t.code[i][k] = id == t.ngauss ? -1 : t.gauss_map[id];
			}
		}
	}

	/* mixture PDFs as macros (V2 "_M"): states then point at them */
	uint32_t npdf = 0;
	int *pdf_state = NULL;
	if (mpdf_macro) {
		r.what = "mixture PDFs";
		npdf = rd_count(&r, 5);
		pdf_state = xmalloc(sizeof(int) * (npdf ? npdf : 1));
		for (uint32_t i = 0; i < npdf; i++) {
			const char *name = rd_str(&r);
			rd_short(&r);  /* stream id */
			pdf_state[i] = rd_pdf(&r, set, &t, name);
		}
	}

	r.what = "states";
	uint32_t nst = rd_count(&r, 3);
	int *state_map = xmalloc(sizeof(int) * (nst ? nst : 1));
	for (uint32_t i = 0; i < nst; i++) {
		const char *name = rd_str(&r);
		if (mpdf_macro) {
			uint32_t id = rd_id(&r, npdf, false);
			state_map[i] = pdf_state[id];
			const char *n = name;
			if (*n && !set->states[state_map[i]].name)
				set->states[state_map[i]].name = xstrdup(n);
		} else {
			state_map[i] = rd_pdf(&r, set, &t, name);
		}
	}

	r.what = "HMMs";
	uint32_t nmodel = rd_count(&r, 7);
	for (uint32_t i = 0; i < nmodel; i++) {
		const char *name = rd_str(&r);
		if (!*name)
			corrupt(&r, "an HMM without a name");
		int n = rd_short(&r);
		if (n < 3 || n > 64)
			corrupt(&r, "a bad state count");
		int st[64];
		for (int k = 0; k < n; k++) {
			uint32_t sid = rd_u32(&r);
			/* entry and exit states are written as "none" (id >= count) */
			if (k > 0 && k < n - 1) {
				if (sid >= nst)
					corrupt(&r, "an emitting state that does not exist");
				st[k - 1] = state_map[sid];
			}
		}
		uint32_t tid = rd_id(&r, ntr, false);
		if (set->trans[tid].n != n)
			corrupt(&r, "a transition matrix of the wrong size");
		hmm_add_model(set, name, n, st, (int)tid);
	}
	if (r.p != r.end)
		corrupt(&r, "data after the last HMM");

	for (uint32_t i = 0; i < t.ncode; i++)
		free(t.code[i]);
	free(t.code);
	free(t.code_size);
	free(t.gauss_map);
	free(pdf_state);
	free(state_map);
	mapfile_close(&file);
	hmm_finish(set);
}
