/* cpu.h - which vector instructions this CPU has, the one check of them,
 * for the modules that carry AVX2 code paths beside their portable ones
 * (asr/hmm, asr/mfcc, denoise/pfdenoise; each path gives the same bits).
 * CPU_X86_SIMD is defined where such paths can be compiled: x86-64 with
 * GCC's or Clang's target attributes and __builtin_cpu_supports.
 */
#ifndef IFACE_CPU_H
#define IFACE_CPU_H

#include <stdbool.h>

#if defined(__x86_64__) && defined(__GNUC__)
#define CPU_X86_SIMD 1
#endif

/* AVX2; AVX2 and FMA.  Asked once before main (and on the first call if
 * that comes first, from another constructor); false without CPU_X86_SIMD. */
bool cpu_has_avx2(void);
bool cpu_has_avx2_fma(void);

#endif
