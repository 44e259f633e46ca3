/*
 * The deadline monitor of a timer-driven control loop. C99, no board dependency: it is fed
 * times, it does not read a clock.
 *
 * Each period k has a tick (the timer interrupt that starts it), a start (the first
 * instruction of the period's code), an output (u(k) written) and an end (the period's
 * bookkeeping done). Its deadline is the next tick, one period after its own:
 *   latency  = start - tick      the start jitter;
 *   busy     = output - start    the controller's own time, the figure to budget;
 *   response = output - tick     against the deadline: > period is an overrun.
 * A tick that comes while the previous period still runs starts a late period; two ticks
 * inside one overrun (a timer interrupt pends once) leave a missed tick. All three are
 * counted, none is skipped silently. What the loop does with an overrun is the caller's
 * policy (the timed images write the late command: see firmware/timed/fc_timed.h).
 */
#ifndef FC_DEADLINE_H
#define FC_DEADLINE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    uint32_t period;             /**< [counter units] tick spacing: each period's budget */
    uint64_t now;                /**< [counter units] the counter extended to 64 bits */
    uint32_t last_raw;           /**< the counter's last 32-bit reading */
    uint64_t last_tick;          /**< tick of the previous period */
    uint64_t last_end;           /**< end of the previous period */
    uint32_t periods;            /**< periods recorded */
    uint32_t overruns;           /**< periods whose output came after their deadline */
    uint32_t consecutive_overruns;     /**< overruns in a row up to the last period */
    uint32_t consecutive_overruns_max; /**< the longest such run */
    uint32_t late_starts;        /**< periods whose tick came before the previous period ended */
    uint32_t missed_ticks;       /**< ticks that started no period */
    uint32_t first_overrun_k;    /**< sample index of the first overrun (valid if overruns > 0) */
    uint32_t first_overrun_response; /**< its response time */
    uint32_t latency_min, latency_max;
    uint64_t latency_sum;
    uint32_t busy_min, busy_max;
    uint64_t busy_sum;
    uint32_t response_max;       /**< the worst case against the deadline */
    uint32_t spacing_min, spacing_max; /**< between consecutive ticks that started a period */
} fc_deadline_t;

/** Starts a monitor for ticks `period` counter units apart; `counter_now` is a first
 *  reading of the free-running 32-bit counter. */
void fc_deadline_init(fc_deadline_t *m, uint32_t period, uint32_t counter_now);

/** A reading of the 32-bit counter as 64-bit time. Readings must come in time order and
 *  less than 2^32 units apart (every period reads it). */
uint64_t fc_deadline_time(fc_deadline_t *m, uint32_t counter_raw);

/** Records period k (times from fc_deadline_time; latency = start - tick, as the timer
 *  reports it). Returns nonzero iff the period overran its deadline. */
int fc_deadline_record(fc_deadline_t *m, uint32_t k, uint64_t start, uint32_t latency, uint64_t output,
                       uint64_t end);

/** Logs the figures: periods, overruns, late starts, missed ticks; busy (controller) and
 *  latency (jitter) min/max/mean; the worst response; the CPU share of the period, mean and
 *  worst, for a core at `clock_mhz` that runs `period` counter units in one period. */
void fc_deadline_report(const fc_deadline_t *m, const char *unit, uint32_t clock_mhz);

#ifdef __cplusplus
}
#endif

#endif /* FC_DEADLINE_H */
