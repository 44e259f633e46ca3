/*
 * The timer-driven flight-control loop on the mps2 boards: TIMER0's interrupt starts each
 * control period, the period runs in its handler, and the core sleeps (WFI) in thread mode
 * until the next tick.
 *
 * A period, in the handler: read the tick-to-start latency from the timer and the start
 * time; fc_period_control (read x(k), dpc_step or dpc_step_dropout, write u(k)); the
 * output time; fc_period_record; advance the simulated airframe by one sample (its cost
 * falls after the output, outside the controller's measured time); the end time. The
 * deadline monitor (fc_deadline.h) records the four times.
 *
 * Time base. Under QEMU's -icount shift=0 one instruction is 1 ns of virtual time. The
 * period is programmed as clock_mhz * 10^4 instructions: 10 ms (100 Hz) of a core at
 * clock_mhz that retires one instruction per cycle. Virtual time therefore runs
 * clock_mhz / 1000 times the stated core's time; every figure is in instructions.
 *
 * The reaction to an overrun (a period whose output comes after the next tick): the late
 * command stands. It was computed from this period's x(k) and is the command the
 * controller's input history records; the safe command instead would be a step in the
 * actuators and would need dpc_reset, losing the delay compensation's history. The
 * overrun is counted with its sample index, the next period starts late (its tick pended
 * during the overrun; counted as a late start), a tick lost inside a longer overrun is
 * counted as missed, and the image ends with FC_EXIT_OVERRUN instead of 0. Escalation on
 * repeated overruns (consecutive_max) is the integrator's policy.
 */
#ifndef FC_TIMED_H
#define FC_TIMED_H

#include <stdint.h>

#include "fc_deadline.h"
#include "fc_loop.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FC_EXIT_OVERRUN 6 /**< exit status of a run with overruns and no rejected step */

typedef struct {
    uint32_t clock_mhz;          /**< the stated core clock: the period is clock_mhz * 10^4 instructions */
    uint32_t burn_at;            /**< fault drill: the period of this sample index runs long (FC_NO_FAULT_INJECTION: none) */
    uint32_t burn_instructions;  /**< how much longer, before its step */
} fc_timed_options_t;

/** Runs options->steps periods from TIMER0 and returns when the last one has ended. */
void fc_timed_run(dpc_t *controller, const fc_loop_options_t *options, const fc_timed_options_t *timed,
                  fc_loop_stats_t *stats, fc_deadline_t *monitor);

#ifdef __cplusplus
}
#endif

#endif /* FC_TIMED_H */
