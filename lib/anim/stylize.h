/* stylize.h - the cartoon look of a key stream (paper §4.2-4.3, Kawamoto et
 * al. 2008): Cut, Power and Decay, applied in that order.  The exact
 * formulas are in man/iface-stylize.1; in short:
 *
 *   speed between keys k-1 and k:  s_k = sqrt(dw' G dw / N) / (t_k - t_{k-1})
 *   V_k = (s_k + s_{k+1}) / 2
 *   Cut c:    remove round(c (K-2-H)) inner keys one by one, largest V first,
 *             recomputing V of the neighbours after each removal
 *   Power p:  w <- w ((1-p) + p P_k), P_k = RMS over the key's phoneme / max
 *   Decay d:  w'_k = (1-d) w_k + d w'_{k-1}
 * Hold keys (the H inner keys that hold a silence closed, keys.h) are left
 * as they are: never cut, no Power, no Decay; a speed into or out of one
 * is left out of V.
 */
#ifndef IFACE_STYLIZE_H
#define IFACE_STYLIZE_H

#include "audio/audio.h"
#include "render/character.h"
#include "streams/keys.h"

/* The paper's values (§5.1), in percent: used where neither the command
 * line nor the character's character.conf sets Cut, Power or Decay. */
#define STYLIZE_DEFAULT_CUT   10
#define STYLIZE_DEFAULT_POWER 30
#define STYLIZE_DEFAULT_DECAY 30

struct stylize_params {
	double cut, power, decay;  /* fractions in [0,1] */
	const double *gram;        /* nshapes x nshapes; NULL: identity */
	double nvertices;          /* N of the speed formula (1 with the identity) */
	const struct audio *audio; /* for Power; NULL: Power is not applied */
};

/* The parameters by number, for programs that set them by name (the
 * booth's tuning page): each is a percentage 0-100, its name the option
 * (--cut) and the character.conf key. */
enum { STYLIZE_CUT, STYLIZE_POWER, STYLIZE_DECAY, STYLIZE_NPARAMS };
/* "cut", "power", "decay" */
extern const char *const stylize_param_name[STYLIZE_NPARAMS];
/* The paper's value of parameter i, percent (STYLIZE_DEFAULT_...). */
double stylize_param_default(int i);
/* The fraction of parameter i in p. */
double *stylize_param(struct stylize_params *p, int i);
/* The percentage character.conf gives for parameter i, or NAN. */
double stylize_character_value(const struct character *ch, int i);
/* The parameters iface-stylize uses for keys: given[i] (a fraction) where
 * it is not NAN, else the character's character.conf, else the paper's
 * (ch may be NULL: no character); with a character, the metric G of its
 * mouth shapes into gram (MAX_SHAPES x MAX_SHAPES doubles).  Audio for
 * Power is the caller's to set. */
void stylize_params_for(struct stylize_params *p, const struct character *ch, const struct key_seq *keys,
                        const double given[STYLIZE_NPARAMS], double *gram);
/* The provenance line "cut=10 power=30 decay=30 character=NAME". */
void stylize_add_meta(struct key_seq *keys, const struct stylize_params *p, const struct character *ch);

/* The mouth speed between two keys (RMS vertex speed, units per second). */
double stylize_speed(const struct key *a, const struct key *b, int nshapes, const double *gram, double nvertices);
/* Power factors P_k in [0,1] of every key: RMS of the audio from the key to
 * the next one, over the largest such RMS.  Returns false if all are 0. */
bool stylize_power_factors(const struct key_seq *keys, const struct audio *audio, double *P);
/* G[i][j] = sum over vertices of d_i . d_j for the key stream's shapes, in
 * its order (G is nshapes x nshapes, row-major), d the character's shape
 * minus its neutral; dies if the character lacks one of them. */
void stylize_gram(const struct character *ch, const struct key_seq *keys, double *G);
/* Apply Cut, Power, Decay to keys in place. */
void stylize(struct key_seq *keys, const struct stylize_params *p);

#endif
