/* params.h - the settings the animator's tuning page offers: every option
 * of iface-visemes and iface-stylize that shapes the mouth's motion
 * (--lead, --release, --min-frames; --cut, --power, --decay), by the same
 * names, which are also their character.conf keys where the programs read
 * one, with their ranges, units and defaults from the modules that own
 * them (visemes.h, stylize.h).  A job's
 * value NAN means "the character's, else the default", as the programs
 * do; tests/boothd/params.sh checks that this list and the programs'
 * --help name the same options.
 */
#ifndef IFACE_BOOTH_PARAMS_H
#define IFACE_BOOTH_PARAMS_H

#include "anim/stylize.h"
#include "anim/visemes.h"
#include "render/character.h"

enum { BOOTH_LEAD, BOOTH_RELEASE, BOOTH_MIN_FRAMES, BOOTH_CUT, BOOTH_POWER, BOOTH_DECAY, BOOTH_NPARAMS };

struct booth_param {
	const char *name;        /* the option (--NAME) and the character.conf key */
	const char *program;     /* "iface-visemes" or "iface-stylize" */
	const char *title, *help, *unit;
	double min, max;         /* what the option takes */
	double slider_max;       /* the tuning page's slider's end */
	bool in_conf;            /* a character.conf key (Save writes it) */
	bool whole;              /* whole numbers only */
};
extern const struct booth_param booth_params[BOOTH_NPARAMS];

/* The default of parameter i (when neither the job nor the character
 * gives one), in its unit. */
double booth_param_default(int i);
/* The character's value of parameter i (its character.conf), or NAN. */
double booth_character_param(const struct character *ch, int i);
/* Set it (a character.conf read again: the tuning page may have saved). */
void booth_set_character_param(struct character *ch, int i, double v);
/* iface-visemes' options from given (NAN: the character's, else the
 * default), and its minimum hold in frames. */
void booth_visemes_options(const struct character *ch, const double given[BOOTH_NPARAMS], struct visemes_options *o,
                           int *min_frames);
/* iface-stylize's given fractions (stylize_params_for) from given. */
void booth_stylize_given(const double given[BOOTH_NPARAMS], double out[STYLIZE_NPARAMS]);

#endif
