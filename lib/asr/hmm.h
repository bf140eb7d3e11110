/* hmm.h - an acoustic model in memory: a set of HMMs whose emitting states
 * output Gaussian mixtures with diagonal covariances, the way HTK, Julius
 * and CMU Sphinx models all reduce to.  Every reader (binhmm.c for Julius
 * binary files, htkmmf.c for HTK MMF text, the Sphinx reader) builds one of
 * these through the hmm_add_* calls below, and the aligner only sees this.
 *
 * Layout (indices, not pointers, so that readers can build in any order):
 *   gaussians  means and inverse variances in blocks of HMM_BLOCK (below;
 *              hmm_gauss_mean/hmm_gauss_ivar read one value), gconst[g]
 *              gconst = dim*ln(2 pi) + sum ln(variance)   (HTK's GCONST)
 *              log N(x; g) = -0.5 * (gconst + sum (x-mean)^2 * ivar)
 *   states     a mixture: ncomp components, each a gaussian index and a
 *              natural-log weight; tied-mixture states (Julius PTM, Sphinx
 *              semi-continuous/PTM) share gaussian indices, and name the
 *              codebook they draw on
 *   codebooks  a tied-mixture model's gaussian sets: a tied state scores
 *              only the tmix gaussians of its codebook that are likeliest
 *              for the frame (Julius' -tmix, default HMM_TMIX_DEFAULT),
 *              each with the state's weight; tmix 0: every component.  The
 *              scorer (hmm_scorer_state) finds them as Julius 4.6 does by
 *              default (its beam Gaussian pruning from the frame before's
 *              list), hmm_state_loglik exactly (Julius' "safe" pruning)
 *   trans      an n x n matrix of natural-log transition probabilities over
 *              the model's n states, HTK style: state 0 is the non-emitting
 *              entry, n-1 the non-emitting exit; -INFINITY = no arc
 *   models     physical HMMs: a name, n states (as trans), the emitting
 *              states 1..n-2 as state indices, a trans index
 *   logical    logical name -> physical model (Julius' logicalTri / HTK
 *              HMMList: "a-k+i" -> "a-k+i" or a tied physical model);
 *              every physical model is also its own logical name
 * All log values are natural logarithms (Julius stores transitions in
 * log10 internally: readers convert).
 */
#ifndef IFACE_HMM_H
#define IFACE_HMM_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define HMM_BLOCK 8   /* hmm_block_loglik is written for 8 (two 4-wide vectors) */
/* Gaussians a tied state scores, the likeliest of its codebook (Julius'
 * -tmix default); and the log-likelihood of a tied state whose weights
 * leave out all of them (Julius' LOG_ZERO, in natural log: finite, so that
 * a path through it is not lost). */
#define HMM_TMIX_DEFAULT 2
#define HMM_TMIX_MAX 64
/* The beam of that choice, on the scale of the sum (x - mean)^2 / variance
 * (Julius' TMBEAMWIDTH; see hmm_scorer_state). */
#define HMM_TMIX_BEAM 5.0f
#define HMM_LOG_ZERO (-1e6f)

/* HTK parameter kinds (HTK book, "Parameter Kinds"): base | qualifiers. */
enum {
	HMM_KIND_WAVEFORM = 0, HMM_KIND_LPC = 1, HMM_KIND_LPREFC = 2,
	HMM_KIND_LPCEPSTRA = 3, HMM_KIND_LPDELCEP = 4, HMM_KIND_IREFC = 5,
	HMM_KIND_MFCC = 6, HMM_KIND_FBANK = 7, HMM_KIND_MELSPEC = 8,
	HMM_KIND_USER = 9, HMM_KIND_DISCRETE = 10, HMM_KIND_PLP = 11,
	HMM_KIND_BASEMASK = 0x3f,
	HMM_QUAL_E = 0x40, HMM_QUAL_N = 0x80, HMM_QUAL_D = 0x100,
	HMM_QUAL_A = 0x200, HMM_QUAL_C = 0x400, HMM_QUAL_Z = 0x800,
	HMM_QUAL_K = 0x1000, HMM_QUAL_0 = 0x2000, HMM_QUAL_V = 0x4000,
	HMM_QUAL_T = 0x8000,
};

/* Analysis settings a model file may embed (Julius binhmm "P" header,
 * Sphinx feat.params).  Zero/negative fields mean "not said". */
struct hmm_analysis {
	int rate;            /* Hz */
	int window;          /* samples */
	int shift;           /* samples */
	double preemph;
	int nchan;           /* mel channels */
	int nceps;
	int lifter;
	int delta_window, accel_window;
	double lo_hz, hi_hz; /* filterbank cut-offs, < 0 / <= 0: none */
	double sil_floor, escale;
	bool enormal, raw_energy, zero_mean, use_power;
};

struct hmm_state {
	char *name;          /* macro name (~s), or NULL */
	int codebook;        /* the codebook of a tied state, -1: none */
	bool ascending;      /* gauss[] in ascending order (hmm_finish) */
	int ncomp;
	int *gauss;          /* ncomp gaussian indices */
	float *logw;         /* ncomp natural-log mixture weights */
};

struct hmm_trans {
	char *name;          /* macro name (~t), or NULL */
	int n;
	float *logp;         /* n*n, row = from, column = to */
};

struct hmm_model {
	char *name;
	int n;               /* states including entry and exit */
	int *state;          /* n-2 state indices, for states 1..n-2 */
	int trans;
};

struct hmm_logical {
	char *name;
	int model;
};

/* A compiled image's logical names (hmmimage.h): a name's offset in the
 * image's name pool, its model; sorted by name. */
struct hmm_ltab {
	uint32_t name;
	int32_t model;
};
struct mapfile;

/* For readers whose models do not reduce to the arrays below without
 * great cost (CMU Sphinx: three feature streams whose mixtures multiply,
 * 137,053 triphones too many to list at start-up): hooks that hmm.c and
 * the aligner call.  Each is optional (NULL); the reader allocates the
 * struct, hmm_free calls free_ctx and frees it. */
struct hmm_set;
struct hmm_hooks {
	void *ctx;                 /* the reader's */
	/* The model for a logical name that is not listed, or -1.  May append
	 * a model to set->models (the reader reserves models_cap beforehand
	 * and locks, so that decoders in other threads are safe). */
	int (*resolve)(const struct hmm_set *set, const char *logical);
	/* State log-likelihoods instead of the state's mixture (the states
	 * then need no gauss/logw arrays, nor the set mean/ivar/gconst: ngauss
	 * and ncomp may just count for reports).  scratch is per scorer (NULL
	 * from hmm_state_loglik: no caching); t numbers the frame (-1:
	 * unknown). */
	void *(*scratch_new)(const struct hmm_set *set);
	void (*scratch_free)(void *scratch);
	float (*state_loglik)(const struct hmm_set *set, void *scratch, long t, const float *x, int state);
	/* The model's own front end (set->frontend names it): features of n
	 * samples at analysis.rate on the 16-bit scale, with VTLN factor warp
	 * (1 = none); exactly as many frames as an HTK front end with
	 * analysis.window and analysis.shift gives ((n - window)/shift + 1),
	 * nframes * dim values, malloc'd. */
	float *(*features)(const struct hmm_set *set, const float *samples, size_t n, double warp, size_t *nframes);
	void (*free_ctx)(void *ctx);
};

struct hmm_set {
	char *source;              /* file it came from, for messages */
	char frontend[16];         /* "htk" (HTK/Julius MFCC) or "sphinx" */
	unsigned param_kind;       /* HTK kind the model was trained on */
	int dim;                   /* feature vector size */
	bool has_analysis;
	struct hmm_analysis analysis;
	bool tied_mixture;         /* informative: states share codebooks */

	size_t ngauss, gauss_cap;
	float *gconst;
	/* the gaussians in blocks of HMM_BLOCK, each block stored
	 * dimension-major (mean of gaussian b*HMM_BLOCK+l, dimension d at
	 * bmean[(b*dim + d)*HMM_BLOCK + l]) so that one block's likelihoods are
	 * computed side by side in vector registers; the only copy (a model's
	 * start-up is mostly the first touch of fresh memory) */
	float *bmean, *bivar;

	size_t nstates, states_cap;
	struct hmm_state *states;
	/* codebooks (tied mixtures): codebook c's gaussians are
	 * codebook_gauss[codebook_at[c] .. codebook_at[c+1]); tmix: how many a
	 * tied state scores (0: all of its components) */
	size_t ncodebooks, codebooks_cap;
	size_t *codebook_at;
	int *codebook_gauss;
	size_t codebook_gauss_cap;
	int tmix;
	/* made by hmm_finish: each codebook's gaussian blocks, as state_block */
	size_t *codebook_block_at, *codebook_block;
	bool *codebook_dense;      /* codebook c is whole blocks of consecutive gaussians */
	/* made by hmm_finish: the distinct gaussian blocks each state's
	 * components lie in, state i's at state_block[state_block_at[i] ..
	 * state_block_at[i+1]) (what a scorer computes for it) */
	size_t *state_block_at, *state_block;
	size_t ntrans, trans_cap;
	struct hmm_trans *trans;
	size_t nmodels, models_cap;
	struct hmm_model *models;
	size_t nlogical, logical_cap;
	struct hmm_logical *logical;   /* sorted by name after hmm_finish */
	struct hmm_hooks *hooks;       /* NULL for plain models */
	/* a set mapped from a compiled image (hmmimage.h): its arrays point
	 * into the image (only states, trans and models are its own), its
	 * logical names are the image's table (ltab, names in ltab_pool;
	 * logical is NULL), and it cannot be added to */
	struct mapfile *image;
	const struct hmm_ltab *ltab;
	const char *ltab_pool;
};

void hmm_init(struct hmm_set *set, const char *source);
void hmm_free(struct hmm_set *set);

/* Builders.  hmm_add_gauss takes variances (not inverses); gconst < 0
 * (or NAN) computes it.  Returns the new index. */
int hmm_add_gauss(struct hmm_set *set, const float *mean, const float *var, double gconst);
/* Room for n gaussians (set->dim must be set): saves regrowing. */
void hmm_reserve_gauss(struct hmm_set *set, size_t n);
/* Weights are natural logs; components whose log weight is -INFINITY are
 * dropped.  Arrays are copied. */
int hmm_add_state(struct hmm_set *set, const char *name, int ncomp, const int *gauss, const float *logw);
/* A codebook of n gaussians (copied); returns its index.  A state is
 * tied to it by setting states[s].codebook (all its components must be
 * the codebook's). */
int hmm_add_codebook(struct hmm_set *set, int n, const int *gauss);
/* logp: n*n natural logs, copied. */
int hmm_add_trans(struct hmm_set *set, const char *name, int n, const float *logp);
/* state: n-2 indices, copied. */
int hmm_add_model(struct hmm_set *set, const char *name, int n, const int *state, int trans);
/* name -> the physical model called physical; false if there is none
 * (a linear search: for long lists use hmm_find on a finished set and
 * hmm_add_logical_index). */
bool hmm_add_logical(struct hmm_set *set, const char *name, const char *physical);
void hmm_add_logical_index(struct hmm_set *set, const char *name, int model);
/* Check indices, add physical names as logical ones, sort: call once after
 * the last hmm_add_*.  Dies (exit 2, naming set->source) on an
 * inconsistent set. */
void hmm_finish(struct hmm_set *set);
/* Each state's gaussian blocks (state_block_at, state_block), in the order
 * of first use: hmm_finish calls it; a copy whose states changed
 * (noiseadapt.h) calls it again. */
void hmm_index_blocks(struct hmm_set *set);
/* The same for a set whose states are those of like (a finished set with
 * the same number of states) but for the states with changed[i]: their
 * lists computed, the others copied from like (a copy's 200,000
 * components are not looked at again). */
void hmm_index_blocks_like(struct hmm_set *set, const struct hmm_set *like, const bool *changed);

/* Model index of a physical name (linear: for readers), or -1. */
int hmm_find_physical(const struct hmm_set *set, const char *name);
/* Model index of a logical name (binary search after hmm_finish, then
 * hooks->resolve), or -1. */
int hmm_find(const struct hmm_set *set, const char *logical);
/* The i-th logical name (in name order) and its model, i < set->nlogical. */
const char *hmm_logical_name(const struct hmm_set *set, size_t i);
int hmm_logical_model(const struct hmm_set *set, size_t i);

/* Dimension i of gaussian g's mean and inverse variance. */
float hmm_gauss_mean(const struct hmm_set *set, int g, int i);
float hmm_gauss_ivar(const struct hmm_set *set, int g, int i);
/* Sets dimension i of gaussian g's mean (an adapted copy's, mllr.h). */
void hmm_gauss_set_mean(struct hmm_set *set, int g, int i, float v);
/* log N(x) of one gaussian, x of set->dim values. */
float hmm_gauss_loglik(const struct hmm_set *set, int g, const float *x);
/* log N(x) of the HMM_BLOCK gaussians of block b into out[HMM_BLOCK]
 * (past the last gaussian: -INFINITY).  The same numbers as
 * hmm_gauss_loglik, to the bit, with SSE, AVX2 or AVX-512 (no FMA: each
 * lane adds its dimensions in order, exactly like the scalar loop). */
void hmm_block_loglik(const struct hmm_set *set, size_t b, const float *x, float *out);
/* log sum_i exp(v[i]) over n >= 1 terms (terms 24 or more below the
 * largest left out): the log-add of mixture components. */
float hmm_log_sum(const float *v, int n);
/* log sum_m w_m N(x; g_m) of one state (log-add of the components; of
 * the tmix likeliest gaussians of its codebook for a tied state). */
float hmm_state_loglik(const struct hmm_set *set, int state, const float *x);

/* Per-frame cache of gaussian log-likelihoods, so that tied-mixture states
 * that share a codebook compute each gaussian once per frame.  Not shared
 * between threads: one per decoder. */
struct hmm_scorer {
	const struct hmm_set *set;
	const float *x;            /* current frame */
	long frame;                /* stamp of the current frame */
	long *gstamp;              /* per gaussian block: frame its cache is for */
	float *gcache;
	long *sstamp;              /* per state */
	float *scache;
	long *cstamp;              /* per codebook: frame its top list is for */
	int *ctop;                 /* per codebook: its tmix likeliest gaussians */
	int *ctop_n;
	float *tmp;                /* a state's components, a codebook's gaussians */
	unsigned char *bpruned;    /* per gaussian block: the lanes its codebook's beam dropped this frame */
	int tmix;                  /* gaussians a tied state scores (0: all); set->tmix unless changed */
	bool tmix_exact;           /* its codebook's likeliest exactly, not as Julius finds them */
	void *scratch;             /* hooks->scratch_new's */
};
void hmm_scorer_init(struct hmm_scorer *sc, const struct hmm_set *set);
/* Score tied states with the tmix likeliest gaussians of their codebooks
 * (0: every component), found exactly (exact) or as Julius 4.6 finds them
 * (the default: set->tmix, Julius' beam). */
void hmm_scorer_tied(struct hmm_scorer *sc, int tmix, bool exact);
void hmm_scorer_free(struct hmm_scorer *sc);
/* Make x (dim values, kept by pointer) the current frame number t. */
void hmm_scorer_frame(struct hmm_scorer *sc, long t, const float *x);
float hmm_scorer_state(struct hmm_scorer *sc, int state);

/* "MFCC_E_D_N_Z" for a kind (buf of at least 64 bytes); returns buf. */
char *hmm_kind_name(unsigned kind, char *buf);
/* Parse such a name; false if it is not one. */
bool hmm_kind_parse(const char *name, unsigned *kind);
/* Totals for reports and tests: mixture components over all states. */
size_t hmm_total_components(const struct hmm_set *set);

#endif
