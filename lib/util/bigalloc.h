/* bigalloc.h - buffers of half a megabyte or more that are filled at once
 * (a noise-adapted copy of an acoustic model's Gaussians, noiseadapt.h):
 * on transparent huge pages where the kernel offers them.  The first touch
 * of each fresh 4 KiB page costs the kernel a fault; on the virtual
 * machines this project runs on that is ~10 us a page (a 1.7 MB copy:
 * 5 ms), against ~0.3 ms for a 2 MiB huge page.  Where the kernel has no
 * huge pages (or refuses the hint) the buffer is ordinary memory.
 */
#ifndef IFACE_BIGALLOC_H
#define IFACE_BIGALLOC_H

#include <stddef.h>

/* Buffers from this size on are placed on huge pages. */
#define BIGALLOC_MIN ((size_t)512 << 10)

/* n bytes, never NULL (dies with exit 1 as xmalloc does); free with
 * free(), grow with xrealloc.  Below BIGALLOC_MIN: xmalloc. */
void *xmalloc_big(size_t n);

#endif
