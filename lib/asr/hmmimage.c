/* hmmimage.c - compiled model images, written and mapped (see hmmimage.h). */
#include "asr/hmmimage.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/imagefile.h"
#include "util/mapfile.h"
#include "util/output.h"

#define IMAGE_MAGIC "IFACEHMM"
#define IMAGE_VERSION 3   /* 2: the hashes are XXH3-64 (libxxhash); 3: the tables as they lie in memory, linked */
#define IMAGE_ALIGN 64
#define NO_NAME 0xffffffffu

enum {
	SEC_GCONST, SEC_BMEAN, SEC_BIVAR, SEC_STATE, SEC_COMP_GAUSS, SEC_COMP_LOGW,
	SEC_CB_AT, SEC_CB_GAUSS, SEC_CB_BLOCK_AT, SEC_CB_BLOCK, SEC_CB_DENSE, SEC_ST_BLOCK_AT, SEC_ST_BLOCK,
	SEC_TRANS, SEC_TRANS_P, SEC_MODEL, SEC_MODEL_STATE, SEC_LOGICAL, SEC_POOL, NSEC
};
static const char *const sec_name[NSEC] = {
	"gconst", "means", "variances", "states", "components", "weights",
	"codebooks", "codebook gaussians", "codebook blocks", "codebook block list", "codebook flags",
	"state blocks", "state block list", "transitions", "transition values", "HMMs", "HMM states",
	"logical names", "names",
};

struct image_header {
	char magic[8];
	uint32_t version, byte_order;
	uint8_t size_of_size_t, size_of_int, size_of_bool, size_of_float;
	uint32_t flags;      /* IMG_* */
	int32_t dim, tmix;
	uint32_t param_kind, pad;
	char frontend[16];
	struct hmm_analysis analysis;
	uint64_t ngauss, gauss_cap, nstates, ncodebooks, ntrans, nmodels, nlogical;
	uint64_t sec_off[NSEC], sec_len[NSEC];
	struct image_source source[2];   /* the model, the logical list (size 0, NO_NAME: none) */
	/* hashes of the file after the header: the gaussians' parameters
	 * (gconst, means, variances), the rest (the table of states, HMMs and
	 * names), so that a message can say which is damaged */
	uint64_t param_hash, table_hash;
	/* the address the tables' pointers were written for (image_link_base)
	 * and the layout of the structs they are (table_layout()) */
	uint64_t link_base, layout;
	uint64_t header_hash;            /* of the header with this field 0 */
};
enum { IMG_ANALYSIS = 1, IMG_TIED = 2 };

/* Where an image asks to be mapped, so that its tables' pointers are
 * right as they lie: one of 1024 slots of 4 GiB from 32 TiB up, picked by
 * its model's hash (two images loaded together rarely share one), far
 * from where Linux puts programs, libraries, the heap and the stack on
 * x86-64 and AArch64.  Mapped elsewhere (the slot taken, another kind of
 * system), the tables are copied with their pointers moved. */
#define LINK_REGION HMMIMAGE_LINK_REGION
#define LINK_SLOT 0x100000000ull
static uint64_t image_link_base(uint64_t model_hash)
{
	return UINTPTR_MAX > LINK_REGION + 1024 * LINK_SLOT ? LINK_REGION + model_hash % 1024 * LINK_SLOT : 0;
}

/* Where the writer put each table entry's name and lists (the tables
 * themselves are struct hmm_state, hmm_trans and hmm_model, linked once
 * the sections are laid out). */
struct state_at { uint32_t name, gauss, logw; };   /* gauss NO_NAME: its codebook's gaussians */
struct list_at { uint32_t name, at; };
struct image_logical { uint32_t name; int32_t model; };

/* The sizes and field offsets of the structs the tables are, hashed: an
 * image of another layout (hmm.h changed) is refused. */
static uint64_t table_layout(void)
{
	const uint16_t layout[] = {
		sizeof(struct hmm_state), offsetof(struct hmm_state, name), offsetof(struct hmm_state, codebook),
		offsetof(struct hmm_state, ascending), offsetof(struct hmm_state, ncomp), offsetof(struct hmm_state, gauss),
		offsetof(struct hmm_state, logw),
		sizeof(struct hmm_trans), offsetof(struct hmm_trans, name), offsetof(struct hmm_trans, n),
		offsetof(struct hmm_trans, logp),
		sizeof(struct hmm_model), offsetof(struct hmm_model, name), offsetof(struct hmm_model, n),
		offsetof(struct hmm_model, state), offsetof(struct hmm_model, trans),
	};
	return image_hash(layout, sizeof layout);
}

/* The pointer to entry at (elem bytes each) of section sec of an image
 * mapped at h->link_base, as the tables store it. */
static void *linked(const struct image_header *h, int sec, size_t at, size_t elem)
{
	return (void *)(uintptr_t)(h->link_base + h->sec_off[sec] + at * elem);
}

static char *linked_name(const struct image_header *h, uint32_t name)
{
	return name == NO_NAME ? NULL : linked(h, SEC_POOL, name, 1);
}

/* A tied state whose components are its codebook's gaussians in order
 * (all of the triphone model's): its list is not stored again. */
static bool shares_codebook(const struct hmm_set *set, const struct hmm_state *s)
{
	if (s->codebook < 0)
		return false;
	size_t at = set->codebook_at[s->codebook], n = set->codebook_at[s->codebook + 1] - at;
	return (size_t)s->ncomp <= n && memcmp(s->gauss, set->codebook_gauss + at, sizeof(int) * (size_t)s->ncomp) == 0;
}

bool hmmimage_sniff(const char *path) { return file_has_magic(path, IMAGE_MAGIC, 8); }

char *hmmimage_path_for(const char *model_path) { return image_path_beside(model_path, HMMIMAGE_SUFFIX); }

/* ---- writing ---- */

struct pool {
	char *d;
	size_t n, cap;
};

static uint32_t pool_add(struct pool *p, const char *s)
{
	if (!s)
		return NO_NAME;
	size_t len = strlen(s) + 1;
	GROW(p->d, p->cap, p->n + len);
	memcpy(p->d + p->n, s, len);
	uint32_t at = (uint32_t)p->n;
	p->n += len;
	return at;
}

struct section {
	const void *data;
	size_t len;
	void *own;           /* made here: freed after writing */
};

static void source_of(struct image_source *src, struct pool *pool, const char *path, const char *out)
{
	memset(src, 0, sizeof *src);
	src->name = NO_NAME;
	if (!path)
		return;
	char *name = image_source_record(src, path, out);
	src->name = pool_add(pool, name);
	free(name);
}

static int cmp_logical_names(const void *a, const void *b, void *pool)
{
	const struct image_logical *x = a, *y = b;
	return strcmp((const char *)pool + x->name, (const char *)pool + y->name);
}

void hmmimage_seal(unsigned char *img, size_t size)
{
	struct image_header h;
	if (size < sizeof h)
		return;
	memcpy(&h, img, sizeof h);
	size_t hsize = (size_t)h.sec_off[0], tab = (size_t)h.sec_off[SEC_STATE];
	if (hsize < sizeof h || tab < hsize || tab > size)
		return;
	h.table_hash = image_hash(img + tab, size - tab);
	h.header_hash = 0;
	h.header_hash = image_hash(&h, sizeof h);
	memcpy(img, &h, sizeof h);
}

void hmmimage_write(const struct hmm_set *set, const char *model_path, const char *list_path, const char *out)
{
	if (set->hooks)
		die_usage("%s: only Julius and HTK models can be compiled (not a CMU Sphinx model)", set->source);
	struct image_header h;
	memset(&h, 0, sizeof h);
	memcpy(h.magic, IMAGE_MAGIC, 8);
	h.version = IMAGE_VERSION;
	h.byte_order = IMAGE_BYTE_ORDER;
	h.size_of_size_t = sizeof(size_t);
	h.size_of_int = sizeof(int);
	h.size_of_bool = sizeof(bool);
	h.size_of_float = sizeof(float);
	h.flags = (set->has_analysis ? IMG_ANALYSIS : 0) | (set->tied_mixture ? IMG_TIED : 0);
	h.dim = set->dim;
	h.tmix = set->tmix;
	h.param_kind = set->param_kind;
	memcpy(h.frontend, set->frontend, sizeof h.frontend);
	h.analysis = set->analysis;
	size_t gcap = (set->ngauss + HMM_BLOCK - 1) / HMM_BLOCK * HMM_BLOCK, dim = (size_t)set->dim;
	h.ngauss = set->ngauss;
	h.gauss_cap = gcap;
	h.nstates = set->nstates;
	h.ncodebooks = set->ncodebooks;
	h.ntrans = set->ntrans;
	h.nmodels = set->nmodels;
	h.nlogical = set->nlogical;

	struct pool pool = { 0 };
	pool_add(&pool, "");   /* offset 0: the empty name */
	struct section sec[NSEC] = { 0 };
	sec[SEC_GCONST] = (struct section){ set->gconst, sizeof(float) * gcap, NULL };
	sec[SEC_BMEAN] = (struct section){ set->bmean, sizeof(float) * gcap * dim, NULL };
	sec[SEC_BIVAR] = (struct section){ set->bivar, sizeof(float) * gcap * dim, NULL };
	size_t ncomp = 0, ns = set->nstates, nt = set->ntrans, nm = set->nmodels;
	for (size_t i = 0; i < ns; i++)
		ncomp += (size_t)set->states[i].ncomp;
	struct state_at *st = xcalloc(ns + 1, sizeof *st);
	int *cg = xmalloc(sizeof(int) * (ncomp + 1));
	float *cw = xmalloc(sizeof(float) * (ncomp + 1));
	size_t ng = 0;
	for (size_t i = 0, at = 0; i < ns; i++) {
		const struct hmm_state *s = &set->states[i];
		st[i] = (struct state_at){ pool_add(&pool, s->name), NO_NAME, (uint32_t)at };
		if (!shares_codebook(set, s)) {
			st[i].gauss = (uint32_t)ng;
			memcpy(cg + ng, s->gauss, sizeof(int) * (size_t)s->ncomp);
			ng += (size_t)s->ncomp;
		}
		memcpy(cw + at, s->logw, sizeof(float) * (size_t)s->ncomp);
		at += (size_t)s->ncomp;
	}
	sec[SEC_STATE] = (struct section){ NULL, sizeof(struct hmm_state) * ns, NULL };   /* linked below */
	sec[SEC_COMP_GAUSS] = (struct section){ cg, sizeof(int) * ng, cg };
	sec[SEC_COMP_LOGW] = (struct section){ cw, sizeof(float) * ncomp, cw };
	size_t ncb = set->ncodebooks;
	sec[SEC_CB_AT] = (struct section){ set->codebook_at, ncb ? sizeof(size_t) * (ncb + 1) : 0, NULL };
	sec[SEC_CB_GAUSS] = (struct section){ set->codebook_gauss, ncb ? sizeof(int) * set->codebook_at[ncb] : 0, NULL };
	sec[SEC_CB_BLOCK_AT] = (struct section){ set->codebook_block_at, sizeof(size_t) * (ncb + 1), NULL };
	sec[SEC_CB_BLOCK] = (struct section){ set->codebook_block, sizeof(size_t) * set->codebook_block_at[ncb], NULL };
	sec[SEC_CB_DENSE] = (struct section){ set->codebook_dense, sizeof(bool) * ncb, NULL };
	sec[SEC_ST_BLOCK_AT] = (struct section){ set->state_block_at, sizeof(size_t) * (set->nstates + 1), NULL };
	sec[SEC_ST_BLOCK] = (struct section){ set->state_block, sizeof(size_t) * set->state_block_at[set->nstates], NULL };
	size_t np = 0;
	for (size_t i = 0; i < set->ntrans; i++)
		np += (size_t)set->trans[i].n * (size_t)set->trans[i].n;
	struct list_at *tr = xcalloc(nt + 1, sizeof *tr);
	float *tp = xmalloc(sizeof(float) * (np + 1));
	for (size_t i = 0, at = 0; i < nt; i++) {
		const struct hmm_trans *t = &set->trans[i];
		tr[i] = (struct list_at){ pool_add(&pool, t->name), (uint32_t)at };
		memcpy(tp + at, t->logp, sizeof(float) * (size_t)t->n * (size_t)t->n);
		at += (size_t)t->n * (size_t)t->n;
	}
	sec[SEC_TRANS] = (struct section){ NULL, sizeof(struct hmm_trans) * nt, NULL };
	sec[SEC_TRANS_P] = (struct section){ tp, sizeof(float) * np, tp };
	size_t nms = 0;
	for (size_t i = 0; i < set->nmodels; i++)
		nms += (size_t)set->models[i].n - 2;
	struct list_at *mo = xcalloc(nm + 1, sizeof *mo);
	int *ms = xmalloc(sizeof(int) * (nms + 1));
	for (size_t i = 0, at = 0; i < nm; i++) {
		const struct hmm_model *m = &set->models[i];
		mo[i] = (struct list_at){ pool_add(&pool, m->name), (uint32_t)at };
		memcpy(ms + at, m->state, sizeof(int) * (size_t)(m->n - 2));
		at += (size_t)m->n - 2;
	}
	sec[SEC_MODEL] = (struct section){ NULL, sizeof(struct hmm_model) * nm, NULL };
	sec[SEC_MODEL_STATE] = (struct section){ ms, sizeof(int) * nms, ms };
	struct image_logical *lg = xcalloc(set->nlogical + 1, sizeof *lg);
	for (size_t i = 0; i < set->nlogical; i++)
		lg[i] = (struct image_logical){ pool_add(&pool, hmm_logical_name(set, i)), hmm_logical_model(set, i) };
	qsort_r(lg, set->nlogical, sizeof *lg, cmp_logical_names, pool.d);
	sec[SEC_LOGICAL] = (struct section){ lg, sizeof *lg * set->nlogical, lg };
	source_of(&h.source[0], &pool, model_path, out);
	source_of(&h.source[1], &pool, list_path, out);
	sec[SEC_POOL] = (struct section){ pool.d, pool.n, NULL };

	/* lay the sections out after the header, each aligned */
	size_t at = (sizeof h + IMAGE_ALIGN - 1) / IMAGE_ALIGN * IMAGE_ALIGN;
	for (int k = 0; k < NSEC; k++) {
		h.sec_off[k] = at;
		h.sec_len[k] = sec[k].len;
		at = (at + sec[k].len + IMAGE_ALIGN - 1) / IMAGE_ALIGN * IMAGE_ALIGN;
	}
	size_t total = at;
	if (total >= LINK_SLOT)
		die_usage("%s: a model image of %zu bytes is too large (at most %llu)", model_path, total, (unsigned long long)LINK_SLOT);
	h.link_base = image_link_base(h.source[0].hash);
	h.layout = table_layout();

	/* the tables, their pointers linked for an image mapped at link_base */
	struct hmm_state *ts = xcalloc(ns + 1, sizeof *ts);
	for (size_t i = 0; i < ns; i++) {
		const struct hmm_state *s = &set->states[i];
		memcpy(&ts[i], s, sizeof *s);
		ts[i].name = linked_name(&h, st[i].name);
		ts[i].gauss = st[i].gauss == NO_NAME ? linked(&h, SEC_CB_GAUSS, set->codebook_at[s->codebook], sizeof(int))
		                                     : linked(&h, SEC_COMP_GAUSS, st[i].gauss, sizeof(int));
		ts[i].logw = linked(&h, SEC_COMP_LOGW, st[i].logw, sizeof(float));
	}
	struct hmm_trans *tt = xcalloc(nt + 1, sizeof *tt);
	for (size_t i = 0; i < nt; i++) {
		memcpy(&tt[i], &set->trans[i], sizeof *tt);
		tt[i].name = linked_name(&h, tr[i].name);
		tt[i].logp = linked(&h, SEC_TRANS_P, tr[i].at, sizeof(float));
	}
	struct hmm_model *tm = xcalloc(nm + 1, sizeof *tm);
	for (size_t i = 0; i < nm; i++) {
		memcpy(&tm[i], &set->models[i], sizeof *tm);
		tm[i].name = linked_name(&h, mo[i].name);
		tm[i].state = linked(&h, SEC_MODEL_STATE, mo[i].at, sizeof(int));
	}
	sec[SEC_STATE] = (struct section){ ts, sizeof *ts * ns, ts };
	sec[SEC_TRANS] = (struct section){ tt, sizeof *tt * nt, tt };
	sec[SEC_MODEL] = (struct section){ tm, sizeof *tm * nm, tm };
	free(st);
	free(tr);
	free(mo);

	unsigned char *img = xcalloc(total, 1);
	for (int k = 0; k < NSEC; k++)
		if (sec[k].len)
			memcpy(img + h.sec_off[k], sec[k].data, sec[k].len);
	h.param_hash = image_hash(img + h.sec_off[0], h.sec_off[SEC_STATE] - h.sec_off[0]);
	memcpy(img, &h, sizeof h);
	hmmimage_seal(img, total);
	write_file_atomic(out, img, total);
	free(img);
	for (int k = 0; k < NSEC; k++)
		free(sec[k].own);
	free(pool.d);
}

/* ---- reading ---- */

static _Noreturn void bad_image(const char *path, const char *why) { image_bad(path, "model", why); }

/* Section k as n entries of elem bytes (the length must be that). */
static const void *section(const struct image_header *h, const struct mapfile *m, const char *path, int k, size_t n,
                           size_t elem)
{
	if (!image_section_fits(h->sec_off[k], h->sec_len[k], m->size, IMAGE_ALIGN, 0, 0))
		bad_image(path, sec_name[k]);
	if (!image_section_fits(h->sec_off[k], h->sec_len[k], m->size, IMAGE_ALIGN, n, elem)) {
		char why[96];
		snprintf(why, sizeof why, "the %s have the wrong length", sec_name[k]);
		bad_image(path, why);
	}
	return m->data + h->sec_off[k];
}

static const char *pool_name(const char *pool, size_t pool_len, uint32_t at, const char *path)
{
	if (at == NO_NAME)
		return NULL;
	if (at >= pool_len)
		bad_image(path, "a name outside the names");
	return pool + at;
}

static void check_index(long v, size_t limit, const char *path, const char *what)
{
	if (v < 0 || (size_t)v >= limit) {
		char why[96];
		snprintf(why, sizeof why, "%s out of range", what);
		bad_image(path, why);
	}
}

/* Index list[0..n) each < limit (a negative one is a large unsigned: one
 * comparison of the largest, a loop that vectorises). */
static void check_indices(const int *list, size_t n, size_t limit, const char *path, const char *what)
{
	unsigned largest = 0;
	for (size_t i = 0; i < n; i++)
		largest = (unsigned)list[i] > largest ? (unsigned)list[i] : largest;
	if (n)
		check_index((long)largest > INT32_MAX ? -1 : (long)largest, limit, path, what);
}

/* The same for size_t indices. */
static void check_sizes(const size_t *list, size_t n, size_t limit, const char *path, const char *what)
{
	size_t largest = 0;
	for (size_t i = 0; i < n; i++)
		largest = list[i] > largest ? list[i] : largest;
	if (n && largest >= limit)
		check_index(-1, limit, path, what);
}

/* Offsets at[0..n] ascending from 0 to total. */
static void check_offsets(const size_t *at, size_t n, size_t total, const char *path, const char *what)
{
	if (at[0] != 0 || at[n] != total)
		bad_image(path, what);
	for (size_t i = 0; i < n; i++)
		if (at[i + 1] < at[i])
			bad_image(path, what);
}

/* No NaN among v[0..n) (a weight or transition of a damaged table). */
static void check_numbers(const float *v, size_t n, const char *path, const char *what)
{
	image_check_numbers(v, n, path, "model", what);
}

/* What relinking a table's pointers needs: the image as mapped. */
struct linking {
	const struct image_header *h;
	const struct mapfile *m;
	const char *path;
};

/* Whether p, a pointer as the tables store it, points into section k. */
static bool points_into(const struct image_header *h, const void *p, int k)
{
	uint64_t v = (uint64_t)(uintptr_t)p - h->link_base;   /* wraps below link_base: out of every section */
	return v >= h->sec_off[k] && v - h->sec_off[k] < h->sec_len[k];
}

/* p, a pointer as the tables store it, as a pointer into the image as
 * mapped: it must point at an entry of section k (elem bytes each) with n
 * entries from there, else the image is refused naming what. */
static void *relink(const struct linking *lk, const void *p, int k, size_t n, size_t elem, const char *what)
{
	const struct image_header *h = lk->h;
	uint64_t v = (uint64_t)(uintptr_t)p - h->link_base - h->sec_off[k];
	if (v >= h->sec_len[k] || v % elem || n > (h->sec_len[k] - v) / elem) {
		char why[96];
		snprintf(why, sizeof why, "%s out of range", what);
		bad_image(lk->path, why);
	}
	return (void *)(lk->m->data + h->sec_off[k] + v);
}

/* A name pointer (NULL: none) relinked into the pool, which ends with a NUL. */
static char *linked_name_at(const struct linking *lk, const char *p)
{
	return p ? relink(lk, p, SEC_POOL, 1, 1, "a name") : NULL;
}

void hmmimage_read(struct hmm_set *set, const char *path)
{
	struct image_header h;
	uint64_t link_base = 0;   /* the address to ask for (a hint: checked with the header once mapped) */
	if (file_read_head(path, &h, sizeof h))
		link_base = h.link_base;
	struct mapfile *m = image_open(path, "model", IMAGE_MAGIC, IMAGE_VERSION, &h, sizeof h,
	                               offsetof(struct image_header, header_hash), (uintptr_t)link_base);
	if (h.layout != table_layout())
		die_input(path, 0, "the model image was compiled by another version of iface-mkmodel (another layout of its tables):"
		          " run 'make models' or iface-mkmodel again");
	if (h.size_of_size_t != sizeof(size_t) || h.size_of_int != sizeof(int) || h.size_of_bool != sizeof(bool)
	    || h.size_of_float != sizeof(float))
		die_input(path, 0, "the model image was compiled on another kind of machine: compile it here (iface-mkmodel)");
	size_t hsize = (size_t)h.sec_off[0];
	uint64_t end = h.sec_off[NSEC - 1] + h.sec_len[NSEC - 1];
	if (end < h.sec_off[NSEC - 1] || end > m->size)
		bad_image(path, "the file ends before its last section: truncated");
	size_t tab = (size_t)h.sec_off[SEC_STATE];
	if (hsize < sizeof h || tab < hsize || tab > m->size || image_hash(m->data + tab, m->size - tab) != h.table_hash)
		bad_image(path, "its table does not match its hash");
	if (image_hash(m->data + hsize, tab - hsize) != h.param_hash)
		bad_image(path, "its gaussians do not match their hash");
	size_t dim = (size_t)h.dim, gcap = (size_t)h.gauss_cap;
	if (h.dim <= 0 || h.dim > 1024 || gcap % HMM_BLOCK || h.ngauss > gcap || h.tmix < 0 || h.tmix > HMM_TMIX_MAX
	    || h.nmodels == 0 || h.nstates > UINT32_MAX || h.nmodels > UINT32_MAX || h.nlogical > UINT32_MAX
	    || h.ntrans > UINT32_MAX || h.ncodebooks > UINT32_MAX || gcap > UINT32_MAX)
		bad_image(path, "impossible counts");

	hmm_init(set, path);
	set->image = m;
	memcpy(set->frontend, h.frontend, sizeof set->frontend);
	set->frontend[sizeof set->frontend - 1] = 0;
	set->param_kind = h.param_kind;
	set->dim = h.dim;
	set->has_analysis = h.flags & IMG_ANALYSIS;
	set->analysis = h.analysis;
	set->tied_mixture = h.flags & IMG_TIED;
	set->tmix = h.tmix;
	set->ngauss = (size_t)h.ngauss;
	set->gauss_cap = gcap;
	set->gconst = (float *)section(&h, m, path, SEC_GCONST, gcap, sizeof(float));
	set->bmean = (float *)section(&h, m, path, SEC_BMEAN, gcap * dim, sizeof(float));
	set->bivar = (float *)section(&h, m, path, SEC_BIVAR, gcap * dim, sizeof(float));
	const char *pool = section(&h, m, path, SEC_POOL, 0, 0);
	size_t pool_len = (size_t)h.sec_len[SEC_POOL];
	if (pool_len == 0 || pool[pool_len - 1] != 0)
		bad_image(path, "the names do not end");

	/* the tables: in place when the image lies where they were linked for,
	 * else copied with their pointers moved; every pointer checked */
	bool in_place = h.link_base && (uintptr_t)m->data == h.link_base;
	struct linking lk = { &h, m, path };
	size_t ns = (size_t)h.nstates;
	const struct hmm_state *st = section(&h, m, path, SEC_STATE, ns, sizeof *st);
	size_t ncomp = (size_t)h.sec_len[SEC_COMP_GAUSS] / sizeof(int), nw = (size_t)h.sec_len[SEC_COMP_LOGW] / sizeof(float);
	check_indices(section(&h, m, path, SEC_COMP_GAUSS, ncomp, sizeof(int)), ncomp, set->ngauss, path, "a component's gaussian");
	section(&h, m, path, SEC_COMP_LOGW, nw, sizeof(float));
	section(&h, m, path, SEC_CB_GAUSS, h.sec_len[SEC_CB_GAUSS] / sizeof(int), sizeof(int));   /* checked below */
	set->nstates = set->states_cap = ns;
	set->states = in_place ? (struct hmm_state *)st : xcalloc(ns + 1, sizeof *set->states);
	for (size_t i = 0; i < ns; i++) {
		unsigned char ascending;
		memcpy(&ascending, (const char *)&st[i] + offsetof(struct hmm_state, ascending), 1);
		struct hmm_state s;
		memcpy(&s, &st[i], sizeof s);
		if (s.ncomp <= 0 || ascending > 1)
			bad_image(path, "a state's components out of range");
		if (s.codebook >= 0 && (size_t)s.codebook >= h.ncodebooks)
			bad_image(path, "a state's codebook out of range");
		size_t n = (size_t)s.ncomp;
		s.name = linked_name_at(&lk, s.name);
		s.gauss = relink(&lk, s.gauss, points_into(&h, s.gauss, SEC_COMP_GAUSS) ? SEC_COMP_GAUSS : SEC_CB_GAUSS, n,
		                 sizeof(int), "a state's components");
		s.logw = relink(&lk, s.logw, SEC_COMP_LOGW, n, sizeof(float), "a state's weights");
		check_numbers(s.logw, n, path, "a state's weight");
		if (!in_place)
			set->states[i] = s;
	}

	size_t ncb = (size_t)h.ncodebooks;
	set->ncodebooks = set->codebooks_cap = ncb;
	if (ncb) {
		set->codebook_at = (size_t *)section(&h, m, path, SEC_CB_AT, ncb + 1, sizeof(size_t));
		size_t ncg = (size_t)h.sec_len[SEC_CB_GAUSS] / sizeof(int);
		set->codebook_gauss = (int *)section(&h, m, path, SEC_CB_GAUSS, ncg, sizeof(int));
		check_offsets(set->codebook_at, ncb, ncg, path, "the codebooks' offsets");
		check_indices(set->codebook_gauss, ncg, set->ngauss, path, "a codebook's gaussian");
	}
	set->codebook_block_at = (size_t *)section(&h, m, path, SEC_CB_BLOCK_AT, ncb + 1, sizeof(size_t));
	size_t ncbb = (size_t)h.sec_len[SEC_CB_BLOCK] / sizeof(size_t);
	set->codebook_block = (size_t *)section(&h, m, path, SEC_CB_BLOCK, ncbb, sizeof(size_t));
	check_offsets(set->codebook_block_at, ncb, ncbb, path, "the codebooks' blocks");
	set->codebook_dense = (bool *)section(&h, m, path, SEC_CB_DENSE, ncb, sizeof(bool));
	const unsigned char *flag = (const unsigned char *)set->codebook_dense;   /* a bool is 0 or 1, read as bytes first */
	for (size_t i = 0; i < ncb; i++)
		if (flag[i] > 1)
			bad_image(path, "a codebook's flag");
	set->state_block_at = (size_t *)section(&h, m, path, SEC_ST_BLOCK_AT, ns + 1, sizeof(size_t));
	size_t nsb = (size_t)h.sec_len[SEC_ST_BLOCK] / sizeof(size_t);
	set->state_block = (size_t *)section(&h, m, path, SEC_ST_BLOCK, nsb, sizeof(size_t));
	check_offsets(set->state_block_at, ns, nsb, path, "the states' blocks");
	check_sizes(set->state_block, nsb, gcap / HMM_BLOCK, path, "a state's block");
	check_sizes(set->codebook_block, ncbb, gcap / HMM_BLOCK, path, "a codebook's block");
	for (size_t i = 0; i < ncb; i++)   /* a dense codebook is read by blocks: they must be its own */
		if (set->codebook_dense[i] && (set->codebook_at[i + 1] - set->codebook_at[i]) % HMM_BLOCK)
			bad_image(path, "a codebook's flag");

	size_t nt = (size_t)h.ntrans, np = (size_t)h.sec_len[SEC_TRANS_P] / sizeof(float);
	const struct hmm_trans *tr = section(&h, m, path, SEC_TRANS, nt, sizeof *tr);
	section(&h, m, path, SEC_TRANS_P, np, sizeof(float));
	set->ntrans = set->trans_cap = nt;
	set->trans = in_place ? (struct hmm_trans *)tr : xcalloc(nt + 1, sizeof *set->trans);
	for (size_t i = 0; i < nt; i++) {
		struct hmm_trans t = tr[i];
		if (t.n < 3 || t.n > 64)
			bad_image(path, "a transition matrix out of range");
		t.name = linked_name_at(&lk, t.name);
		t.logp = relink(&lk, t.logp, SEC_TRANS_P, (size_t)t.n * (size_t)t.n, sizeof(float), "a transition matrix");
		check_numbers(t.logp, (size_t)t.n * (size_t)t.n, path, "a transition");
		if (!in_place)
			set->trans[i] = t;
	}

	size_t nm = (size_t)h.nmodels, nms = (size_t)h.sec_len[SEC_MODEL_STATE] / sizeof(int);
	const struct hmm_model *mo = section(&h, m, path, SEC_MODEL, nm, sizeof *mo);
	check_indices(section(&h, m, path, SEC_MODEL_STATE, nms, sizeof(int)), nms, ns, path, "an HMM's state");
	set->nmodels = set->models_cap = nm;
	set->models = in_place ? (struct hmm_model *)mo : xcalloc(nm + 1, sizeof *set->models);
	for (size_t i = 0; i < nm; i++) {
		struct hmm_model md = mo[i];
		if (md.n < 3 || md.n > 64)
			bad_image(path, "an HMM's states out of range");
		check_index(md.trans, nt, path, "an HMM's transitions");
		if (set->trans[md.trans].n != md.n)
			bad_image(path, "an HMM's transition matrix of the wrong size");
		md.name = linked_name_at(&lk, md.name);
		if (!md.name)
			bad_image(path, "an HMM without a name");
		md.state = relink(&lk, md.state, SEC_MODEL_STATE, (size_t)md.n - 2, sizeof(int), "an HMM's states");
		if (!in_place)
			set->models[i] = md;
	}

	size_t nl = (size_t)h.nlogical;
	const struct image_logical *lg = section(&h, m, path, SEC_LOGICAL, nl, sizeof *lg);
	for (size_t i = 0; i < nl; i++) {
		check_index(lg[i].model, nm, path, "a logical name's HMM");
		if (!pool_name(pool, pool_len, lg[i].name, path))
			bad_image(path, "a logical name without a name");
	}
	set->ltab = (const struct hmm_ltab *)lg;
	set->ltab_pool = pool;
	set->nlogical = nl;
}

/* Source k's recorded name, as a path from here (beside the image or as recorded). */
static char *source_path(const struct hmm_set *set, const struct image_source *src, const char *image_path)
{
	return image_source_path(set->ltab_pool + src->name, image_path);
}

void hmmimage_close(struct hmm_set *set)
{
	const unsigned char *lo = set->image->data, *tables = (const unsigned char *)set->models;
	if (tables < lo || tables >= lo + set->image->size) {   /* copied: the image lay elsewhere */
		free(set->states);
		free(set->trans);
		free(set->models);
	}
	mapfile_close(set->image);
	free(set->image);
}

static const char *const source_kind[2] = { "model", "logical list" };

/* The image's header as written (the set maps it). */
static const struct image_header *header_of(const struct hmm_set *set)
{
	return (const struct image_header *)set->image->data;
}

void hmmimage_verify_sources(const struct hmm_set *set, const char *path, const char *want_model)
{
	const struct image_header *h = header_of(set);
	if (want_model) {   /* the image beside the model named: it must be that model's */
		const char *base = strrchr(want_model, '/');
		base = base ? base + 1 : want_model;
		const char *rec = h->source[0].name == NO_NAME ? "" : set->ltab_pool + h->source[0].name;
		const char *rec_base = strrchr(rec, '/');
		rec_base = rec_base ? rec_base + 1 : rec;
		if (strcmp(base, rec_base) != 0)
			die_input(path, 0, "this model image was compiled from another model (%s), not %s: run 'make models' or iface-mkmodel again",
			          rec[0] ? rec : "unknown", want_model);
	}
	for (int k = 0; k < 2; k++) {
		const struct image_source *src = &h->source[k];
		if (src->name == NO_NAME)
			continue;
		char *full = source_path(set, src, path);
		int d = image_source_differs(src, full, false);
		if (d > 0)
			die_input(path, 0, "this model image was compiled from another %s than %s: run 'make models' or iface-mkmodel again",
			          source_kind[k], full);
		free(full);   /* an unreadable source: the image alone (an installed copy) */
	}
}

bool hmmimage_check(const char *path, char *msg, size_t msg_size)
{
	struct hmm_set set;
	hmmimage_read(&set, path);
	const struct image_header *h = header_of(&set);
	bool ok = true;
	for (int k = 0; k < 2 && ok; k++) {
		const struct image_source *src = &h->source[k];
		if (src->name == NO_NAME)
			continue;
		char *full = source_path(&set, src, path);
		int d = image_source_differs(src, full, true);
		if (d < 0)
			snprintf(msg, msg_size, "%s: its %s %s cannot be read (%s)", path, source_kind[k], full, strerror(errno));
		else if (d > 0)
			snprintf(msg, msg_size, "%s was compiled from another %s than %s (run 'make models' or iface-mkmodel again)",
			         path, source_kind[k], full);
		ok = d == 0;
		free(full);
	}
	hmm_free(&set);
	return ok;
}
