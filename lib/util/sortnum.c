/* sortnum.c - ascending sorts of float and double arrays (sortnum.h). */
#include "util/sortnum.h"

#include <stdlib.h>

static int cmp_float(const void *a, const void *b)
{
	float x = *(const float *)a, y = *(const float *)b;
	return x < y ? -1 : x > y;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

void sort_floats(float *v, size_t n)
{
	qsort(v, n, sizeof *v, cmp_float);
}

void sort_doubles(double *v, size_t n)
{
	qsort(v, n, sizeof *v, cmp_double);
}
