/*
 * TIMER0 of QEMU's mps2 boards: an ARM CMSDK APB timer at 0x40000000, external interrupt 8,
 * clocked like SysTick at 25 MHz, so one of its ticks is HAL_MPS2_INSTRUCTIONS_PER_TICK
 * instructions under -icount shift=0. A 32-bit down counter that raises its interrupt when
 * it reaches 0 and reloads: a periodic tick for a control loop. C99.
 */
#ifndef HAL_MPS2_CMSDK_TIMER_H
#define HAL_MPS2_CMSDK_TIMER_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Starts TIMER0 with one interrupt every `period_ticks` timer ticks and enables its
 *  interrupt in the NVIC; the vector table points it at CMSDK_TIMER0_Handler. */
void hal_mps2_timer0_start(uint32_t period_ticks);

/** Stops TIMER0 and disables its interrupt. */
void hal_mps2_timer0_stop(void);

/** Timer ticks since the last interrupt (the last time the counter reached 0), modulo the
 *  period: read it first thing in the handler for the start latency. */
uint32_t hal_mps2_timer0_ticks_since_tick(void);

/** Acknowledges the interrupt (the handler calls it, or it fires again at once). */
void hal_mps2_timer0_clear(void);

/** The handler the vector table names for external interrupt 8 (weak default: the fault
 *  report, as for every interrupt nobody handles). */
void CMSDK_TIMER0_Handler(void);

#ifdef __cplusplus
}
#endif

#endif /* HAL_MPS2_CMSDK_TIMER_H */
