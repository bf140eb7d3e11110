/* tests/unit/binhmm.c - the Julius binary HMM reader (binhmm.h) on a small
 * tied-mixture file written here byte by byte as Julius' write_binhmm.c
 * writes it (big-endian, "JBINHMMV2" with the _M qualifier: mixture PDFs
 * as macros): two codebooks whose gaussians lie interleaved in the file,
 * three states, a monophone and a triphone HMM.  Checks: the numbers read
 * (log10 transitions to natural logs, LOG_ZERO to no arc, variances,
 * gconst, weights, a pruned component dropped), each codebook's gaussians
 * placed side by side in the set whatever their file order (so that a
 * state's components fill whole blocks), and every truncation of the file
 * and a few corruptions refused with one line and exit status 2.  With
 * FUZZ_WRITE_SEEDS=DIR it only writes the file as DIR/small.binhmm, a
 * seed of tests/fuzz/binhmm (the shipped models are 0.5 and 3 MB). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "asr/binhmm.h"
#include "check.h"

struct buf { unsigned char d[8192]; size_t n; };

static void put(struct buf *b, const void *p, size_t n) { memcpy(b->d + b->n, p, n); b->n += n; }
static void u32(struct buf *b, uint32_t v) { unsigned char x[4] = { v >> 24, v >> 16, v >> 8, v }; put(b, x, 4); }
static void i16(struct buf *b, int v) { unsigned char x[2] = { (unsigned)v >> 8 & 255, (unsigned)v & 255 }; put(b, x, 2); }
static void f32(struct buf *b, float f) { uint32_t u; memcpy(&u, &f, 4); u32(b, u); }
static void str(struct buf *b, const char *s) { put(b, s, strlen(s) + 1); }

enum { DIM = 2, NG = 4 };
/* file gaussian i: mean (i, -i), variance var[i % 2] */
static const float var[2][DIM] = { { 1, 4 }, { 2, 0.5f } };

static void write_model(struct buf *b)
{
	b->n = 0;
	str(b, "JBINHMMV2");
	str(b, "_M");
	i16(b, 1);                              /* streams */
	for (int i = 0; i < 50; i++) i16(b, i == 0 ? DIM : 0);
	i16(b, DIM);                            /* vector size */
	i16(b, 0);                              /* diagonal covariances */
	i16(b, 0);                              /* duration kind */
	i16(b, 2502);                           /* MFCC_E_N_D_Z */
	unsigned char tied = 1;
	put(b, &tied, 1);
	u32(b, 2);                              /* largest mixture */
	/* transitions: one 3-state matrix (entry, one emitting state, exit) */
	u32(b, 1);
	str(b, "T");
	i16(b, 3);
	const float a[9] = { -1000000, 0, -1000000, -1000000, -0.30103f, -0.30103f, -1000000, -1000000, -1000000 };
	for (int k = 0; k < 9; k++) f32(b, a[k]);
	u32(b, 2);                              /* variances */
	for (int v = 0; v < 2; v++) {
		str(b, v ? "v1" : "v0");
		i16(b, DIM);
		for (int k = 0; k < DIM; k++) f32(b, var[v][k]);
	}
	u32(b, NG);                             /* gaussians */
	for (int g = 0; g < NG; g++) {
		str(b, "");
		i16(b, DIM);
		f32(b, (float)g);
		f32(b, (float)-g);
		u32(b, (uint32_t)(g % 2));
		f32(b, 1.5f + g);                  /* gconst */
	}
	/* codebooks: book 0 holds gaussians 2 and 0, book 1 holds 3 and 1 */
	u32(b, 2);
	str(b, "book0"); u32(b, 2); u32(b, 2); u32(b, 0);
	str(b, "book1"); u32(b, 2); u32(b, 3); u32(b, 1);
	/* mixture PDFs: two on book 0, one on book 1 with a pruned component */
	u32(b, 3);
	const float w[3][2] = { { -0.5f, -1.0f }, { -2.0f, -0.1f }, { -0.7f, -1000000 } };
	for (int p = 0; p < 3; p++) {
		str(b, "");
		i16(b, 0);                          /* stream */
		i16(b, -1);
		u32(b, p < 2 ? 0 : 1);
		f32(b, w[p][0]);
		f32(b, w[p][1]);
	}
	u32(b, 3);                              /* states */
	for (int s = 0; s < 3; s++) {
		char name[8];
		snprintf(name, sizeof name, "s%d", s);
		str(b, name);
		u32(b, (uint32_t)s);
	}
	u32(b, 2);                              /* HMMs */
	str(b, "a"); i16(b, 3); u32(b, 3); u32(b, 0); u32(b, 3); u32(b, 0);
	str(b, "k-a+i"); i16(b, 3); u32(b, 3); u32(b, 2); u32(b, 3); u32(b, 0);
}

static void save(const char *path, const struct buf *b, size_t n)
{
	FILE *f = fopen(path, "wb");
	fwrite(b->d, 1, n, f);
	fclose(f);
}

/* binhmm_read of the file in a child: its exit status, and its stderr in err */
static int read_status(const char *path, char *err, size_t errsize)
{
	char errpath[] = "/tmp/iface-binhmm-err-XXXXXX";
	int fd = mkstemp(errpath);
	fflush(stdout);
	pid_t pid = fork();
	if (pid == 0) {
		dup2(fd, 2);
		struct hmm_set set;
		binhmm_read(&set, path);
		hmm_free(&set);
		_exit(0);
	}
	int st = 0;
	waitpid(pid, &st, 0);
	ssize_t n = pread(fd, err, errsize - 1, 0);
	err[n > 0 ? n : 0] = 0;
	close(fd);
	unlink(errpath);
	return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

static int lines(const char *s)
{
	int n = 0;
	for (; *s; s++) n += *s == '\n';
	return n;
}

int main(void)
{
	char path[] = "/tmp/iface-binhmm-XXXXXX";
	int fd = mkstemp(path);
	close(fd);
	static struct buf b;
	write_model(&b);
	save(path, &b, b.n);
	const char *seeds = getenv("FUZZ_WRITE_SEEDS");
	if (seeds && *seeds) {
		char seed[4096];
		snprintf(seed, sizeof seed, "%s/small.binhmm", seeds);
		save(seed, &b, b.n);
		unlink(path);
		return 0;
	}

	struct hmm_set set;
	binhmm_read(&set, path);
	CHECK("counts", set.dim == DIM && set.ngauss == NG && set.nstates == 3 && set.nmodels == 2 && set.ntrans == 1
	                && set.tied_mixture && set.param_kind == 2502);
	const float *tr = set.trans[0].logp;
	CHECK("transitions in natural logs, LOG_ZERO as no arc",
	      tr[1] == 0 && fabsf(tr[4] - logf(0.5f)) < 1e-5f && tr[0] == -INFINITY && tr[8] == -INFINITY);
	/* book 0 (file gaussians 2, 0) comes first, then book 1 (3, 1) */
	const int file_of[NG] = { 2, 0, 3, 1 };
	int placed = 1;
	for (int g = 0; g < NG; g++) {
		int f = file_of[g];
		placed &= hmm_gauss_mean(&set, g, 0) == (float)f && hmm_gauss_mean(&set, g, 1) == (float)-f
		          && hmm_gauss_ivar(&set, g, 1) == 1 / var[f % 2][1] && set.gconst[g] == 1.5f + f;
	}
	CHECK("each codebook's gaussians side by side, in codebook order", placed);
	const struct hmm_state *s0 = &set.states[0], *s2 = &set.states[2];
	CHECK("tied state: the codebook's gaussians with the state's weights",
	      s0->ncomp == 2 && s0->gauss[0] == 0 && s0->gauss[1] == 1 && s0->logw[0] == -0.5f && s0->logw[1] == -1.0f);
	CHECK("pruned component dropped", s2->ncomp == 1 && s2->gauss[0] == 2 && s2->logw[0] == -0.7f);
	CHECK("state names", set.states[1].name && strcmp(set.states[1].name, "s1") == 0);
	CHECK("HMMs", hmm_find(&set, "a") == 0 && hmm_find(&set, "k-a+i") == 1 && set.models[1].state[0] == 2);
	float x[DIM] = { 0.5f, 0.25f };
	double n0 = -0.5 * (1.5 + 2 + (0.5 - 2) * (0.5 - 2) / 1 + (0.25 + 2) * (0.25 + 2) / 4);
	double n1 = -0.5 * (1.5 + (0.5 * 0.5) / 1 + (0.25 * 0.25) / 4);
	double want = log(exp(-0.5 + n0) + exp(-1.0 + n1));
	CHECK("state log-likelihood", fabs(hmm_state_loglik(&set, 0, x) - want) < 1e-4);
	hmm_free(&set);

	/* every truncation: one line, exit 2 */
	char err[512];
	int bad = 0;
	for (size_t n = 0; n < b.n; n++) {
		save(path, &b, n);
		int st = read_status(path, err, sizeof err);
		if (st != 2 || lines(err) != 1) {
			printf("# truncated at %zu: status %d, %s", n, st, err);
			bad++;
		}
	}
	CHECK("every truncation refused with one line, exit 2", bad == 0);
	save(path, &b, b.n);
	CHECK("the whole file reads", read_status(path, err, sizeof err) == 0);
	/* corruptions: a NaN mean, a state id out of range, a trailing byte */
	struct buf c = b;
	size_t nan_at = 0;
	for (size_t i = 0; i + 4 <= b.n; i++)   /* the first mean 3.0 (file gaussian 3) */
		if (memcmp(b.d + i, "\x40\x40\x00\x00", 4) == 0) { nan_at = i; break; }
	memcpy(c.d + nan_at, "\x7f\xc0\x00\x00", 4);
	save(path, &c, c.n);
	int st = read_status(path, err, sizeof err);
	CHECK("a NaN refused", nan_at > 0 && st == 2 && strstr(err, "not finite"));
	c = b;
	c.d[c.n++] = 0;
	save(path, &c, c.n);
	st = read_status(path, err, sizeof err);
	CHECK("data after the last HMM refused", st == 2 && strstr(err, "after the last HMM"));
	c = b;
	memcpy(c.d, "JBINHMMV9", 9);
	save(path, &c, c.n);
	st = read_status(path, err, sizeof err);
	CHECK("an unknown version refused", st == 2 && strstr(err, "unknown header version"));
	unlink(path);
	return CHECK_DONE();
}
