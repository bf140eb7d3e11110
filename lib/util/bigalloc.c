/* bigalloc.c - buffers on transparent huge pages (bigalloc.h). */
#include "util/bigalloc.h"

#include <stdlib.h>
#include <sys/mman.h>

#include "util/die.h"

/* the huge page size of x86-64 and arm64 (4 KiB base pages) */
#define BIGALLOC_HUGE ((size_t)2 << 20)

void *xmalloc_big(size_t n)
{
	if (n < BIGALLOC_MIN)
		return xmalloc(n);
	size_t size = (n + BIGALLOC_HUGE - 1) / BIGALLOC_HUGE * BIGALLOC_HUGE;
	void *p = aligned_alloc(BIGALLOC_HUGE, size);
	if (!p)
		die("out of memory (%zu bytes)", n);
#ifdef MADV_HUGEPAGE
	madvise(p, size, MADV_HUGEPAGE);   /* a hint: refused, the pages are 4 KiB ones */
#endif
	return p;
}
