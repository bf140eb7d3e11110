/* textin_numbers.c - parse_double's fast path for plain decimals gives
 * strtod's double bit for bit (random decimals of every length and place
 * of the point, signs, edge forms), and parse_long strtol's value; both
 * still reject what they rejected. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "util/textin.h"

static unsigned long long state = 88172645463325252ull;
static unsigned long long next(void)
{
	state ^= state << 13;
	state ^= state >> 7;
	state ^= state << 17;
	return state;
}

int main(void)
{
	long mismatches = 0, tried = 0;
	char buf[64];
	for (int i = 0; i < 200000; i++) {
		int ndigits = 1 + (int)(next() % 17), point = (int)(next() % (ndigits + 2)) - 1;
		int k = 0;
		if (next() % 3 == 0)
			buf[k++] = '-';
		for (int d = 0; d < ndigits; d++) {
			if (d == point)
				buf[k++] = '.';
			buf[k++] = (char)('0' + next() % 10);
		}
		if (point == ndigits)
			buf[k++] = '.';
		buf[k] = '\0';
		double got, want = strtod(buf, NULL);
		tried++;
		if (!parse_double(buf, &got) || memcmp(&got, &want, sizeof got)) {
			if (mismatches++ < 5)
				printf("# %s: %.17g, strtod %.17g\n", buf, got, want);
		}
	}
	printf("# %ld decimals\n", tried);
	CHECK("parse_double equals strtod on random plain decimals", mismatches == 0);
	double d;
	CHECK("parse_double -0 keeps the sign", parse_double("-0", &d) && d == 0 && 1 / d < 0);
	CHECK("parse_double .5 and 5.", parse_double(".5", &d) && d == 0.5 && parse_double("5.", &d) && d == 5);
	CHECK("parse_double exponents", parse_double("1e-3", &d) && d == 1e-3 && parse_double("-2.5E2", &d) && d == -250);
	CHECK("parse_double rejects junk", !parse_double("", &d) && !parse_double("-", &d) && !parse_double(".", &d) &&
	      !parse_double("1.2.3", &d) && !parse_double(" 1", &d) && !parse_double("1x", &d) &&
	      !parse_double("nan", &d) && !parse_double("1e999", &d));
	long l;
	CHECK("parse_long plain", parse_long("123", &l) && l == 123 && parse_long("-45", &l) && l == -45 &&
	      parse_long("+7", &l) && l == 7 && parse_long("007", &l) && l == 7);
	CHECK("parse_long long numbers", parse_long("9223372036854775807", &l) && l == 9223372036854775807L &&
	      !parse_long("9223372036854775808", &l));
	CHECK("parse_long rejects junk", !parse_long("", &l) && !parse_long("-", &l) && !parse_long("1.5", &l) &&
	      !parse_long(" 1", &l) && !parse_long("12a", &l));
	return CHECK_DONE();
}
