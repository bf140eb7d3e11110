/* sphinxmodel.c - reader of CMU Sphinx acoustic model directories (see
 * sphinxmodel.h).  Every file is read whole into memory and parsed from
 * there: the en-us model is 7 MB and loads in milliseconds.
 */
#include "asr/sphinxmodel.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "asr/hmm.h"
#include "util/binread.h"
#include "util/die.h"
#include "util/mapfile.h"
#include "util/path.h"
#include "util/textin.h"

/* ---- whole files and little binary readers ---------------------------- */

/* One file of the model, whole in memory (util/mapfile), read through
 * util/binread; the 32-bit words are summed as Sphinx's bio.c does. */
struct buf {
	struct binread r;   /* position, end, the file's byte order */
	char *path;
	bool swap;          /* file is other-endian */
	bool chksum;        /* s3 header said chksum0 */
	uint32_t sum;
};

static bool exists(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static void keep(struct sphinx_model *m, void *addr, size_t size, bool mapped)
{
	if (m->nregion == (int)(sizeof m->region / sizeof *m->region))
		die("sphinx model: too many regions");
	m->region[m->nregion++] = (struct sphinx_region){ addr, size, mapped };
}

static void *owned(struct sphinx_model *m, size_t size)
{
	void *p = xmalloc(size ? size : 1);
	keep(m, p, size, false);
	return p;
}

static _Noreturn void truncated_file(const struct binread *r, const char *why)
{
	(void)why;
	die_input(r->path, 0, "truncated file (%zu bytes)", r->size);
}

static _Noreturn void truncated(const struct buf *b) { truncated_file(&b->r, NULL); }

/* The file's byte order: the host's, or the other one (swap). */
static void set_swap(struct buf *b, bool swap)
{
	b->swap = swap;
	b->r.big_endian = binread_host_big_endian() != swap;
}

/* Path whole in memory (the model keeps it: arrays point into it). */
static void buf_open(struct buf *b, struct sphinx_model *m, const char *path)
{
	memset(b, 0, sizeof *b);
	b->path = xstrdup(path);
	struct mapfile f;
	if (!mapfile_open(&f, path))
		die_input(path, 0, "cannot open: %s", strerror(errno));
	keep(m, (void *)f.data, f.size, f.mapped);
	binread_init(&b->r, f.data, f.size, b->path, binread_host_big_endian());
	b->r.fail = truncated_file;
}

static void buf_close(struct buf *b)
{
	free(b->path);
	memset(b, 0, sizeof *b);
}

static uint32_t swap32(uint32_t v)
{
	return (v >> 24) | ((v >> 8) & 0xff00) | ((v << 8) & 0xff0000) | (v << 24);
}

/* One 32-bit word in the file's byte order, added to the checksum the way
 * bio.c does (rotate by 20, add). */
static uint32_t get32(struct buf *b)
{
	uint32_t v = binread_u32(&b->r);
	b->sum = (b->sum << 20 | b->sum >> 12) + v;
	return v;
}

static int32_t geti(struct buf *b) { return (int32_t)get32(b); }

/* n 32-bit words at the read position, in native order and checksummed:
 * a pointer into the file when it is native-endian and aligned, else a
 * swapped copy that the model owns. */
static const void *get_words(struct buf *b, struct sphinx_model *m, size_t n)
{
	if (binread_left(&b->r) / 4 < n)
		truncated(b);
	const unsigned char *p = binread_bytes(&b->r, n * 4);
	const uint32_t *w;
	if (!b->swap && ((uintptr_t)p & 3) == 0) {
		w = (const uint32_t *)p;
	} else {
		uint32_t *c = owned(m, n * 4);
		memcpy(c, p, n * 4);
		if (b->swap)
			for (size_t i = 0; i < n; i++)
				c[i] = swap32(c[i]);
		w = c;
	}
	uint32_t sum = b->sum;
	for (size_t i = 0; i < n; i++)
		sum = (sum << 20 | sum >> 12) + w[i];
	b->sum = sum;
	return w;
}

/* A count that must lie in [lo, hi]. */
static int getcount(struct buf *b, const char *what, long lo, long hi)
{
	int32_t v = geti(b);
	if (v < lo || v > hi)
		die_input(b->path, 0, "bad %s: %d", what, v);
	return v;
}

/* s3 header: "s3\n" then "key value" lines up to "endhdr\n" (or the old
 * form: a version line, comments up to "*end_comment*\n"), then the
 * byte-order magic 0x11223344. */
static void s3_header(struct buf *b)
{
	const char *d = (const char *)b->r.data;
	size_t n = b->r.size, p = 0;
	bool s3 = n >= 3 && !memcmp(d, "s3\n", 3);
	const char *end = s3 ? "endhdr" : "*end_comment*";
	for (;;) {
		size_t q = p;
		while (q < n && d[q] != '\n')
			q++;
		if (q >= n)
			die_input(b->path, 0, "not a Sphinx binary file (no \"%s\" line)", end);
		/* the line [p, q) without leading blanks */
		size_t s = p;
		while (s < q && (d[s] == ' ' || d[s] == '\t'))
			s++;
		if (q - s >= 7 && !memcmp(d + s, "chksum0", 7))
			b->chksum = true;
		bool last = q - s == strlen(end) && !memcmp(d + s, end, strlen(end));
		p = q + 1;
		if (last)
			break;
		if (p > 65536)
			die_input(b->path, 0, "not a Sphinx binary file (header too long)");
	}
	b->r.pos = p;
	if (n - p < 4)
		truncated(b);
	uint32_t magic;
	memcpy(&magic, b->r.data + p, 4);
	b->r.pos += 4;
	if (magic == 0x11223344)
		set_swap(b, false);
	else if (swap32(magic) == 0x11223344)
		set_swap(b, true);
	else
		die_input(b->path, 0, "bad byte-order magic %08x", magic);
	b->sum = 0;
}

/* The checksum (if the header announced one) and nothing after it. */
static void s3_end(struct buf *b)
{
	if (b->chksum) {
		uint32_t mine = b->sum, theirs = get32(b);
		if (mine != theirs)
			die_input(b->path, 0, "checksum mismatch (file says %08x, data gives %08x)", theirs, mine);
	}
	if (b->r.pos != b->r.size)
		die_input(b->path, 0, "%zu bytes of unexpected data at the end", b->r.size - b->r.pos);
}

/* ---- mdef ------------------------------------------------------------- */

static void set_counts_check(struct sphinx_model *m, const char *path)
{
	if (m->n_ciphone < 1 || m->n_ciphone > 255)
		die_input(path, 0, "bad number of base phones: %d", m->n_ciphone);
	if (m->n_phone < m->n_ciphone || m->n_phone > 10000000)
		die_input(path, 0, "bad number of phones: %d", m->n_phone);
	if (m->n_emit_state < 1 || m->n_emit_state > 32)
		die_input(path, 0, "unsupported number of emitting states: %d", m->n_emit_state);
	if (m->n_sen < 1 || m->n_sen > 65535 || m->n_ci_sen < 1 || m->n_ci_sen > m->n_sen)
		die_input(path, 0, "bad number of senones: %d (%d context-independent)", m->n_sen, m->n_ci_sen);
	if (m->n_tmat < 1 || m->n_tmat > 32767)
		die_input(path, 0, "bad number of transition matrices: %d", m->n_tmat);
	if (m->n_sseq < 1 || m->n_sseq > 10000000)
		die_input(path, 0, "bad number of senone sequences: %d", m->n_sseq);
}

/* Phone records, 12 bytes as bin_mdef.h has them: int32 ssid, int32 tmat,
 * then for a CI phone (filler, 0, 0, 0), for a triphone (wpos, base, lc,
 * rc). */
enum { PHONE_REC = 12 };

static int32_t rec32(const unsigned char *p)
{
	int32_t v;
	memcpy(&v, p, 4);
	return v;
}

struct sphinx_phone sphinx_phone(const struct sphinx_model *m, int pid)
{
	const unsigned char *r = m->phone_rec + (size_t)pid * PHONE_REC;
	struct sphinx_phone ph = { rec32(r), rec32(r + 4), pid, -1, -1, 0 };
	if (pid >= m->n_ciphone) {
		ph.wpos = r[8];
		ph.base = r[9];
		ph.lc = r[10];
		ph.rc = r[11];
	}
	return ph;
}

static void check_phones(struct sphinx_model *m, const char *path)
{
	m->filler = xcalloc((size_t)m->n_ciphone, sizeof(bool));
	for (int p = 0; p < m->n_phone; p++) {
		const unsigned char *r = m->phone_rec + (size_t)p * PHONE_REC;
		int32_t ssid = rec32(r), tmat = rec32(r + 4);
		if (ssid < 0 || ssid >= m->n_sseq || tmat < 0 || tmat >= m->n_tmat)
			die_input(path, 0, "phone %d: bad senone sequence or transition matrix", p);
		if (p < m->n_ciphone)
			m->filler[p] = r[8] != 0;
		else if (r[8] > 3 || r[9] >= m->n_ciphone || r[10] >= m->n_ciphone || r[11] >= m->n_ciphone)
			die_input(path, 0, "phone %d: bad context", p);
	}
	size_t n = (size_t)m->n_sseq * (size_t)m->n_emit_state;
	for (size_t i = 0; i < n; i++)
		if (m->sseq[i] >= m->n_sen)
			die_input(path, 0, "senone id %u out of range", m->sseq[i]);
}

/* The binary mdef's header: byte order, version, the counts. */
static void read_bin_mdef_header(struct sphinx_model *m, struct buf *b)
{
	b->r.pos = 0;
	uint32_t magic = get32(b);
	if (magic == 0x424d4446)
		set_swap(b, true);
	else if (magic != 0x46444d42)
		die_input(b->path, 0, "not a model definition");
	int version = geti(b);
	if (version < 0 || version > 1)
		die_input(b->path, 0, "unsupported binary mdef version %d", version);
	int hdrlen = getcount(b, "header length", 0, 1 << 20);
	if (b->r.size - b->r.pos < (size_t)hdrlen)
		truncated(b);
	b->r.pos += (size_t)hdrlen;
	m->n_ciphone = geti(b);
	m->n_phone = geti(b);
	m->n_emit_state = geti(b);
	m->n_ci_sen = geti(b);
	m->n_sen = geti(b);
	m->n_tmat = geti(b);
	m->n_sseq = geti(b);
	int n_ctx = geti(b);
	m->n_cd_tree = geti(b);
	(void)geti(b);  /* sil: looked up by name, as bin_mdef.c does */
	set_counts_check(m, b->path);
	if (n_ctx != 3)
		die_input(b->path, 0, "unsupported context size %d (only triphones)", n_ctx);
	if (m->n_cd_tree < 4 || m->n_cd_tree > 100000000)
		die_input(b->path, 0, "bad context tree size %d", m->n_cd_tree);
}

/* The base phones' names, NUL-terminated, padded to 4 bytes. */
static void read_bin_mdef_names(struct sphinx_model *m, struct buf *b)
{
	size_t names = b->r.pos;
	m->ciname = xcalloc((size_t)m->n_ciphone, sizeof(char *));
	for (int i = 0; i < m->n_ciphone; i++) {
		const unsigned char *s = b->r.data + b->r.pos;
		const unsigned char *z = memchr(s, 0, b->r.size - b->r.pos);
		if (!z)
			truncated(b);
		if (z == s)
			die_input(b->path, 0, "empty phone name");
		m->ciname[i] = xstrdup((const char *)s);
		b->r.pos += (size_t)(z - s) + 1;
	}
	b->r.pos = names + ((b->r.pos - names + 3) & ~(size_t)3);
	/* (the padding may reach past the end of a cut-off file: the sizes
	 * left below are size - pos) */
	if (b->r.pos > b->r.size)
		truncated(b);
}

/* The context tree (nodes of int16 ctx, int16 n_down, int32 pid/down) and
 * the phone records, in place when the byte order is the host's, else a
 * swapped copy. */
static void read_bin_mdef_tables(struct sphinx_model *m, struct buf *b)
{
	size_t tree = (size_t)m->n_cd_tree * 8;
	if (b->r.size - b->r.pos < tree)
		truncated(b);
	if (b->swap) {
		unsigned char *c = owned(m, tree);
		for (size_t i = 0; i < tree; i += 8) {
			const unsigned char *s = b->r.data + b->r.pos + i;
			c[i] = s[1], c[i + 1] = s[0], c[i + 2] = s[3], c[i + 3] = s[2];
			c[i + 4] = s[7], c[i + 5] = s[6], c[i + 6] = s[5], c[i + 7] = s[4];
		}
		m->cd_tree = c;
	} else {
		m->cd_tree = b->r.data + b->r.pos;
	}
	b->r.pos += tree;

	size_t recs = (size_t)m->n_phone * PHONE_REC;
	if (b->r.size - b->r.pos < recs)
		truncated(b);
	if (b->swap) {
		unsigned char *c = owned(m, recs);
		memcpy(c, b->r.data + b->r.pos, recs);
		for (size_t i = 0; i < recs; i += PHONE_REC)
			for (int k = 0; k < 8; k += 4) {
				uint32_t v;
				memcpy(&v, c + i + k, 4);
				v = swap32(v);
				memcpy(c + i + k, &v, 4);
			}
		m->phone_rec = c;
	} else {
		m->phone_rec = b->r.data + b->r.pos;
	}
	b->r.pos += recs;
}

/* The senone sequences (uint16), in place when aligned and in the host's
 * byte order; nothing may follow them but padding. */
static void read_bin_mdef_sseq(struct sphinx_model *m, struct buf *b)
{
	int sseq_size = geti(b);
	if (sseq_size != m->n_sseq * m->n_emit_state)
		die_input(b->path, 0, "senone sequence size %d is not %d x %d", sseq_size, m->n_sseq, m->n_emit_state);
	size_t bytes = (size_t)sseq_size * 2;
	if (b->r.size - b->r.pos < bytes)
		truncated(b);
	const unsigned char *sp = b->r.data + b->r.pos;
	if (b->swap || ((uintptr_t)sp & 1)) {
		uint16_t *c = owned(m, bytes);
		memcpy(c, sp, bytes);
		if (b->swap)
			for (int i = 0; i < sseq_size; i++)
				c[i] = (uint16_t)(c[i] >> 8 | c[i] << 8);
		m->sseq = c;
	} else {
		m->sseq = (const uint16_t *)sp;
	}
	b->r.pos += bytes;
	if (b->r.size - b->r.pos > 3)
		die_input(b->path, 0, "%zu bytes of unexpected data at the end", b->r.size - b->r.pos);
}

static void read_bin_mdef(struct sphinx_model *m, struct buf *b)
{
	read_bin_mdef_header(m, b);
	read_bin_mdef_names(m, b);
	read_bin_mdef_tables(m, b);
	read_bin_mdef_sseq(m, b);
	check_phones(m, b->path);
}

/* Text mdef (version 0.3): counts, then one line per phone:
 *   base lc rc wpos attrib tmat state... N          ("-" for no context)
 * Every phone gets its own senone sequence. */
static void read_text_mdef(struct sphinx_model *m, const char *path)
{
	struct textin in;
	textin_open(&in, path);
	char *line;
	while ((line = textin_next(&in)) && (line[0] == '#' || is_blank(line))) {}
	if (!line || strcmp(trim(line), "0.3"))
		die_input(path, in.line, "not a model definition (version 0.3 expected)");
	long n_base = -1, n_tri = -1, n_map = -1, n_sen = -1, n_ci_sen = -1, n_tmat = -1;
	char *f[64];
	int p = 0;
	unsigned char *rec = NULL;
	uint16_t *sseq = NULL;
	while ((line = textin_next(&in))) {
		int n = split_fields(line, f, 63);
		if (n == 0 || f[0][0] == '#')
			continue;
		if (!rec) {
			long v;
			if (n != 2 || !parse_long(f[0], &v) || v < 0)
				die_input(path, in.line, "expected a count and its name");
			if (!strcmp(f[1], "n_base")) n_base = v;
			else if (!strcmp(f[1], "n_tri")) n_tri = v;
			else if (!strcmp(f[1], "n_state_map")) n_map = v;
			else if (!strcmp(f[1], "n_tied_state")) n_sen = v;
			else if (!strcmp(f[1], "n_tied_ci_state")) n_ci_sen = v;
			else if (!strcmp(f[1], "n_tied_tmat")) n_tmat = v;
			else die_input(path, in.line, "unknown count \"%s\"", f[1]);
			if (n_base >= 0 && n_tri >= 0 && n_map >= 0 && n_sen >= 0 && n_ci_sen >= 0 && n_tmat >= 0) {
				if (n_base < 1 || n_base > 255 || n_tri > 10000000 || n_map % (n_base + n_tri))
					die_input(path, in.line, "inconsistent counts");
				m->n_ciphone = (int)n_base;
				m->n_phone = (int)(n_base + n_tri);
				m->n_emit_state = (int)(n_map / (n_base + n_tri)) - 1;
				m->n_sen = (int)n_sen;
				m->n_ci_sen = (int)n_ci_sen;
				m->n_tmat = (int)n_tmat;
				m->n_sseq = m->n_phone;
				set_counts_check(m, path);
				rec = owned(m, (size_t)m->n_phone * PHONE_REC);
				sseq = owned(m, sizeof(uint16_t) * (size_t)m->n_phone * (size_t)m->n_emit_state);
				m->ciname = xcalloc((size_t)m->n_ciphone, sizeof(char *));
			}
			continue;
		}
		if (p >= m->n_phone)
			die_input(path, in.line, "more phones than n_base + n_tri");
		if (n != 7 + m->n_emit_state || strcmp(f[n - 1], "N"))
			die_input(path, in.line, "expected base lc rc wpos attrib tmat, %d states, N", m->n_emit_state);
		unsigned char *r = rec + (size_t)p * PHONE_REC;
		long tm;
		if (!parse_long(f[5], &tm) || tm < 0 || tm >= m->n_tmat)
			die_input(path, in.line, "bad transition matrix \"%s\"", f[5]);
		int32_t ssid = p, tmat = (int32_t)tm;
		memcpy(r, &ssid, 4);
		memcpy(r + 4, &tmat, 4);
		if (p < m->n_ciphone) {
			if (strcmp(f[1], "-") || strcmp(f[2], "-") || strcmp(f[3], "-"))
				die_input(path, in.line, "base phone with a context");
			m->ciname[p] = xstrdup(f[0]);
			r[8] = !strcmp(f[4], "filler");
			r[9] = r[10] = r[11] = 0;
		} else {
			int b = sphinx_ciphone(m, f[0]), l = sphinx_ciphone(m, f[1]), rc = sphinx_ciphone(m, f[2]);
			const char *wp = strchr("ibes", f[3][0]);
			if (b < 0 || l < 0 || rc < 0 || !wp || !f[3][0] || f[3][1])
				die_input(path, in.line, "unknown phone or word position");
			r[8] = (unsigned char)(wp - "ibes");
			r[9] = (unsigned char)b;
			r[10] = (unsigned char)l;
			r[11] = (unsigned char)rc;
		}
		for (int j = 0; j < m->n_emit_state; j++) {
			long s;
			if (!parse_long(f[6 + j], &s) || s < 0 || s >= m->n_sen)
				die_input(path, in.line, "bad senone id \"%s\"", f[6 + j]);
			sseq[(size_t)p * (size_t)m->n_emit_state + (size_t)j] = (uint16_t)s;
		}
		p++;
	}
	if (!rec || p != m->n_phone)
		die_input(path, 0, "truncated: %d of %d phones", p, rec ? m->n_phone : 0);
	textin_close(&in);
	m->phone_rec = rec;
	m->sseq = sseq;
	check_phones(m, path);
}

/* ---- triphone lookup -------------------------------------------------- */

/* Text mdef: open addressing on (base, lc, rc, wpos). */
struct sphinx_index { size_t cap; uint32_t *key; int *pid; };

static uint32_t tri_key(int b, int l, int r, int w)
{
	return (((uint32_t)b * 256 + (uint32_t)l) * 256 + (uint32_t)r) * 4 + (uint32_t)w + 1;
}

static size_t tri_slot(const struct sphinx_index *ix, uint32_t key)
{
	uint32_t x = key;   /* murmur3's finaliser: all bits reach the low ones */
	x ^= x >> 16;
	x *= 0x85ebca6bu;
	x ^= x >> 13;
	x *= 0xc2b2ae35u;
	x ^= x >> 16;
	size_t h = x & (ix->cap - 1);
	while (ix->key[h] && ix->key[h] != key)
		h = (h + 1) & (ix->cap - 1);
	return h;
}

static struct sphinx_index *index_build(const struct sphinx_model *m)
{
	struct sphinx_index *ix = xcalloc(1, sizeof *ix);
	for (ix->cap = 64; ix->cap < 2 * (size_t)m->n_phone; ix->cap *= 2) {}
	ix->key = xcalloc(ix->cap, sizeof(uint32_t));
	ix->pid = xmalloc(sizeof(int) * ix->cap);
	for (int p = m->n_ciphone; p < m->n_phone; p++) {
		struct sphinx_phone ph = sphinx_phone(m, p);
		uint32_t k = tri_key(ph.base, ph.lc, ph.rc, ph.wpos);
		size_t h = tri_slot(ix, k);
		if (!ix->key[h]) {   /* the first one wins on duplicates */
			ix->key[h] = k;
			ix->pid[h] = p;
		}
	}
	return ix;
}

/* Binary mdef: walk its tree, word position -> base -> left -> right
 * (bin_mdef_phone_id), each level a run of nodes; -1 when absent. */
static int tree_find(const struct sphinx_model *m, int b, int l, int r, int w)
{
	int ctx[4] = { w, b, l, r };
	long start = 0, count = 4;
	for (int level = 0; level < 4; level++) {
		if (start < 0 || count < 0 || start + count > m->n_cd_tree)
			return -1;
		long i;
		const unsigned char *node = NULL;
		for (i = 0; i < count; i++) {
			node = m->cd_tree + (size_t)(start + i) * 8;
			int16_t c;
			memcpy(&c, node, 2);
			if (c == ctx[level])
				break;
		}
		if (i == count)
			return -1;
		int16_t n_down;
		memcpy(&n_down, node + 2, 2);
		int32_t down = rec32(node + 4);
		if (n_down == 0)
			return down >= m->n_ciphone && down < m->n_phone ? down : -1;
		start = down;
		count = n_down;
	}
	return -1;
}

static int tri_find(const struct sphinx_model *m, int b, int l, int r, int w)
{
	if (m->cd_tree)
		return tree_find(m, b, l, r, w);
	const struct sphinx_index *ix = m->index;
	size_t h = tri_slot(ix, tri_key(b, l, r, w));
	return ix->key[h] ? ix->pid[h] : -1;
}

int sphinx_triphone(const struct sphinx_model *m, int base, int lc, int rc, enum sphinx_wpos wpos)
{
	if (base < 0 || base >= m->n_ciphone)
		return -1;
	if (lc < 0 || rc < 0 || lc >= m->n_ciphone || rc >= m->n_ciphone)
		return base;
	/* fillers as context are silence (bin_mdef_phone_id) */
	if (m->sil >= 0 && m->filler[lc]) lc = m->sil;
	if (m->sil >= 0 && m->filler[rc]) rc = m->sil;
	int p = tri_find(m, base, lc, rc, (int)wpos);
	for (int w = 0; p < 0 && w < 4; w++)
		p = tri_find(m, base, lc, rc, w);
	if (p < 0 && m->sil >= 0) {
		int nl = (wpos == SPHINX_WPOS_BEGIN || wpos == SPHINX_WPOS_SINGLE) ? m->sil : lc;
		int nr = (wpos == SPHINX_WPOS_END || wpos == SPHINX_WPOS_SINGLE) ? m->sil : rc;
		if (nl != lc || nr != rc) {
			p = tri_find(m, base, nl, nr, (int)wpos);
			for (int w = 0; p < 0 && w < 4; w++)
				p = tri_find(m, base, nl, nr, w);
		}
	}
	return p < 0 ? base : p;
}

int sphinx_ciphone(const struct sphinx_model *m, const char *name)
{
	for (int i = 0; i < m->n_ciphone; i++)
		if (m->ciname[i] && !strcmp(m->ciname[i], name))
			return i;
	return -1;
}

int sphinx_senone(const struct sphinx_model *m, int pid, int j)
{
	return m->sseq[(size_t)rec32(m->phone_rec + (size_t)pid * PHONE_REC) * (size_t)m->n_emit_state + (size_t)j];
}

int sphinx_n_triphone(const struct sphinx_model *m) { return m->n_phone - m->n_ciphone; }

size_t sphinx_gauss_off(const struct sphinx_model *m, int cb, int f, int d)
{
	return (size_t)cb * (size_t)m->n_density * (size_t)m->dim + (size_t)m->n_density * (size_t)m->stream_off[f] +
	       (size_t)d * (size_t)m->veclen[f];
}

/* ---- means, variances ------------------------------------------------- */

static const float *read_gauden(struct sphinx_model *m, const char *path, bool first)
{
	struct buf b;
	buf_open(&b, m, path);
	s3_header(&b);
	int n_cb = getcount(&b, "number of codebooks", 1, 65535);
	int n_stream = getcount(&b, "number of streams", 1, SPHINX_MAX_STREAMS);
	int n_density = getcount(&b, "number of densities", 1, 65536);
	int veclen[SPHINX_MAX_STREAMS], dim = 0;
	for (int i = 0; i < n_stream; i++)
		dim += veclen[i] = getcount(&b, "stream size", 1, 1000);
	if (first) {
		m->n_cb = n_cb;
		m->n_stream = n_stream;
		m->n_density = n_density;
		m->dim = dim;
		m->stream_off[0] = 0;
		for (int i = 0; i < n_stream; i++) {
			m->veclen[i] = veclen[i];
			m->stream_off[i + 1] = m->stream_off[i] + veclen[i];
		}
	} else {
		if (n_cb != m->n_cb || n_stream != m->n_stream || n_density != m->n_density)
			die_input(path, 0, "dimensions differ from the means (%d x %d x %d, means %d x %d x %d)", n_cb,
			          n_stream, n_density, m->n_cb, m->n_stream, m->n_density);
		for (int i = 0; i < n_stream; i++)
			if (veclen[i] != m->veclen[i])
				die_input(path, 0, "stream %d has %d values, the means %d", i, veclen[i], m->veclen[i]);
	}
	long long want = (long long)n_cb * n_density * dim;
	int32_t n = geti(&b);
	if (n != want)
		die_input(path, 0, "%d values, the dimensions say %lld", n, want);
	const float *v = get_words(&b, m, (size_t)n);
	for (int32_t i = 0; i < n; i++)
		if (!isfinite(v[i]))
			die_input(path, 0, "value %d is not a finite number", i);
	s3_end(&b);
	buf_close(&b);
	return v;
}

static void read_gaussians(struct sphinx_model *m)
{
	char *mp = path_join(m->dir, "means"), *vp = path_join(m->dir, "variances");
	m->mean = read_gauden(m, mp, true);
	const float *var = read_gauden(m, vp, false);
	size_t nv = (size_t)m->n_cb * (size_t)m->n_density * (size_t)m->dim;
	for (size_t i = 0; i < nv; i++)
		if (!(var[i] >= 1e-4f)) {
			/* -varfloor 1e-4: floor a copy (rare; the file stays as it is) */
			float *c = owned(m, nv * sizeof(float));
			for (size_t k = 0; k < nv; k++)
				c[k] = var[k] >= 1e-4f ? var[k] : 1e-4f;
			var = c;
			break;
		}
	m->var = var;
	size_t ng = (size_t)m->n_cb * (size_t)m->n_stream * (size_t)m->n_density;
	m->gconst = owned(m, ng * sizeof(float));
	for (int cb = 0; cb < m->n_cb; cb++)
		for (int f = 0; f < m->n_stream; f++)
			for (int d = 0; d < m->n_density; d++) {
				const float *v = m->var + sphinx_gauss_off(m, cb, f, d);
				/* one log of the product (variances are >= 1e-4 and
				 * few: no underflow in double) */
				double prod = 1;
				for (int i = 0; i < m->veclen[f]; i++)
					prod *= v[i];
				double g = m->veclen[f] * log(2 * M_PI) + log(prod);
				m->gconst[((size_t)cb * (size_t)m->n_stream + (size_t)f) * (size_t)m->n_density + (size_t)d] = (float)g;
			}
	free(mp);
	free(vp);
}

/* ---- mixture weights -------------------------------------------------- */

/* mixture_weights: s3 floats [sen][stream][density]; normalised, floored
 * at 1e-7 and normalised again (ptm_mgau.c read_mixw), stored as natural
 * logs [stream][density][sen] like sendump. */
static void read_mixw(struct sphinx_model *m, const char *path)
{
	struct buf b;
	buf_open(&b, m, path);
	s3_header(&b);
	int n_sen = geti(&b), n_stream = geti(&b), n_comp = geti(&b), n = geti(&b);
	if (n_sen != m->n_sen || n_stream != m->n_stream || n_comp != m->n_density)
		die_input(path, 0, "%d senones x %d streams x %d densities, the model has %d x %d x %d", n_sen, n_stream,
		          n_comp, m->n_sen, m->n_stream, m->n_density);
	if ((long long)n != (long long)n_sen * n_stream * n_comp)
		die_input(path, 0, "%d values, the dimensions say %lld", n, (long long)n_sen * n_stream * n_comp);
	const float *in = get_words(&b, m, (size_t)n);
	m->logw = owned(m, sizeof(float) * (size_t)n);
	double *p = xmalloc(sizeof(double) * (size_t)n_comp);
	for (int s = 0; s < n_sen; s++)
		for (int f = 0; f < n_stream; f++) {
			const float *w = in + ((size_t)s * (size_t)n_stream + (size_t)f) * (size_t)n_comp;
			double sum = 0, sum2 = 0;
			for (int c = 0; c < n_comp; c++) {
				if (!(w[c] >= 0 && isfinite(w[c])))
					die_input(path, 0, "senone %d: weight %d is not a probability", s, c);
				sum += w[c];
			}
			for (int c = 0; c < n_comp; c++) {
				p[c] = sum > 0 ? w[c] / sum : 1.0 / n_comp;
				if (p[c] < 1e-7)
					p[c] = 1e-7;
				sum2 += p[c];
			}
			for (int c = 0; c < n_comp; c++)
				m->logw[((size_t)f * (size_t)n_comp + (size_t)c) * (size_t)n_sen + (size_t)s] =
				    (float)log(p[c] / sum2);
		}
	free(p);
	s3_end(&b);
	buf_close(&b);
}

/* sendump: length-prefixed strings up to a zero length, then (without a
 * cluster count) rows and columns, then per stream, per density, one byte
 * per senone: -log(w) in units of 1024 * ln(1.0001) (logbase 1.0001,
 * SENSCR_SHIFT 10); with 4-bit clusters, two senones a byte indexing a
 * 16-entry codebook of such values.  8-bit files are used in place. */
static void read_sendump(struct sphinx_model *m, const char *path)
{
	struct buf b;
	buf_open(&b, m, path);
	if (b.r.size < 4)
		truncated(&b);
	uint32_t first;
	memcpy(&first, b.r.data, 4);
	set_swap(&b, !(first >= 1 && first <= 999));
	if (b.swap && !(swap32(first) >= 1 && swap32(first) <= 999))
		die_input(path, 0, "not a sendump file");
	int n_stream = m->n_stream, n_density = m->n_density, n_sen = m->n_sen, n_clust = 0, n_bits = 8;
	for (int i = 0;; i++) {
		int len = getcount(&b, "header string length", 0, 100000);
		if (len == 0) {
			if (i < 2)
				die_input(path, 0, "not a sendump file");
			break;
		}
		if (b.r.size - b.r.pos < (size_t)len)
			truncated(&b);
		/* strings end in NUL, except a padding one ("!!!") that aligns
		 * the data to 4 bytes */
		char s[128];
		size_t sl = (size_t)len < sizeof s - 1 ? (size_t)len : sizeof s - 1;
		memcpy(s, b.r.data + b.r.pos, sl);
		s[sl] = '\0';
		b.r.pos += (size_t)len;
		static const char *const keys[] = { "feature_count ", "mixture_count ", "model_count ", "cluster_count ",
		                                    "cluster_bits " };
		int *vals[] = { &n_stream, &n_density, &n_sen, &n_clust, &n_bits };
		for (int k = 0; k < 5; k++)
			if (!strncmp(s, keys[k], strlen(keys[k])))
				*vals[k] = atoi(s + strlen(keys[k]));
	}
	int rows = n_density, cols = n_sen;
	if (n_clust == 0) {
		rows = geti(&b);
		cols = geti(&b);
	}
	if (n_stream != m->n_stream || rows != m->n_density || cols != m->n_sen)
		die_input(path, 0, "%d streams x %d densities x %d senones, the model has %d x %d x %d", n_stream, rows,
		          cols, m->n_stream, m->n_density, m->n_sen);
	if (!(n_clust == 0 || n_clust == 15 || n_clust == 16) || !(n_bits == 8 || n_bits == 4) ||
	    (n_bits == 4) != (n_clust > 0))
		die_input(path, 0, "unsupported quantisation (%d clusters, %d bits)", n_clust, n_bits);
	if (n_clust == 15)
		n_clust = 16;
	unsigned char cb[16];
	if (n_clust) {
		if (b.r.size - b.r.pos < (size_t)n_clust)
			truncated(&b);
		memcpy(cb, b.r.data + b.r.pos, (size_t)n_clust);
		b.r.pos += (size_t)n_clust;
	}
	size_t step = n_bits == 4 ? ((size_t)cols + 1) / 2 : (size_t)cols;
	size_t need = (size_t)n_stream * (size_t)rows * step;
	if (b.r.size - b.r.pos < need)
		truncated(&b);
	if (b.r.size - b.r.pos > need)
		die_input(path, 0, "%zu bytes of unexpected data at the end", b.r.size - b.r.pos - need);
	const double unit = 1024.0 * log(1.0001);
	for (int v = 0; v < 256; v++)
		m->qtable[v] = (float)(-v * unit);
	const unsigned char *q = b.r.data + b.r.pos;
	if (n_bits == 4) {
		unsigned char *c = owned(m, (size_t)n_stream * (size_t)rows * (size_t)cols);
		for (size_t r = 0; r < (size_t)n_stream * (size_t)rows; r++)
			for (size_t s = 0; s < (size_t)cols; s++) {
				unsigned char v = q[r * step + s / 2];
				c[r * (size_t)cols + s] = cb[(s & 1) ? v >> 4 : v & 15];
			}
		q = c;
	}
	m->qw = q;
	m->from_sendump = true;
	buf_close(&b);
}

/* ---- transition matrices ---------------------------------------------- */

static void read_tmat(struct sphinx_model *m, const char *path)
{
	struct buf b;
	buf_open(&b, m, path);
	s3_header(&b);
	int n_tmat = geti(&b), n_src = geti(&b), n_dst = geti(&b), n = geti(&b);
	if (n_tmat != m->n_tmat || n_src != m->n_emit_state || n_dst != n_src + 1)
		die_input(path, 0, "%d matrices of %d x %d, the model needs %d of %d x %d", n_tmat, n_src, n_dst, m->n_tmat,
		          m->n_emit_state, m->n_emit_state + 1);
	if ((long long)n != (long long)n_tmat * n_src * n_dst)
		die_input(path, 0, "%d values, the dimensions say %lld", n, (long long)n_tmat * n_src * n_dst);
	const float *in = get_words(&b, m, (size_t)n);
	m->tmat = owned(m, sizeof(float) * (size_t)n);
	for (int i = 0; i < n_tmat * n_src; i++) {
		const float *src = in + (size_t)i * (size_t)n_dst;
		float *row = m->tmat + (size_t)i * (size_t)n_dst;
		double sum = 0;
		for (int j = 0; j < n_dst; j++) {
			if (!(src[j] >= 0 && isfinite(src[j])))
				die_input(path, 0, "matrix %d: a value is not a probability", i / n_src);
			sum += src[j];
		}
		if (!(sum > 0))
			die_input(path, 0, "matrix %d, state %d: no way out", i / n_src, i % n_src);
		/* tmat.c: normalise, floor the non-zero ones at 1e-4, normalise */
		double sum2 = 0;
		for (int j = 0; j < n_dst; j++) {
			double p = src[j] / sum;
			if (p > 0 && p < 1e-4)
				p = 1e-4;
			row[j] = (float)p;
			sum2 += p;
		}
		for (int j = 0; j < n_dst; j++)
			row[j] = (float)(row[j] / sum2);
		/* left to right, at most one skip (tmat_chk_1skip) */
		int from = i % n_src;
		for (int j = 0; j < n_dst; j++)
			if (row[j] > 0 && (j < from || j > from + 2))
				die_input(path, 0, "matrix %d is not left-to-right with at most one skip", i / n_src);
	}
	s3_end(&b);
	buf_close(&b);
}

/* ---- noisedict -------------------------------------------------------- */

static void read_noisedict(struct sphinx_model *m, const char *path)
{
	size_t cap = 0;
	if (!exists(path))
		return;
	struct textin in;
	textin_open(&in, path);
	char *line, *f[4];
	while ((line = textin_next(&in))) {
		int n = split_fields(line, f, 3);
		if (n == 0 || f[0][0] == '#' || f[0][0] == ';')
			continue;
		if (n != 2)
			die_input(path, in.line, "expected a word and one filler phone");
		if (sphinx_ciphone(m, f[1]) < 0)
			die_input(path, in.line, "unknown phone \"%s\"", f[1]);
		if ((size_t)m->n_noise + 1 > cap) {
			cap = cap ? cap * 2 : 8;
			m->noise_word = xrealloc(m->noise_word, cap * sizeof(char *));
			m->noise_phone = xrealloc(m->noise_phone, cap * sizeof(char *));
		}
		m->noise_word[m->n_noise] = xstrdup(f[0]);
		m->noise_phone[m->n_noise] = xstrdup(f[1]);
		m->n_noise++;
	}
	textin_close(&in);
}

/* ---- the whole model -------------------------------------------------- */

bool sphinx_model_is_dir(const char *dir)
{
	char *a = path_join(dir, "mdef"), *b = path_join(dir, "means");
	bool yes = exists(a) && exists(b);
	free(a);
	free(b);
	return yes;
}

static void map_senones(struct sphinx_model *m)
{
	m->sen2cb = xmalloc(sizeof(int) * (size_t)m->n_sen);
	for (int s = 0; s < m->n_sen; s++)
		m->sen2cb[s] = -1;
	for (int p = 0; p < m->n_phone; p++) {
		const unsigned char *r = m->phone_rec + (size_t)p * PHONE_REC;
		int base = p < m->n_ciphone ? p : r[9];
		const uint16_t *seq = m->sseq + (size_t)rec32(r) * (size_t)m->n_emit_state;
		for (int j = 0; j < m->n_emit_state; j++)
			if (m->sen2cb[seq[j]] < 0)
				m->sen2cb[seq[j]] = base;
	}
	/* continuous: one codebook per senone; semi-continuous: one for all;
	 * phonetically tied (PTM): one per base phone */
	for (int s = 0; s < m->n_sen; s++) {
		if (m->n_cb == m->n_sen)
			m->sen2cb[s] = s;
		else if (m->n_cb == 1)
			m->sen2cb[s] = 0;
		else if (m->n_cb == m->n_ciphone)
			m->sen2cb[s] = m->sen2cb[s] < 0 ? 0 : m->sen2cb[s];
		else
			die_input(m->dir, 0, "%d codebooks fit neither %d senones, one codebook nor %d base phones",
			          m->n_cb, m->n_sen, m->n_ciphone);
	}
}

void sphinx_model_load(struct sphinx_model *m, const char *dir)
{
	memset(m, 0, sizeof *m);
	m->dir = xstrdup(dir);
	char *path = path_join(dir, "mdef");
	struct buf b;
	buf_open(&b, m, path);
	if (b.r.size >= 4 && (!memcmp(b.r.data, "BMDF", 4) || !memcmp(b.r.data, "FDMB", 4)))
		read_bin_mdef(m, &b);
	else if (b.r.size > 0 && !memchr(b.r.data, 0, b.r.size < 4096 ? b.r.size : 4096))
		read_text_mdef(m, path);
	else
		die_input(path, 0, "not a model definition (neither binary \"BMDF\" nor text version 0.3)");
	buf_close(&b);
	free(path);
	m->sil = sphinx_ciphone(m, "SIL");
	if (!m->cd_tree)
		m->index = index_build(m);

	read_gaussians(m);
	map_senones(m);

	char *sd = path_join(dir, "sendump"), *mw = path_join(dir, "mixture_weights");
	if (exists(mw))
		read_mixw(m, mw);
	else if (exists(sd))
		read_sendump(m, sd);
	else
		die_input(dir, 0, "no mixture_weights or sendump file");
	free(sd);
	free(mw);

	path = path_join(dir, "transition_matrices");
	read_tmat(m, path);
	free(path);

	sphinx_feparams_default(&m->fe);
	path = path_join(dir, "feat.params");
	if (exists(path))
		sphinx_feparams_read(&m->fe, path);
	free(path);
	const char *why = sphinx_feparams_unsupported(&m->fe);
	if (why)
		die_input(dir, 0, "feat.params: %s", why);
	if (sphinx_feat_dim(&m->fe) != m->dim)
		die_input(dir, 0, "the front end makes %d values a frame, the model wants %d", sphinx_feat_dim(&m->fe),
		          m->dim);

	path = path_join(dir, "noisedict");
	read_noisedict(m, path);
	free(path);
}

void sphinx_model_free(struct sphinx_model *m)
{
	if (m->index) {
		free(m->index->key);
		free(m->index->pid);
		free(m->index);
	}
	for (int i = 0; i < m->n_ciphone && m->ciname; i++)
		free(m->ciname[i]);
	for (int i = 0; i < m->n_noise; i++) {
		free(m->noise_word[i]);
		free(m->noise_phone[i]);
	}
	free(m->noise_word);
	free(m->noise_phone);
	free(m->ciname);
	free(m->filler);
	free(m->sen2cb);
	for (int i = 0; i < m->nregion; i++) {
		struct mapfile f = { m->region[i].addr, m->region[i].size, m->region[i].mapped };
		mapfile_close(&f);   /* a file's (mapped or read) or a copy of our own: freed alike */
	}
	free(m->dir);
	memset(m, 0, sizeof *m);
}

/* ---- scoring ---------------------------------------------------------- */

enum { MAX_TOPN = 16 };

/* The topn best gaussians of stream f of codebook cb for x: indices and
 * log-likelihoods, best first.  ivar: the codebook's inverse variances,
 * or NULL to divide. */
static int eval_stream(const struct sphinx_model *m, int cb, int f, const float *x, const float *ivar, int topn,
                       int *cw, float *score)
{
	int n = 0, len = m->veclen[f];
	const float *xs = x + m->stream_off[f];
	const float *gc = m->gconst + ((size_t)cb * (size_t)m->n_stream + (size_t)f) * (size_t)m->n_density;
	for (int d = 0; d < m->n_density; d++) {
		size_t off = sphinx_gauss_off(m, cb, f, d);
		const float *mu = m->mean + off, *v = m->var + off;
		float acc = 0;
		if (ivar) {
			const float *iv = ivar + (off - sphinx_gauss_off(m, cb, 0, 0));
			for (int i = 0; i < len; i++) {
				float diff = xs[i] - mu[i];
				acc += diff * diff * iv[i];
			}
		} else {
			for (int i = 0; i < len; i++) {
				float diff = xs[i] - mu[i];
				acc += diff * diff / v[i];
			}
		}
		float g = -0.5f * (gc[d] + acc);
		if (n == topn && g <= score[n - 1])
			continue;
		int k = n < topn ? n++ : n - 1;
		while (k > 0 && score[k - 1] < g) {
			score[k] = score[k - 1];
			cw[k] = cw[k - 1];
			k--;
		}
		score[k] = g;
		cw[k] = d;
	}
	return n;
}

static float senone_from_top(const struct sphinx_model *m, int s, int f, const int *cw, const float *score, int n)
{
	float v[MAX_TOPN], mx = -INFINITY;
	for (int j = 0; j < n; j++) {
		v[j] = sphinx_logw(m, s, f, cw[j]) + score[j];
		if (v[j] > mx) mx = v[j];
	}
	if (mx == -INFINITY)
		return mx;   /* every gaussian out of reach (a mean far beyond x): not -inf - -inf */
	float sum = 0;
	for (int j = 0; j < n; j++)
		sum += expf(v[j] - mx);
	return mx + logf(sum);
}

float sphinx_senone_loglik(const struct sphinx_model *m, int s, const float *x, int topn)
{
	if (topn > MAX_TOPN) topn = MAX_TOPN;
	if (topn > m->n_density) topn = m->n_density;
	int cb = m->sen2cb[s], cw[MAX_TOPN];
	float score[MAX_TOPN], total = 0;
	for (int f = 0; f < m->n_stream; f++) {
		int n = eval_stream(m, cb, f, x, NULL, topn, cw, score);
		total += senone_from_top(m, s, f, cw, score, n);
	}
	return total;
}

/* ---- the model as an hmm_set ------------------------------------------ */

enum { SPHINX_TOPN = 4 };

struct sphinx_hmm {
	struct sphinx_model m;
	pthread_mutex_t lock;
	int *ssid_model;           /* per senone sequence: its HMM, or -1 */
};

static const struct sphinx_model *model_of(const struct hmm_set *set)
{
	return &((const struct sphinx_hmm *)set->hooks->ctx)->m;
}

/* Per scorer: each codebook stream's top gaussians for the current frame,
 * and the inverse variances of the codebooks in use. */
struct sphinx_scratch {
	int n_cb;
	long *stamp;               /* per (cb, stream): frame of the top list */
	int *ntop, *cw;            /* per (cb, stream): count, SPHINX_TOPN indices */
	float *score;
	float **ivar;              /* per codebook, made on first use */
};

static void *scratch_new(const struct hmm_set *set)
{
	const struct sphinx_model *m = model_of(set);
	size_t n = (size_t)m->n_cb * (size_t)m->n_stream;
	struct sphinx_scratch *sc = xcalloc(1, sizeof *sc);
	sc->n_cb = m->n_cb;
	sc->stamp = xmalloc(sizeof(long) * n);
	for (size_t i = 0; i < n; i++)
		sc->stamp[i] = -1;
	sc->ntop = xmalloc(sizeof(int) * n);
	sc->cw = xmalloc(sizeof(int) * n * SPHINX_TOPN);
	sc->score = xmalloc(sizeof(float) * n * SPHINX_TOPN);
	sc->ivar = xcalloc((size_t)m->n_cb, sizeof(float *));
	return sc;
}

static void scratch_free(void *p)
{
	struct sphinx_scratch *sc = p;
	for (int i = 0; i < sc->n_cb; i++)
		free(sc->ivar[i]);
	free(sc->ivar);
	free(sc->stamp);
	free(sc->ntop);
	free(sc->cw);
	free(sc->score);
	free(sc);
}

static float state_loglik(const struct hmm_set *set, void *scratch, long t, const float *x, int state)
{
	const struct sphinx_model *m = model_of(set);
	struct sphinx_scratch *sc = scratch;
	if (!sc || t < 0)
		return sphinx_senone_loglik(m, state, x, SPHINX_TOPN);
	int cb = m->sen2cb[state];
	if (!sc->ivar[cb]) {
		size_t n = (size_t)m->n_density * (size_t)m->dim, base = sphinx_gauss_off(m, cb, 0, 0);
		float *iv = xmalloc(sizeof(float) * n);
		for (size_t i = 0; i < n; i++)
			iv[i] = 1.0f / m->var[base + i];
		sc->ivar[cb] = iv;
	}
	float total = 0;
	for (int f = 0; f < m->n_stream; f++) {
		size_t k = (size_t)cb * (size_t)m->n_stream + (size_t)f;
		int *cw = sc->cw + k * SPHINX_TOPN;
		float *score = sc->score + k * SPHINX_TOPN;
		if (sc->stamp[k] != t) {
			sc->ntop[k] = eval_stream(m, cb, f, x, sc->ivar[cb], SPHINX_TOPN, cw, score);
			sc->stamp[k] = t;
		}
		total += senone_from_top(m, state, f, cw, score, sc->ntop[k]);
	}
	return total;
}

/* The CI phone whose name starts name and is followed by stop (or ends
 * it when stop is 0); its length in *len. */
static int ci_prefix(const struct sphinx_model *m, const char *name, char stop, size_t *len)
{
	int best = -1;
	for (int i = 0; i < m->n_ciphone; i++) {
		size_t n = strlen(m->ciname[i]);
		if (!strncmp(name, m->ciname[i], n) && name[n] == stop && (best < 0 || n > *len)) {
			best = i;
			*len = n;
		}
	}
	return best;
}

/* "p", "p+r", "l-p" or "l-p+r" (names may hold '+': +NSN+) -> CI ids. */
static bool parse_logical(const struct sphinx_model *m, const char *name, int *l, int *p, int *r)
{
	for (int with_left = 1; with_left >= 0; with_left--) {
		const char *rest = name;
		size_t n = 0;
		*l = -1;
		if (with_left) {
			*l = ci_prefix(m, name, '-', &n);
			if (*l < 0)
				continue;
			rest = name + n + 1;
		}
		for (int with_right = 1; with_right >= 0; with_right--) {
			*r = -1;
			*p = ci_prefix(m, rest, with_right ? '+' : 0, &n);
			if (*p < 0)
				continue;
			if (!with_right)
				return true;
			size_t rn = 0;
			*r = ci_prefix(m, rest + n + 1, 0, &rn);
			if (*r >= 0)
				return true;
		}
	}
	return false;
}

static int resolve(const struct hmm_set *cset, const char *logical)
{
	struct hmm_set *set = (struct hmm_set *)cset;   /* see hmm_hooks.resolve */
	struct sphinx_hmm *h = set->hooks->ctx;
	const struct sphinx_model *m = &h->m;
	int l, p, r;
	if (!parse_logical(m, logical, &l, &p, &r))
		return -1;
	if (l < 0 && r < 0)
		return p;   /* CI phone i is HMM i */
	enum sphinx_wpos wpos = SPHINX_WPOS_INTERNAL;
	if (l < 0) {
		l = m->sil;
		wpos = SPHINX_WPOS_BEGIN;
	} else if (r < 0) {
		r = m->sil;
		wpos = SPHINX_WPOS_END;
	}
	if (l < 0 || r < 0)
		return p;
	int pid = sphinx_triphone(m, p, l, r, wpos);
	if (pid < m->n_ciphone)
		return pid;
	struct sphinx_phone ph = sphinx_phone(m, pid);
	pthread_mutex_lock(&h->lock);
	int idx = h->ssid_model[ph.ssid];
	if (idx < 0 || set->models[idx].trans != ph.tmat) {
		if (set->nmodels < set->models_cap) {
			int st[32];
			for (int j = 0; j < m->n_emit_state; j++)
				st[j] = sphinx_senone(m, pid, j);
			idx = hmm_add_model(set, logical, m->n_emit_state + 2, st, ph.tmat);
			if (h->ssid_model[ph.ssid] < 0)
				h->ssid_model[ph.ssid] = idx;
		} else {
			idx = p;
		}
	}
	pthread_mutex_unlock(&h->lock);
	return idx;
}

static float *features(const struct hmm_set *set, const float *samples, size_t n, double warp, size_t *nframes)
{
	const struct sphinx_model *m = model_of(set);
	/* sphinxtrain computes its training features with -dither yes:
	 * without it, digital silence (synthetic speech, trimmed files) is
	 * log(1e-4) in every band, far from any silence the model knows */
	struct sphinx_feparams p = m->fe;
	p.dither = true;
	struct sphinx_fe *fe = sphinx_fe_new(&p, warp);
	size_t T;
	float *f = sphinx_fe_features(fe, samples, n, &T);
	/* pocketsphinx adds a last, partial window; the aligner's frames are
	 * the whole windows */
	size_t w = (size_t)sphinx_fe_window(fe), s = (size_t)sphinx_fe_shift(fe);
	*nframes = n < w ? 0 : (n - w) / s + 1;
	if (*nframes > T)
		*nframes = T;
	sphinx_fe_free(fe);
	return f;
}

static void free_ctx(void *ctx)
{
	struct sphinx_hmm *h = ctx;
	sphinx_model_free(&h->m);
	pthread_mutex_destroy(&h->lock);
	free(h->ssid_model);
	free(h);
}

void sphinx_hmm_load(struct hmm_set *set, const char *dir)
{
	struct sphinx_hmm *h = xcalloc(1, sizeof *h);
	sphinx_model_load(&h->m, dir);
	const struct sphinx_model *m = &h->m;
	if (m->n_emit_state + 2 > 32)
		die_input(dir, 0, "too many states per phone");
	pthread_mutex_init(&h->lock, NULL);
	h->ssid_model = xmalloc(sizeof(int) * (size_t)m->n_sseq);
	for (int i = 0; i < m->n_sseq; i++)
		h->ssid_model[i] = -1;

	hmm_init(set, dir);
	strcpy(set->frontend, "sphinx");
	set->param_kind = HMM_KIND_MFCC | HMM_QUAL_0 | HMM_QUAL_D | HMM_QUAL_A | HMM_QUAL_Z;
	set->dim = m->dim;
	set->tied_mixture = true;
	set->has_analysis = true;
	struct hmm_analysis *a = &set->analysis;
	a->rate = m->fe.rate;
	a->window = (int)(m->fe.wlen * m->fe.rate + 0.5);
	a->shift = (int)((double)m->fe.rate / m->fe.frate + 0.5);
	a->preemph = m->fe.alpha;
	a->nchan = m->fe.nfilt;
	a->nceps = m->fe.ncep;
	a->lifter = m->fe.lifter;
	a->delta_window = 2;
	a->accel_window = 1;
	a->lo_hz = m->fe.lowerf;
	a->hi_hz = m->fe.upperf;
	a->use_power = true;

	/* states: one per senone, scored by the hooks; the counts (not the
	 * arrays) of gaussians and components are there for reports */
	set->states = xcalloc((size_t)m->n_sen, sizeof *set->states);
	set->states_cap = (size_t)m->n_sen;
	set->nstates = (size_t)m->n_sen;
	for (int i = 0; i < m->n_sen; i++)
		set->states[i].ncomp = m->n_stream * m->n_density;
	set->ngauss = (size_t)m->n_cb * (size_t)m->n_stream * (size_t)m->n_density;
	int n = m->n_emit_state + 2;
	float *lp = xmalloc(sizeof(float) * (size_t)(n * n));
	for (int t = 0; t < m->n_tmat; t++) {
		for (int i = 0; i < n * n; i++)
			lp[i] = -INFINITY;
		lp[1] = 0;   /* entry -> first emitting state */
		for (int i = 0; i < m->n_emit_state; i++)
			for (int j = 0; j <= m->n_emit_state; j++) {
				float p = m->tmat[((size_t)t * (size_t)m->n_emit_state + (size_t)i) * (size_t)(m->n_emit_state + 1) +
				                  (size_t)j];
				lp[(i + 1) * n + j + 1] = p > 0 ? logf(p) : -INFINITY;
			}
		hmm_add_trans(set, NULL, n, lp);
	}
	free(lp);
	/* room for every senone sequence, reserved now so that resolving a
	 * triphone never moves the array under another decoder */
	set->models_cap = (size_t)m->n_ciphone + (size_t)m->n_sseq + 1;
	set->models = xmalloc(sizeof *set->models * set->models_cap);
	for (int p = 0; p < m->n_ciphone; p++) {
		int st[32];
		for (int j = 0; j < m->n_emit_state; j++)
			st[j] = sphinx_senone(m, p, j);
		hmm_add_model(set, m->ciname[p], n, st, sphinx_phone(m, p).tmat);
		h->ssid_model[sphinx_phone(m, p).ssid] = p;
	}
	set->hooks = xcalloc(1, sizeof *set->hooks);
	set->hooks->ctx = h;
	set->hooks->resolve = resolve;
	set->hooks->scratch_new = scratch_new;
	set->hooks->scratch_free = scratch_free;
	set->hooks->state_loglik = state_loglik;
	set->hooks->features = features;
	set->hooks->free_ctx = free_ctx;
	hmm_finish(set);
}
