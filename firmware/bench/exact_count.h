/*
 * Exact instruction counts of a call on QEMU's mps2 boards under -icount shift=0, from a
 * SysTick that only resolves 40 instructions (25 MHz at one instruction per ns).
 *
 * The call is repeated 40 times from the same restored state. Before each repetition a
 * write to SYST_CVR restarts the tick grid, and a delay of 3 j + 4 instructions
 * (j = 0..39) shifts the start of the measured window to a different residue modulo 40
 * every time (gcd(3, 40) = 1). Over a full set of residues the tick counts sum to the
 * exact instruction count I (Hermite: sum_{r<40} floor((r + I) / 40) = I). The harness's
 * own cost (an empty call of the same shape) is measured the same way and subtracted.
 *
 * Bench images only: it takes SysTick over (hal_cycle_counter() is invalid afterwards).
 */
#ifndef FIRMWARE_BENCH_EXACT_COUNT_H
#define FIRMWARE_BENCH_EXACT_COUNT_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef void (*bench_call_t)(void *context);

/** Takes SysTick over for counting (no exception, nothing pending). Call once first. */
void bench_exact_count_begin(void);

/** Instructions from the first to the last counter read around call(context), with
 *  restore(context) run (unmeasured) before each of the 40 repetitions. */
uint32_t bench_exact_window(bench_call_t call, bench_call_t restore, void *context);

/** bench_exact_window(call) minus the window of an empty call: the instructions the
 *  call itself executes, from its first instruction to its return. */
uint32_t bench_exact_instructions(bench_call_t call, bench_call_t restore, void *context);

/** Self-check of the method: the counts of calls that execute exactly 0, 1, 7, 39, 40,
 *  41 and 1000 NOPs must differ by exactly those numbers. Returns 1 if they do. */
int bench_exact_count_self_check(void);

#ifdef __cplusplus
}
#endif

#endif
