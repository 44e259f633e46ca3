/*
 * Measures how many instructions one SysTick tick is under QEMU's -icount shift=0, the
 * factor hal_cycle_counter() multiplies by (HAL_MPS2_INSTRUCTIONS_PER_TICK). Runs a loop
 * of exactly known length (2 instructions per iteration) and divides by the ticks seen.
 * Exit status 0 iff the factor is 40 within the +-1 tick reading resolution.
 */
#include <stdint.h>

#include "hal/hal.h"
#include "hal_mps2/cycle_counter.h"
#include "hal_mps2/fmt.h"

#define LOOP_ITERATIONS 2000000u

/* 2 * iterations instructions: subs + a taken bne per iteration (the last one falls
 * through), plus the mov; asm so that the compiler cannot change the count. */
static void spin(uint32_t iterations)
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

int main(void)
{
    /* The same reading twice with nothing between: the overhead of one measurement. */
    const uint32_t e0 = hal_mps2_systick_ticks();
    const uint32_t e1 = hal_mps2_systick_ticks();
    const uint32_t t0 = hal_mps2_systick_ticks();
    spin(LOOP_ITERATIONS);
    const uint32_t t1 = hal_mps2_systick_ticks();
    const uint32_t ticks = (t1 - t0) - (e1 - e0);
    const uint32_t instructions = 2u * LOOP_ITERATIONS;

    /* factor in thousandths, rounded: instructions * 1000 / ticks (64-bit product) */
    const uint32_t milli = ticks == 0u ? 0u
                                       : (uint32_t)(((uint64_t)instructions * 1000u + ticks / 2u) / ticks);
    char line[128];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "SysTick ticks for ");
    fmt_u32(&f, instructions);
    fmt_str(&f, " instructions: ");
    fmt_u32(&f, ticks);
    hal_log(line);

    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "instructions per SysTick tick: ");
    fmt_u32(&f, milli / 1000u);
    fmt_char(&f, '.');
    fmt_u32_width(&f, milli % 1000u, 3);
    hal_log(line);

    /* +-1 tick of reading resolution on 50000 ticks is +-0.0008 in the factor. */
    const uint32_t expected = HAL_MPS2_INSTRUCTIONS_PER_TICK * 1000u;
    return (milli + 1u >= expected && milli <= expected + 1u) ? 0 : 1;
}
