/*
 * The boundary the flight-control loop sees, and nothing else. C99.
 *
 * Two implementations exist in this repository, both "simulated airframes":
 *   hal/host  the host stub: the plant of sim_host/ runs behind the HAL on a PC;
 *   hal/mps2  the QEMU Cortex-M board (mps2-an500 = M7, mps2-an386 = M4): the same plant
 *             sources run on the emulated MCU, output goes through raw semihosting.
 * On a real flight controller these calls map to the state estimator, the servo/ESC
 * outputs, the control-loop timer and the cycle counter.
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

/** Which simulated plant stands behind the HAL (ignored by real-hardware HALs). */
typedef enum {
    HAL_PLANT_DISCRETE = 0,   /**< x(k+1) = A x(k) + B [u(k-h) + M_d + d(k)] (MODEL.md section 2) */
    HAL_PLANT_CONTINUOUS = 1  /**< eq. (1) by RK4 at T/10, ZOH input, exact delay */
} hal_plant_kind_t;

typedef struct {
    hal_plant_kind_t plant;
    float sample_period_s;  /**< [s] T */
    uint16_t delay_steps;   /**< [samples] input delay of the airframe */
    float mass_kg;          /**< [kg] airframe mass */
    float counter_torque_N_m; /**< [N m] main-rotor counter torque C_mr */
    float disturbance_amplitude; /**< [input units] of d(k) = a sin(0.001 pi k) [1 1 1] */
} hal_airframe_t;

/** Sets up the (simulated) airframe at sample 0, state x(0) = 0. Returns 0, or -1 if the
 *  configuration is invalid. */
int hal_init(const hal_airframe_t *airframe);

/** x(k): [phi theta psi] in rad, [p q r] in rad/s. */
void hal_read_state(float x[6]);

/** u(k): lateral cyclic [rad], longitudinal cyclic [rad], tail-rotor thrust [N]. Latched
 *  until the next tick; it reaches the rotor h samples later. */
void hal_write_actuators(const float u[3]);

/** Blocks until the next sample period starts (a simulated airframe advances to k+1). */
void hal_wait_tick(void);

/** The sample index k of the airframe (0 at hal_init). */
uint32_t hal_sample_index(void);

/** The disturbance d(k) acting now [input units] (simulation ground truth, zeros on hardware). */
void hal_true_disturbance(float d[3]);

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
