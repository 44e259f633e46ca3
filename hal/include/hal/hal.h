/*
 * The boundary the flight-control loop sees, and nothing else. C99.
 *
 * Two boards implement the console, clock and exit half in this repository:
 *   hal/host  the host stub (stdout, the monotonic clock);
 *   hal/mps2  the QEMU Cortex-M boards (mps2-an500 = M7, mps2-an386 = M4), raw semihosting.
 * Behind both, hal/sim provides the airframe half (state, actuators, tick) as a simulated
 * airframe: the plant of a study (sim_host/sim), set up by hal_sim_airframe_init() in
 * hal/sim/include/hal_sim/airframe.hpp. The simulator's settings live there, not here: a
 * real board has none of them. On a real flight controller these calls map to the state
 * estimator, the servo/ESC outputs, the control-loop timer and the cycle counter.
 *
 * The input delay lives behind hal_write_actuators() (in the plant), so the loop cannot
 * see its own delayed input.
 */
#ifndef HAL_HAL_H
#define HAL_HAL_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** x(k): [phi theta psi] in rad, [p q r] in rad/s. */
void hal_read_state(float x[6]);

/** Nonzero if the state estimator has no fresh x(k) this period (a dropped sensor sample):
 *  the loop then bridges the period with dpc_step_dropout instead of dpc_step. */
int hal_state_missing(void);

/** u(k): lateral cyclic [rad], longitudinal cyclic [rad], tail-rotor thrust [N]. Latched
 *  until the next tick; it reaches the rotor h samples later. */
void hal_write_actuators(const float u[3]);

/** Blocks until the next sample period starts (a simulated airframe advances to k+1). */
void hal_wait_tick(void);

/** The sample index k of the airframe (0 when it was set up). */
uint32_t hal_sample_index(void);

/** Free-running counter for timing code: CPU cycles (DWT CYCCNT) on silicon; on QEMU with
 *  -icount shift=0, instructions at a resolution of 40 (SysTick at 25 MHz); on the host,
 *  nanoseconds. Wraps modulo 2^32: take differences. */
uint32_t hal_cycle_counter(void);

/** Units of hal_cycle_counter(), e.g. "instructions", "cycles", "ns". */
const char *hal_cycle_unit(void);

/** Writes one line of text (no newline needed). Never allocates. */
void hal_log(const char *line);

/** Ends the program with an exit status (semihosting exit on QEMU). */
void hal_exit(int status);

#ifdef __cplusplus
}
#endif

#endif /* HAL_HAL_H */
