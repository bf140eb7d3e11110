/* tests/fuzz/sphinx.c - CMU Sphinx model folders (sphinx_model_load, as
 * iface-align -m DIR loads them): mdef in its text and binary forms,
 * means, variances, mixture_weights or sendump, transition_matrices,
 * feat.params and noisedict.
 *
 * The input's first byte picks the file it replaces (below); the other
 * files are those of a small model made here, consistent with each other,
 * so that a mutation of one file reaches its reader's every check.  With
 * FUZZ_WRITE_SEEDS=DIR set, the harness writes one seed per file (the
 * selector byte and that file of the small model) into DIR and exits:
 * tests/fuzz/run makes the seed corpus so.  An accepted model's senones,
 * triphones and transitions are looked up (see also hmmcheck.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "asr/sphinxmodel.h"
#include "fuzz.h"

enum { MDEF_TEXT, MDEF_BIN, MEANS, VARIANCES, MIXW, SENDUMP, TMAT, FEAT, NOISE, NFILES };
static const char *const names[NFILES] = { "mdef", "mdef", "means", "variances", "mixture_weights", "sendump",
                                           "transition_matrices", "feat.params", "noisedict" };

struct bytes { unsigned char *data; size_t size, cap; };
static struct bytes model[NFILES];

static void put(struct bytes *b, const void *p, size_t n)
{
	if (b->size + n > b->cap) {
		b->cap = 2 * (b->size + n) + 64;
		b->data = realloc(b->data, b->cap);
	}
	memcpy(b->data + b->size, p, n);
	b->size += n;
}

static void put_str(struct bytes *b, const char *s) { put(b, s, strlen(s)); }
static void put_u32(struct bytes *b, uint32_t v) { put(b, &v, 4); }
static void put_u16(struct bytes *b, uint16_t v) { put(b, &v, 2); }

/* an s3 binary file: header, byte-order magic, the words (counts then
 * floats, each added to the checksum as bio.c does), the checksum */
static void s3_file(struct bytes *b, const uint32_t *counts, int ncounts, const float *v, int n)
{
	put_str(b, "s3\nversion 1.0\nchksum0 yes\nendhdr\n");
	put_u32(b, 0x11223344);
	uint32_t sum = 0;
	for (int i = 0; i < ncounts + n; i++) {
		uint32_t w;
		if (i < ncounts)
			w = counts[i];
		else
			memcpy(&w, &v[i - ncounts], 4);
		put_u32(b, w);
		sum = (sum << 20 | sum >> 12) + w;
	}
	put_u32(b, sum);
}

/* Three base phones SIL AA B (3 emitting states each, own matrices) and
 * one triphone B-AA+SIL word-internal; one codebook of 2 densities of 39
 * values (13 cepstra and their deltas, feat.params' 1s_c_d_dd). */
static void make_model(void)
{
	enum { NSEN = 12, NDENS = 2, DIM = 39 };
	put_str(&model[MDEF_TEXT], "0.3\n3 n_base\n1 n_tri\n16 n_state_map\n12 n_tied_state\n9 n_tied_ci_state\n"
	                           "3 n_tied_tmat\n#\nSIL - - - filler 0 0 1 2 N\nAA - - - n/a 1 3 4 5 N\n"
	                           "B - - - n/a 2 6 7 8 N\nAA B SIL i n/a 1 9 10 11 N\n");
	struct bytes *m = &model[MDEF_BIN];
	put_str(m, "BMDF");
	int32_t head[] = { 1, 0, 3, 4, 3, 9, NSEN, 3, 4, 3, 7, 0 };   /* version, header length, counts, sil */
	for (int i = 0; i < 12; i++)
		put_u32(m, (uint32_t)head[i]);
	put(m, "SIL\0AA\0B\0\0\0\0", 12);   /* names padded to 4 bytes */
	/* the tree: 4 word positions, then base AA, left B, right SIL -> phone 3 */
	const int16_t tree[7][2] = { { 0, 1 }, { 1, 0 }, { 2, 0 }, { 3, 0 }, { 1, 1 }, { 2, 1 }, { 0, 0 } };
	const int32_t down[7] = { 4, -1, -1, -1, 5, 6, 3 };
	for (int i = 0; i < 7; i++) {
		put_u16(m, (uint16_t)tree[i][0]);
		put_u16(m, (uint16_t)tree[i][1]);
		put_u32(m, (uint32_t)down[i]);
	}
	const unsigned char rec_tail[4][4] = { { 1, 0, 0, 0 }, { 0, 0, 0, 0 }, { 0, 0, 0, 0 }, { 0, 1, 2, 0 } };
	const int32_t tmat_of[4] = { 0, 1, 2, 1 };
	for (int p = 0; p < 4; p++) {
		put_u32(m, (uint32_t)p);
		put_u32(m, (uint32_t)tmat_of[p]);
		put(m, rec_tail[p], 4);
	}
	put_u32(m, 12);
	for (int s = 0; s < NSEN; s++)
		put_u16(m, (uint16_t)s);

	float means[NDENS * DIM], vars[NDENS * DIM];
	for (int i = 0; i < NDENS * DIM; i++) {
		means[i] = (float)(i % 7) - 3;
		vars[i] = 0.5f + (float)(i % 5);
	}
	uint32_t gcounts[] = { 1, 1, NDENS, DIM, NDENS * DIM };
	s3_file(&model[MEANS], gcounts, 5, means, NDENS * DIM);
	s3_file(&model[VARIANCES], gcounts, 5, vars, NDENS * DIM);
	float w[NSEN * NDENS];
	for (int i = 0; i < NSEN * NDENS; i++)
		w[i] = i % 2 ? 0.25f : 0.75f;
	uint32_t wcounts[] = { NSEN, 1, NDENS, NSEN * NDENS };
	s3_file(&model[MIXW], wcounts, 4, w, NSEN * NDENS);
	struct bytes *sd = &model[SENDUMP];
	put_u32(sd, 6);
	put(sd, "hello\0", 6);
	put_u32(sd, 6);
	put(sd, "world\0", 6);
	put_u32(sd, 0);
	put_u32(sd, NDENS);
	put_u32(sd, NSEN);
	for (int i = 0; i < NDENS * NSEN; i++) {
		unsigned char q = (unsigned char)(i % 2 ? 40 : 3);
		put(sd, &q, 1);
	}
	float t[3 * 3 * 4];
	for (int k = 0; k < 3; k++)
		for (int from = 0; from < 3; from++)
			for (int to = 0; to < 4; to++)
				t[(k * 3 + from) * 4 + to] = to == from ? 0.6f : to == from + 1 ? 0.4f : 0;
	uint32_t tcounts[] = { 3, 3, 4, 36 };
	s3_file(&model[TMAT], tcounts, 4, t, 36);
	put_str(&model[FEAT], "-lowerf 130\n-upperf 6800\n-nfilt 25\n-transform dct\n-lifter 22\n-feat 1s_c_d_dd\n"
	                      "-agc none\n-cmn batch\n-varnorm no\n-samprate 16000\n");
	put_str(&model[NOISE], "<s> SIL\n</s> SIL\n<sil> SIL\n");
}

static void write_seeds(const char *dir)
{
	for (int i = 0; i < NFILES; i++) {
		char path[4096];
		snprintf(path, sizeof path, "%s/%d-%s", dir, i, names[i]);
		FILE *f = fopen(path, "wb");
		unsigned char selector = (unsigned char)i;
		if (!f || fwrite(&selector, 1, 1, f) != 1 || fwrite(model[i].data, 1, model[i].size, f) != model[i].size ||
		    fclose(f) != 0) {
			perror(path);
			exit(1);
		}
	}
	exit(0);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	make_model();
	const char *seeds = getenv("FUZZ_WRITE_SEEDS");
	if (seeds && *seeds)
		write_seeds(seeds);
	return 0;
}

static void load(void *unused)
{
	struct sphinx_model m;
	sphinx_model_load(&m, fuzz_dir());
	int n = m.n_ciphone < 8 ? m.n_ciphone : 8;
	for (int b = 0; b < n; b++)
		for (int l = -1; l < n; l++)
			for (int r = -1; r < n; r++)
				for (int w = 0; w < 4; w++) {
					int p = sphinx_triphone(&m, b, l, r, (enum sphinx_wpos)w);
					fuzz_require(p >= 0 && p < m.n_phone, "a triphone lookup beyond the phones");
					for (int j = 0; j < m.n_emit_state; j++) {
						int s = sphinx_senone(&m, p, j);
						fuzz_require(s >= 0 && s < m.n_sen, "a senone beyond the senones");
					}
					struct sphinx_phone ph = sphinx_phone(&m, p);
					fuzz_require(ph.tmat >= 0 && ph.tmat < m.n_tmat, "a transition matrix beyond the matrices");
				}
	float *x = calloc((size_t)m.dim, sizeof *x);
	for (int s = 0; s < m.n_sen && s < 64; s++)
		fuzz_require(!isnan(sphinx_senone_loglik(&m, s, x, 4)), "a senone of an accepted model scores NaN");
	free(x);
	sphinx_model_free(&m);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (!size)
		return 0;
	int which = data[0] % NFILES;
	/* the model folder: the small model, with the input as one file */
	for (int i = 0; i < NFILES; i++) {
		if (i == (which == MDEF_BIN ? MDEF_TEXT : MDEF_BIN) || i == (which == SENDUMP ? MIXW : SENDUMP))
			continue;   /* one mdef; mixture_weights, or sendump only when it is the input */
		if (i == which)
			fuzz_file(data + 1, size - 1, names[i]);
		else
			fuzz_file(model[i].data, model[i].size, names[i]);
	}
	/* the files that this model leaves out must not linger from the last input */
	char gone[4096];
	snprintf(gone, sizeof gone, "%s/%s", fuzz_dir(), names[which == SENDUMP ? MIXW : SENDUMP]);
	remove(gone);
	fuzz_call(load, NULL);
	return 0;
}
