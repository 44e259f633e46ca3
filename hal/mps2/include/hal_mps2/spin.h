/*
 * A loop of exactly known length: 2 instructions per iteration (subs and a taken bne; the
 * last falls through), plus the mov. In asm, so the compiler cannot change the count:
 * for measuring the instruction counter and for burning a chosen number of instructions.
 */
#ifndef HAL_MPS2_SPIN_H
#define HAL_MPS2_SPIN_H

#include <stdint.h>

static inline void hal_mps2_spin(uint32_t iterations)
{
    __asm__ volatile(
        "mov r0, %0\n"
        "1:\n\t"
        "subs r0, r0, #1\n\t"
        "bne 1b\n\t"
        :
        : "r"(iterations)
        : "r0", "cc");
}

#endif /* HAL_MPS2_SPIN_H */
