/* cpu.c - the CPU's vector instructions (see cpu.h). */
#include "util/cpu.h"

static bool detected, avx2, avx2_fma;

static void detect(void)
{
#ifdef CPU_X86_SIMD
	__builtin_cpu_init();
	avx2 = __builtin_cpu_supports("avx2");
	avx2_fma = avx2 && __builtin_cpu_supports("fma");
#endif
}

/* before main, while there is one thread: afterwards the flags are only read */
__attribute__((constructor)) static void cpu_detect(void)
{
	detect();
	detected = true;
}

bool cpu_has_avx2(void)
{
	if (!detected)
		detect();
	return avx2;
}

bool cpu_has_avx2_fma(void)
{
	if (!detected)
		detect();
	return avx2_fma;
}
