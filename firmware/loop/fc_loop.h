/*
 * The flight-control loop: one source, built into the host stub (sim_host, hal/host) and
 * into the Cortex-M images (hal/mps2). It depends on dpc.h and hal.h only.
 *
 * Each tick k:  x(k) <- hal_read_state;  x_ref = x_d(k + lead) from the reference;  dpc_step
 *               (dpc_step_dropout if hal_state_missing);  hal_write_actuators(u(k));  record;
 *               hal_wait_tick.
 * fc_loop_run runs that as fast as it can; a timer-driven loop runs the same period in two
 * halves, fc_period_control up to the output and fc_period_record after it.
 */
#ifndef FC_LOOP_H
#define FC_LOOP_H

#include <stdint.h>

#include "dpc/dpc.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FC_NO_FAULT_INJECTION UINT32_MAX
#define FC_EXIT_REJECTED 5 /**< exit status of a scenario in which dpc_step rejected a step */

/** The flight's reference: writes x_d(k) [rad, rad/s] for sample k. On an aircraft this is
 *  the guidance or the pilot's command; in the simulated flights, the study's reference. */
typedef void (*fc_reference_fn)(void *context, uint32_t k, float x_d[6]);

typedef struct {
    uint32_t steps;          /**< ticks to run */
    fc_reference_fn reference; /**< x_d(k), see fc_reference_fn */
    void *reference_context; /**< passed to reference */
    uint16_t lead_steps;     /**< [samples] x_ref = x_d(k + lead): dpc_reference_lead() of the controller */
    int log_rows;            /**< nonzero: one line per tick with x(k) and u(k) as exact float bits */
    uint32_t inject_nan_at;  /**< fault drill: x(k) is replaced by NaN at this tick */
} fc_loop_options_t;

typedef struct {
    uint32_t steps;               /**< ticks run */
    uint32_t rejected;            /**< dpc_step calls that did not return DPC_OK */
    dpc_status_t first_rejection; /**< status of the first rejected step (DPC_OK if none) */
    uint32_t first_rejected_at;   /**< its tick */
    uint32_t bridged;             /**< periods with x(k) flagged missing, run by dpc_step_dropout */
    uint32_t step_cost_min;       /**< dpc_step cost, in hal_cycle_unit() */
    uint32_t step_cost_max;
    uint64_t step_cost_sum;
    uint32_t checksum;            /**< FNV-1a over the bits of every x(k) and u(k) */
    float x_final[6];             /**< x at the last tick */
} fc_loop_stats_t;

/** One period up to its output. */
typedef struct {
    uint32_t k;          /**< sample index */
    float x[6];          /**< x(k) as read (NaN-injected if so configured); unused if bridged */
    float u[3];          /**< u(k) as written */
    int bridged;         /**< nonzero: x(k) was flagged missing and dpc_step_dropout ran */
    dpc_status_t status; /**< of the step */
    uint32_t cost;       /**< the step's cost, in hal_cycle_unit() */
} fc_period_t;

/** Zeroes the statistics before a run. */
void fc_loop_stats_init(fc_loop_stats_t *stats);

/** The period's time-critical half: reads x(k), evaluates the reference, steps the
 *  controller (dpc_step, or dpc_step_dropout when hal_state_missing()), writes u(k). */
void fc_period_control(dpc_t *controller, const fc_loop_options_t *options, fc_period_t *period);

/** The period's other half, after the output: on a rejection logs it and resets the
 *  controller; updates the statistics and checksum; logs the row if asked. */
void fc_period_record(dpc_t *controller, const fc_loop_options_t *options, const fc_period_t *period,
                      fc_loop_stats_t *stats);

/** Runs the loop on an initialized controller. A rejected step is logged, its safe command
 *  applied (dpc_step wrote it), and the controller reset before the next tick, as dpc.h
 *  recommends. Row lines: "row <k> <x0..x5> <u0..u2>" with 8-hex-digit float bits. */
void fc_loop_run(dpc_t *controller, const fc_loop_options_t *options, fc_loop_stats_t *stats);

/** Logs the summary lines: steps, rejections, final state (hex), checksum, step cost. */
void fc_loop_report(const fc_loop_stats_t *stats);

#ifdef __cplusplus
}
#endif

#endif /* FC_LOOP_H */
