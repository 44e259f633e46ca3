/*
 * Measures how many instructions one SysTick tick is under QEMU's -icount shift=0, the
 * factor hal_cycle_counter() multiplies by (HAL_MPS2_INSTRUCTIONS_PER_TICK). Runs a loop
 * of exactly known length (2 instructions per iteration) and divides by the ticks seen,
 * once within one SysTick period and once across a wrap of the 24-bit counter, and
 * checks that the 32-bit count steps forward through a wrap. Exit status 0 iff both
 * factors are 40 within the +-1 tick reading resolution and the count is monotonic.
 */
#include <stdint.h>

#include "hal/hal.h"
#include "hal_mps2/cortex_m.h"
#include "hal_mps2/cycle_counter.h"
#include "hal_mps2/spin.h"
#include "hal/fmt.h"

#define LOOP_ITERATIONS 2000000u
#define LONG_LOOP_ITERATIONS 400000000u

/* Ticks for hal_mps2_spin(iterations), less the cost of one reading. */
static uint32_t measure_ticks(uint32_t iterations)
{
    /* The same reading twice with nothing between: the overhead of one measurement. */
    const uint32_t e0 = hal_mps2_systick_ticks();
    const uint32_t e1 = hal_mps2_systick_ticks();
    const uint32_t t0 = hal_mps2_systick_ticks();
    hal_mps2_spin(iterations);
    const uint32_t t1 = hal_mps2_systick_ticks();
    return (t1 - t0) - (e1 - e0);
}

/* Prints the factor for one loop length; returns 1 iff it is 40 within +-0.001. */
static int check_factor(const char *label, uint32_t iterations)
{
    const uint32_t ticks = measure_ticks(iterations);
    const uint64_t instructions = 2u * (uint64_t)iterations;
    /* factor in thousandths, rounded */
    const uint32_t milli = ticks == 0u ? 0u : (uint32_t)((instructions * 1000u + ticks / 2u) / ticks);

    char line[128];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, label);
    fmt_str(&f, ": SysTick ticks for ");
    fmt_u32(&f, (uint32_t)(instructions / 1000u));
    fmt_str(&f, "k instructions: ");
    fmt_u32(&f, ticks);
    fmt_str(&f, "; instructions per SysTick tick: ");
    fmt_u32(&f, milli / 1000u);
    fmt_char(&f, '.');
    fmt_u32_width(&f, milli % 1000u, 3);
    hal_log(line);

    /* +-1 tick of reading resolution is at most +-0.0004 in the factor here. */
    const uint32_t expected = HAL_MPS2_INSTRUCTIONS_PER_TICK * 1000u;
    return milli + 1u >= expected && milli <= expected + 1u;
}

/* Reads the counter back to back from 2000 ticks before its first wrap (2^24 ticks
 * after start) to 2000 after: every step must be small and forward. This is where a
 * wrong wrap extension would jump by 2^24. Returns 1 iff it held. */
static int check_monotonic_across_wrap(void)
{
    const uint32_t wrap = CM_SYST_MAX_RELOAD + 1u;
    while (hal_mps2_systick_ticks() < wrap - 2000u) hal_mps2_spin(1000u);
    uint32_t previous = hal_mps2_systick_ticks();
    uint32_t reads = 0;
    uint32_t largest_step = 0;
    while (previous < wrap + 2000u) {
        const uint32_t now = hal_mps2_systick_ticks();
        const uint32_t step = now - previous; /* a backward step shows as huge */
        if (step > largest_step) largest_step = step;
        previous = now;
        ++reads;
    }

    char line[128];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "wrap: ");
    fmt_u32(&f, reads);
    fmt_str(&f, " back-to-back reads across tick 2^24, largest step ");
    fmt_u32(&f, largest_step);
    fmt_str(&f, " ticks");
    hal_log(line);
    return largest_step <= 2u;
}

int main(void)
{
    /* 4M instructions: 100000 ticks, well inside the first 2^24-tick SysTick period. */
    const int short_ok = check_factor("short", LOOP_ITERATIONS);
    const int wrap_ok = check_monotonic_across_wrap();
    /* 800M instructions: 20M ticks, across the second wrap, so the 32-bit extension in
     * SysTick_Handler is in the sum. */
    const int long_ok = check_factor("across a wrap", LONG_LOOP_ITERATIONS);
    return short_ok && wrap_ok && long_ok ? 0 : 1;
}
