/* grammarimage.c - free mode's grammar, compiled and mapped (see grammarimage.h). */
#include "asr/grammarimage.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "util/die.h"
#include "util/imagefile.h"
#include "util/mapfile.h"
#include "util/output.h"

#define IMAGE_MAGIC "IFACEGRM"
#define IMAGE_VERSION 1
#define IMAGE_ALIGN 64
#define MAX_UNITS 4096   /* all_units makes ~300 */

enum { SEC_UNITS, SEC_LOGP, SEC_P2, SEC_START_P, SEC_PAIR, SEC_PAIRS, SEC_TRI_NEXT, SEC_TRI_P, NSEC };
static const char *const sec_name[NSEC] = {
	"units", "log-probabilities", "probabilities", "start probabilities", "pair table", "pairs",
	"trigram followers", "trigram probabilities",
};

struct image_header {
	char magic[8];
	uint32_t version, byte_order;
	uint8_t size_of_int, size_of_float, size_of_unit, size_of_pair;
	uint32_t flags;                  /* IMG_* */
	uint64_t builder;                /* phone_grammar_builder_id of the builder that made it */
	int32_t n, silb, sile, sp, npairs, pad;
	uint64_t ntri;
	char source[64];                 /* the grammar's source field (the n-gram file's base name) */
	uint64_t sec_off[NSEC], sec_len[NSEC];
	struct image_source src;         /* the n-gram file compiled */
	char src_name[4096];             /* its name (beside the image: the base name) */
	uint64_t content_hash;           /* of the file after the header */
	uint64_t header_hash;            /* of the header with this field 0 */
};
enum { IMG_BIGRAM = 1, IMG_TRIGRAM = 2 };

bool grammarimage_sniff(const char *path) { return file_has_magic(path, IMAGE_MAGIC, 8); }

/* ---- writing ---- */

void grammarimage_seal(unsigned char *img, size_t size)
{
	struct image_header h;
	if (size < sizeof h)
		return;
	memcpy(&h, img, sizeof h);
	size_t hsize = (size_t)h.sec_off[0];
	if (hsize < sizeof h || hsize > size)
		return;
	h.content_hash = image_hash(img + hsize, size - hsize);
	h.header_hash = 0;
	h.header_hash = image_hash(&h, sizeof h);
	memcpy(img, &h, sizeof h);
}

static void grammarimage_write(const struct phone_grammar *g, const char *source, const char *out)
{
	struct image_header h;
	memset(&h, 0, sizeof h);
	memcpy(h.magic, IMAGE_MAGIC, 8);
	h.version = IMAGE_VERSION;
	h.byte_order = IMAGE_BYTE_ORDER;
	h.size_of_int = sizeof(int);
	h.size_of_float = sizeof(float);
	h.size_of_unit = sizeof(struct pg_unit);
	h.size_of_pair = sizeof(struct pg_pair);
	h.flags = (g->bigram ? IMG_BIGRAM : 0) | (g->trigram ? IMG_TRIGRAM : 0);
	h.builder = phone_grammar_builder_id();
	h.n = g->n;
	h.silb = g->silb;
	h.sile = g->sile;
	h.sp = g->sp;
	h.npairs = g->trigram ? g->npairs : 0;
	h.ntri = g->trigram ? g->ntri : 0;
	memcpy(h.source, g->source, sizeof h.source);
	char *name = image_source_record(&h.src, source, out);
	if (strlen(name) >= sizeof h.src_name)
		die_usage("%s: too long a name for the image to record", source);
	memcpy(h.src_name, name, strlen(name) + 1);
	free(name);

	size_t n = (size_t)g->n, nn = n * n;
	struct { const void *data; size_t len; } sec[NSEC] = {
		[SEC_UNITS] = { g->units, sizeof *g->units * n },
		[SEC_LOGP] = { g->logp, sizeof(float) * nn },
		[SEC_P2] = { g->p2, g->trigram ? sizeof(float) * nn : 0 },
		[SEC_START_P] = { g->start_p, g->trigram ? sizeof(float) * n : 0 },
		[SEC_PAIR] = { g->pair, g->trigram ? sizeof(int) * nn : 0 },
		[SEC_PAIRS] = { g->pairs, sizeof *g->pairs * (size_t)h.npairs },
		[SEC_TRI_NEXT] = { g->tri_next, sizeof(int) * (size_t)h.ntri },
		[SEC_TRI_P] = { g->tri_p, sizeof(float) * (size_t)h.ntri },
	};
	size_t at = (sizeof h + IMAGE_ALIGN - 1) / IMAGE_ALIGN * IMAGE_ALIGN;
	for (int k = 0; k < NSEC; k++) {
		h.sec_off[k] = at;
		h.sec_len[k] = sec[k].len;
		at = (at + sec[k].len + IMAGE_ALIGN - 1) / IMAGE_ALIGN * IMAGE_ALIGN;
	}
	unsigned char *img = xcalloc(at, 1);
	for (int k = 0; k < NSEC; k++)
		if (sec[k].len)
			memcpy(img + h.sec_off[k], sec[k].data, sec[k].len);
	memcpy(img, &h, sizeof h);
	grammarimage_seal(img, at);
	write_file_atomic(out, img, at);
	free(img);
}

void grammarimage_compile(const char *source, const char *out)
{
	struct phone_counts pc;
	phone_counts_read(&pc, source);
	const char *slash = strrchr(source, '/');
	struct phone_grammar g;
	phone_grammar_build(&g, &pc, slash ? slash + 1 : source);
	phone_counts_free(&pc);
	grammarimage_write(&g, source, out);
	phone_grammar_free(&g);
}

/* ---- reading ---- */

static _Noreturn void bad_image(const char *path, const char *why) { image_bad(path, "grammar", why); }

/* Section k as n entries of elem bytes. */
static void *section(const struct image_header *h, const struct mapfile *m, const char *path, int k, size_t n,
                     size_t elem)
{
	if (!image_section_fits(h->sec_off[k], h->sec_len[k], m->size, IMAGE_ALIGN, n, elem)) {
		char why[96];
		snprintf(why, sizeof why, "the %s do not fit", sec_name[k]);
		bad_image(path, why);
	}
	return n ? (void *)(m->data + h->sec_off[k]) : NULL;
}

/* Indices list[0..n) each -1 (when none_ok) or in [0, limit). */
static void check_indices(const int *list, size_t n, int limit, bool none_ok, const char *path, const char *what)
{
	int lo = 0, hi = -1;
	for (size_t i = 0; i < n; i++) {
		lo = list[i] < lo ? list[i] : lo;
		hi = list[i] > hi ? list[i] : hi;
	}
	if (lo < (none_ok ? -1 : 0) || hi >= limit) {
		char why[96];
		snprintf(why, sizeof why, "%s out of range", what);
		bad_image(path, why);
	}
}

static void check_numbers(const float *v, size_t n, const char *path, const char *what)
{
	image_check_numbers(v, n, path, "grammar", what);
}

/* A unit's names must end inside their fields, and it has one or two phones. */
static bool unit_ok(const struct pg_unit *u)
{
	return memchr(u->name, 0, sizeof u->name) && (u->nph == 1 || u->nph == 2) && memchr(u->ph[0], 0, sizeof u->ph[0])
	       && memchr(u->ph[1], 0, sizeof u->ph[1]);
}

/* Map the image at path into g; *hdr is its header.  Dies on a bad one. */
static void read_image(struct phone_grammar *g, const char *path, const struct image_header **hdr)
{
	struct image_header h;
	struct mapfile *m = image_open(path, "grammar", IMAGE_MAGIC, IMAGE_VERSION, &h, sizeof h,
	                               offsetof(struct image_header, header_hash), 0);
	if (h.size_of_int != sizeof(int) || h.size_of_float != sizeof(float)
	    || h.size_of_unit != sizeof(struct pg_unit) || h.size_of_pair != sizeof(struct pg_pair))
		die_input(path, 0, "the grammar image was compiled on another kind of machine: compile it here (iface-mkmodel)");
	if (h.builder != phone_grammar_builder_id())
		die_input(path, 0, "the grammar image was compiled by another version of the grammar builder: run 'make models' or iface-mkmodel again");
	size_t hsize = (size_t)h.sec_off[0];
	if (hsize < sizeof h || hsize > m->size || image_hash(m->data + hsize, m->size - hsize) != h.content_hash)
		bad_image(path, "its contents do not match their hash");
	bool trigram = h.flags & IMG_TRIGRAM;
	if (h.n <= 0 || h.n > MAX_UNITS || h.npairs < 0 || h.ntri > UINT32_MAX || (!trigram && (h.npairs || h.ntri))
	    || h.silb < 0 || h.silb >= h.n || h.sile < 0 || h.sile >= h.n || h.sp < 0 || h.sp >= h.n
	    || !memchr(h.source, 0, sizeof h.source) || !memchr(h.src_name, 0, sizeof h.src_name))
		bad_image(path, "impossible counts");
	size_t n = (size_t)h.n, nn = n * n, npairs = (size_t)h.npairs, ntri = (size_t)h.ntri;

	memset(g, 0, sizeof *g);
	g->n = h.n;
	g->units = section(&h, m, path, SEC_UNITS, n, sizeof *g->units);
	for (size_t i = 0; i < n; i++)
		if (!unit_ok(&g->units[i]))
			bad_image(path, "a unit without a name");
	g->logp = section(&h, m, path, SEC_LOGP, nn, sizeof(float));
	check_numbers(g->logp, nn, path, "a log-probability");
	g->silb = h.silb;
	g->sile = h.sile;
	g->sp = h.sp;
	g->bigram = h.flags & IMG_BIGRAM;
	memcpy(g->source, h.source, sizeof g->source);
	g->trigram = trigram;
	g->npairs = h.npairs;
	g->ntri = ntri;
	if (trigram) {
		g->p2 = section(&h, m, path, SEC_P2, nn, sizeof(float));
		g->start_p = section(&h, m, path, SEC_START_P, n, sizeof(float));
		g->pair = section(&h, m, path, SEC_PAIR, nn, sizeof(int));
		g->pairs = section(&h, m, path, SEC_PAIRS, npairs, sizeof *g->pairs);
		g->tri_next = section(&h, m, path, SEC_TRI_NEXT, ntri, sizeof(int));
		g->tri_p = section(&h, m, path, SEC_TRI_P, ntri, sizeof(float));
		check_numbers(g->p2, nn, path, "a probability");
		check_numbers(g->start_p, n, path, "a start probability");
		check_numbers(g->tri_p, ntri, path, "a trigram probability");
		check_indices(g->pair, nn, h.npairs, true, path, "a pair");
		check_indices(g->tri_next, ntri, h.n, false, path, "a trigram follower");
		for (size_t i = 0; i < npairs; i++) {
			const struct pg_pair *pp = &g->pairs[i];
			if (pp->start < 0 || pp->count < 0 || (size_t)pp->start > ntri || (size_t)pp->count > ntri - (size_t)pp->start)
				bad_image(path, "a pair's followers out of range");
			if (isnan(pp->lambda) || isnan(pp->end))
				bad_image(path, "a pair's weight not a number");
		}
	}
	for (int k = trigram ? NSEC : SEC_P2; k < NSEC; k++)
		if (h.sec_len[k])
			bad_image(path, "a trigram section in a grammar without one");
	g->image = m;
	*hdr = (const struct image_header *)m->data;
}

void grammarimage_load(struct phone_grammar *g, const char *path)
{
	const struct image_header *h;
	if (grammarimage_sniff(path)) {
		read_image(g, path, &h);
		char *full = image_source_path(h->src_name, path);
		if (image_source_differs(&h->src, full, false) > 0)   /* an unreadable source: the image alone */
			die_input(path, 0, "this grammar image was compiled from another file than %s: run 'make models' or iface-mkmodel again", full);
		free(full);
		return;
	}
	char *image = image_path_beside(path, GRAMMARIMAGE_SUFFIX);
	if (strcmp(image, path) != 0 && access(image, R_OK) == 0) {
		read_image(g, image, &h);
		const char *base = strrchr(path, '/');
		base = base ? base + 1 : path;
		const char *rec = strrchr(h->src_name, '/');
		rec = rec ? rec + 1 : h->src_name;
		if (strcmp(base, rec) != 0)
			die_input(image, 0, "this grammar image was compiled from another file (%s), not %s: run 'make models' or iface-mkmodel again",
			          h->src_name, path);
		if (image_source_differs(&h->src, path, false) != 0)
			die_input(image, 0, "this grammar image was compiled from another file than %s: run 'make models' or iface-mkmodel again",
			          path);
		free(image);
		return;
	}
	free(image);
	struct phone_counts pc;
	phone_counts_read(&pc, path);
	const char *slash = strrchr(path, '/');
	phone_grammar_build(g, &pc, slash ? slash + 1 : path);
	phone_counts_free(&pc);
}

bool grammarimage_check(const char *path, char *msg, size_t msg_size)
{
	struct phone_grammar g;
	const struct image_header *h;
	read_image(&g, path, &h);
	char *full = image_source_path(h->src_name, path);
	int d = image_source_differs(&h->src, full, true);
	if (d < 0)
		snprintf(msg, msg_size, "%s: its source %s cannot be read (%s)", path, full, strerror(errno));
	else if (d > 0)
		snprintf(msg, msg_size, "%s was compiled from another file than %s (run 'make models' or iface-mkmodel again)",
		         path, full);
	free(full);
	phone_grammar_free(&g);
	return d == 0;
}
