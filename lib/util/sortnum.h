/* sortnum.h - arrays of numbers sorted ascending in place (qsort with the
 * one comparison of each type: the quantiles of the speech span, the
 * noise adaptation's energy classes, the median phone score). */
#ifndef IFACE_SORTNUM_H
#define IFACE_SORTNUM_H

#include <stddef.h>

void sort_floats(float *v, size_t n);
void sort_doubles(double *v, size_t n);

#endif
