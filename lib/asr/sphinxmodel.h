/* sphinxmodel.h - reading a CMU Sphinx acoustic model directory, such as
 * the one Debian's pocketsphinx-en-us ships in
 * /usr/share/pocketsphinx/model/en-us/en-us (formats learnt from the
 * pocketsphinx sources; the reader is ours):
 *   mdef                 model definition: base (CI) phones, triphones with
 *                        word position, their senone (tied state) sequences
 *                        and transition matrices; the binary "BMDF" form
 *                        (bin_mdef.c) or the text form, version 0.3 (mdef.c)
 *   means, variances     s3 binary float files: a text header "s3" ...
 *                        "endhdr", the byte-order magic 0x11223344, then
 *                        codebooks x streams x densities x veclen floats and
 *                        a checksum (ms_gauden.c, bio.c)
 *   mixture_weights      s3 float file, senones x streams x densities, or
 *   sendump              8-bit (or 4-bit clustered) quantised -log weights,
 *                        stored stream x density x senone (ptm_mgau.c,
 *                        s2_semi_mgau.c)
 *   transition_matrices  s3 float file, tmats x states x (states + 1)
 *   feat.params          the front end (sphinxfe.h)
 *   noisedict            filler words -> filler phones
 * Corrupt, truncated or inconsistent files die with one line naming the
 * file (exit 2).  Loading the en-us model takes a few milliseconds.
 */
#ifndef IFACE_SPHINXMODEL_H
#define IFACE_SPHINXMODEL_H

#include <stdbool.h>
#include <stdint.h>

#include "asr/sphinxfe.h"

enum { SPHINX_MAX_STREAMS = 8 };
/* Word positions of a triphone, in Sphinx's order "ibesu". */
enum sphinx_wpos { SPHINX_WPOS_INTERNAL, SPHINX_WPOS_BEGIN, SPHINX_WPOS_END, SPHINX_WPOS_SINGLE };

struct sphinx_phone {
	int ssid;              /* senone sequence */
	int tmat;
	int base, lc, rc;      /* CI phone ids; lc = rc = -1 for a CI phone */
	int wpos;              /* enum sphinx_wpos (CI phones: 0) */
};

struct sphinx_region { void *addr; size_t size; bool mapped; };

/* Large arrays point into the files themselves (mapped read-only) when
 * their byte order and alignment allow, as pocketsphinx does: loading
 * then touches no fresh memory worth speaking of. */
struct sphinx_model {
	char *dir;
	/* mdef */
	int n_ciphone, n_phone, n_emit_state, n_ci_sen, n_sen, n_tmat, n_sseq;
	int sil;                   /* CI id of SIL, or -1 */
	char **ciname;             /* n_ciphone */
	bool *filler;              /* per CI phone */
	const unsigned char *phone_rec;  /* n_phone records of 12 bytes (bin_mdef.h) */
	const uint16_t *sseq;      /* n_sseq * n_emit_state senone ids */
	const unsigned char *cd_tree;    /* binary mdef's context tree, or NULL */
	int n_cd_tree;
	struct sphinx_index *index;      /* text mdef: our own triphone lookup */
	int *sen2cb;               /* codebook of each senone (its CI phone for PTM) */
	/* means and variances (variances floored at 1e-4 like -varfloor) */
	int n_cb, n_stream, n_density;
	int veclen[SPHINX_MAX_STREAMS], stream_off[SPHINX_MAX_STREAMS + 1];
	int dim;                   /* sum of veclen */
	const float *mean, *var;   /* [cb][stream][density][veclen]: sphinx_gauss_off() */
	float *gconst;             /* per gaussian (cb, stream, density):
	                              veclen ln(2 pi) + sum ln var */
	/* mixture weights: sendump bytes [stream][density][senone] through
	 * qtable (natural logs), or mixture_weights as natural logs in the
	 * same layout */
	const unsigned char *qw;
	float qtable[256];
	float *logw;
	bool from_sendump;
	/* transition matrices: linear, normalised and floored (-tmatfloor
	 * 1e-4 on the non-zero ones), [tmat][from][to], to = n_emit_state is
	 * the exit */
	float *tmat;
	/* feat.params */
	struct sphinx_feparams fe;
	/* noisedict: filler words and their phones */
	int n_noise;
	char **noise_word, **noise_phone;
	/* memory to give back: mapped files and copies */
	struct sphinx_region region[16];
	int nregion;
};

/* Does dir look like a Sphinx model (has mdef and means)? */
bool sphinx_model_is_dir(const char *dir);
/* Load every file of dir; dies (exit 2, naming the file) on bad input. */
void sphinx_model_load(struct sphinx_model *m, const char *dir);
void sphinx_model_free(struct sphinx_model *m);

/* CI phone id of a name, or -1. */
int sphinx_ciphone(const struct sphinx_model *m, const char *name);
/* Phone pid (0 <= pid < n_phone). */
struct sphinx_phone sphinx_phone(const struct sphinx_model *m, int pid);
/* Phone id of the triphone base with contexts lc, rc at word position
 * wpos, backing off like bin_mdef_phone_id_nearest (other positions,
 * silence for filler or word-edge contexts) and finally to the CI phone.
 * lc or rc < 0: the CI phone. */
int sphinx_triphone(const struct sphinx_model *m, int base, int lc, int rc, enum sphinx_wpos wpos);
/* Senone of emitting state j (0-based) of phone pid. */
int sphinx_senone(const struct sphinx_model *m, int pid, int j);
/* Offset into mean/var of density d of stream f in codebook cb. */
size_t sphinx_gauss_off(const struct sphinx_model *m, int cb, int f, int d);
/* Natural-log weight of density d of stream f in senone s. */
static inline float sphinx_logw(const struct sphinx_model *m, int s, int f, int d)
{
	size_t i = ((size_t)f * (size_t)m->n_density + (size_t)d) * (size_t)m->n_sen + (size_t)s;
	return m->qw ? m->qtable[m->qw[i]] : m->logw[i];
}
/* Number of triphones (n_phone - n_ciphone). */
int sphinx_n_triphone(const struct sphinx_model *m);

/* Log-likelihood of senone s for a feature vector x (dim values) the way
 * pocketsphinx's PTM scorer computes it: per stream, the topn best
 * gaussians of the senone's codebook, log-added with their weights; the
 * streams' scores added.  Natural logs. */
float sphinx_senone_loglik(const struct sphinx_model *m, int s, const float *x, int topn);

/* The model as the aligner's HMM set (hmm.h), loaded once: base phones as
 * HMMs named by their phone (AA ... ZH, SIL, +NSN+, +SPN+), 3 emitting
 * states (senones) and the phone's transition matrix with an entry state
 * added; triphones "l-p+r" (word-internal first, then the other word
 * positions), "p+r" (after silence, word-initial) and "l-p" (before
 * silence, word-final) resolved on demand through the mdef's tree, not
 * listed; states scored by sphinx_senone_loglik (top 4, as pocketsphinx's
 * default -topn), features by sphinxfe.h with the model's feat.params.
 * frontend "sphinx". */
struct hmm_set;
void sphinx_hmm_load(struct hmm_set *set, const char *dir);

#endif
