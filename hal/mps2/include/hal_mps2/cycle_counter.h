/*
 * The timing counter behind hal_cycle_counter() on the mps2 boards. C99.
 *
 * Default: SysTick on the processor clock, extended to 32 bits by counting its wraps in
 * SysTick_Handler. On QEMU's mps2 boards SysTick runs at 25 MHz and -icount shift=0 makes
 * one instruction take 1 ns, so one tick is HAL_MPS2_INSTRUCTIONS_PER_TICK instructions
 * (verified by the systick_calibration image); hal_cycle_counter() returns instructions.
 *
 * -DHAL_MPS2_USE_DWT (CMake option HAL_MPS2_USE_DWT): DWT CYCCNT instead, processor
 * cycles on real silicon. QEMU does not model the DWT, so there it reads 0.
 */
#ifndef HAL_MPS2_CYCLE_COUNTER_H
#define HAL_MPS2_CYCLE_COUNTER_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** 1 ns per instruction (-icount shift=0) divided by 40 ns per SysTick tick (25 MHz). */
#define HAL_MPS2_INSTRUCTIONS_PER_TICK 40u

/** Starts the counter. The reset handler calls it before main(). */
void hal_mps2_cycle_counter_start(void);

#if !defined(HAL_MPS2_USE_DWT)
/** Raw SysTick ticks since start, modulo 2^32 (SysTick build only). */
uint32_t hal_mps2_systick_ticks(void);

/** Counts the 2^24-tick wraps; the vector table points here. */
void SysTick_Handler(void);
#endif

#ifdef __cplusplus
}
#endif

#endif /* HAL_MPS2_CYCLE_COUNTER_H */
