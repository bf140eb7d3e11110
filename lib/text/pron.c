/* pron.c - phone sequences and the phone sets they are in (see pron.h). */
#include "text/pron.h"

#include <stdlib.h>
#include <string.h>

#include "util/die.h"

static const char julius_phones[] =
	"a i u e o a: i: u: e: o: N q k s t n h m y r w g z d b p f j ts ch sh "
	"ky gy ny hy my ry by py dy";
static const char arpabet_phones[] =
	"AA AE AH AO AW AY B CH D DH EH ER EY F G HH IH IY JH K L M N NG OW OY P R "
	"S SH T TH UH UW V W Y Z ZH";

const char *phone_set_list(enum phone_set set)
{
	return set == PHONESET_ARPABET ? arpabet_phones : julius_phones;
}

bool phone_valid(const char *name, enum phone_set set)
{
	const char *list = phone_set_list(set);
	size_t n = strlen(name);
	if (n == 0 || strchr(name, ' '))
		return false;
	if (set == PHONESET_ARPABET && !strcmp(name, PHONE_EN_GLOTTAL_STOP))
		return true;   /* the English model's silence, which the Japanese map writes */
	for (const char *p = list; (p = strstr(p, name)); p += n)
		if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
			return true;
	return false;
}

void pron_add(struct pron *p, const char *phone)
{
	bool pause = !strcmp(phone, "|");
	if (pause && (p->count == 0 || !strcmp(p->units[p->count - 1].phone, "|")))
		return;
	if (strlen(phone) >= sizeof p->units[0].phone)
		die("phone name too long: %s", phone);
	GROW(p->units, p->cap, p->count + 1);
	strcpy(p->units[p->count++].phone, phone);
}

void pron_trim(struct pron *p)
{
	if (p->count > 0 && !strcmp(p->units[p->count - 1].phone, "|"))
		p->count--;
}

void pron_free(struct pron *p)
{
	free(p->units);
	p->units = NULL;
	p->count = p->cap = 0;
}

void pron_print(const struct pron *p, FILE *f)
{
	for (size_t i = 0; i < p->count; i++)
		fprintf(f, "%s%s", i ? " " : "", p->units[i].phone);
}
