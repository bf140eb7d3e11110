/* phonemap.h - Japanese (Julius phones) to English (ARPAbet) phones, so that
 * a machine without the Japanese models can still align Japanese with the
 * English pocketsphinx model (iface-align warns that it is less accurate).
 * The map, and why each choice, is in phonemap.c and man/iface-g2p.1.
 */
#ifndef IFACE_PHONEMAP_H
#define IFACE_PHONEMAP_H

#include <stddef.h>

#include "text/pron.h"

/* Map ja (Julius phones and "|") to ARPAbet, appended to en.  *origin
 * (malloc'd, one entry per unit added to en; NULL to not ask) gets, for each
 * English unit, the index in ja of the Japanese unit it stands for, so that
 * an English alignment can be labelled back with the Japanese phones (the
 * English units of one Japanese unit are consecutive).  Every Japanese unit
 * gives at least one English unit.  Dies on a phone outside the Julius set. */
void phonemap_ja_to_en(const struct pron *ja, struct pron *en, size_t **origin);

#endif
