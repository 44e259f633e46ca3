// The timer-driven loop (see fc_timed.h).
#include "fc_timed.h"

#include "hal/hal.h"
#include "hal_mps2/cmsdk_timer.h"
#include "hal_mps2/cycle_counter.h"
#include "hal_mps2/spin.h"
#include "hal_sim/airframe.hpp"

namespace {

/// What the handler needs; written by thread mode only while TIMER0 is stopped.
struct TimedRun {
    dpc_t *controller;
    const fc_loop_options_t *options;
    const fc_timed_options_t *timed;
    fc_loop_stats_t *stats;
    fc_deadline_t *monitor;
    volatile uint32_t periods_left;
};

TimedRun g_run;

constexpr uint32_t kPeriodsPerSecond = 100;
constexpr uint32_t kInstructionsPerMhzSecond = 1000000;  // -icount shift=0: 1 instruction per ns

}  // namespace

extern "C" void CMSDK_TIMER0_Handler(void) {
    if (g_run.periods_left == 0u) {  // a tick after the last period: see fc_timed_run
        hal_mps2_timer0_stop();
        return;
    }
    const uint32_t latency = hal_mps2_timer0_ticks_since_tick() * HAL_MPS2_INSTRUCTIONS_PER_TICK;
    const uint64_t start = fc_deadline_time(g_run.monitor, hal_cycle_counter());
    hal_mps2_timer0_clear();

    fc_period_t period;
    if (hal_sample_index() == g_run.timed->burn_at) hal_mps2_spin(g_run.timed->burn_instructions / 2u);
    fc_period_control(g_run.controller, g_run.options, &period);
    const uint64_t output = fc_deadline_time(g_run.monitor, hal_cycle_counter());

    fc_period_record(g_run.controller, g_run.options, &period, g_run.stats);
    hal_sim_airframe_advance();
    const uint64_t end = fc_deadline_time(g_run.monitor, hal_cycle_counter());
    (void)fc_deadline_record(g_run.monitor, period.k, start, latency, output, end);

    g_run.periods_left = g_run.periods_left - 1u;
}

extern "C" void fc_timed_run(dpc_t *controller, const fc_loop_options_t *options, const fc_timed_options_t *timed,
                             fc_loop_stats_t *stats, fc_deadline_t *monitor) {
    const uint32_t period_instructions = timed->clock_mhz * (kInstructionsPerMhzSecond / kPeriodsPerSecond);
    fc_loop_stats_init(stats);
    fc_deadline_init(monitor, period_instructions, hal_cycle_counter());
    g_run = TimedRun{controller, options, timed, stats, monitor, options->steps};
    if (options->steps == 0u) return;
    hal_mps2_timer0_start(period_instructions / HAL_MPS2_INSTRUCTIONS_PER_TICK);
    // The timer keeps running after the last period, so the WFI that follows a test just
    // before the last period's handler still wakes, at the next tick, which the handler
    // then ignores. (Masking interrupts around the test and the WFI, the textbook idiom,
    // does not wake under QEMU 7.2: it raises a masked pending interrupt to the core only
    // one tick later.)
    while (g_run.periods_left != 0u) __asm__ volatile("wfi" ::: "memory");
    hal_mps2_timer0_stop();
}
