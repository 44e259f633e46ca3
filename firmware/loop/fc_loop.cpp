// The flight-control loop (see fc_loop.h).
#include "fc_loop.h"

#include <cmath>
#include <cstring>

#include "fc_log.h"
#include "hal/fmt.h"
#include "hal/hal.h"

namespace {

uint32_t float_bits(float v) {
    uint32_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

/// FNV-1a, 32 bit, over the bytes of a float's bit pattern.
uint32_t fnv1a(uint32_t hash, float v) {
    const uint32_t b = float_bits(v);
    for (int shift = 0; shift < 32; shift += 8) {
        hash ^= (b >> shift) & 0xFFu;
        hash *= 16777619u;
    }
    return hash;
}

void log_row(uint32_t k, const float x[6], const float u[3]) {
    char line[128];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "row ");
    fmt_u32(&f, k);
    for (int i = 0; i < 6; ++i) {
        fmt_char(&f, ' ');
        fmt_f32_bits(&f, x[i]);
    }
    for (int i = 0; i < 3; ++i) {
        fmt_char(&f, ' ');
        fmt_f32_bits(&f, u[i]);
    }
    hal_log(line);
}

void log_rejection(uint32_t k, dpc_status_t s) {
    char line[160];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "rejected k=");
    fmt_u32(&f, k);
    fmt_str(&f, " status=");
    fmt_i32(&f, s);
    fmt_str(&f, " (");
    fmt_str(&f, dpc_status_str(s));
    fmt_str(&f, ")");
    hal_log(line);
}

}  // namespace

extern "C" void fc_loop_stats_init(fc_loop_stats_t *stats) {
    *stats = fc_loop_stats_t{};
    stats->first_rejection = DPC_OK;
    stats->step_cost_min = UINT32_MAX;
    stats->checksum = 2166136261u;
}

extern "C" void fc_period_control(dpc_t *controller, const fc_loop_options_t *options, fc_period_t *period) {
    hal_read_state(period->x);
    period->k = hal_sample_index();
    period->bridged = hal_state_missing();
    if (period->k == options->inject_nan_at) period->x[1] = NAN;
    float x_ref[6];
    options->reference(options->reference_context, period->k + options->lead_steps, x_ref);

    const uint32_t t0 = hal_cycle_counter();
    period->status = period->bridged != 0 ? dpc_step_dropout(controller, x_ref, nullptr, period->u)
                                          : dpc_step(controller, period->x, x_ref, nullptr, period->u);
    period->cost = hal_cycle_counter() - t0;

    hal_write_actuators(period->u);  // on a rejection u is the safe command
}

extern "C" void fc_period_record(dpc_t *controller, const fc_loop_options_t *options, const fc_period_t *period,
                                 fc_loop_stats_t *stats) {
    const uint32_t k = period->k;
    const float *x = period->x;
    const float *u = period->u;
    const uint32_t cost = period->cost;
    if (period->status != DPC_OK) {
        if (stats->rejected++ == 0) {
            stats->first_rejection = period->status;
            stats->first_rejected_at = k;
        }
        log_rejection(k, period->status);
        dpc_reset(controller);  // its input history no longer matches the rotor
    }
    if (period->bridged != 0) ++stats->bridged;
    stats->step_cost_min = cost < stats->step_cost_min ? cost : stats->step_cost_min;
    stats->step_cost_max = cost > stats->step_cost_max ? cost : stats->step_cost_max;
    stats->step_cost_sum += cost;
    for (int i = 0; i < 6; ++i) stats->checksum = fnv1a(stats->checksum, x[i]);
    for (int i = 0; i < 3; ++i) stats->checksum = fnv1a(stats->checksum, u[i]);
    if (options->log_rows != 0) log_row(k, x, u);
    for (int i = 0; i < 6; ++i) stats->x_final[i] = x[i];
    ++stats->steps;
}

extern "C" void fc_loop_run(dpc_t *controller, const fc_loop_options_t *options, fc_loop_stats_t *stats) {
    fc_loop_stats_init(stats);
    for (uint32_t tick = 0; tick < options->steps; ++tick) {
        fc_period_t period;
        fc_period_control(controller, options, &period);
        fc_period_record(controller, options, &period, stats);
        hal_wait_tick();
    }
}

extern "C" void fc_loop_report(const fc_loop_stats_t *stats) {
    char line[160];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "steps ");
    fmt_u32(&f, stats->steps);
    fmt_str(&f, " rejected ");
    fmt_u32(&f, stats->rejected);
    if (stats->rejected != 0) {
        fmt_str(&f, " first_status ");
        fmt_i32(&f, stats->first_rejection);
        fmt_str(&f, " at ");
        fmt_u32(&f, stats->first_rejected_at);
    }
    if (stats->bridged != 0) {
        fmt_str(&f, " bridged ");
        fmt_u32(&f, stats->bridged);
    }
    hal_log(line);

    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "final_x");
    for (int i = 0; i < 6; ++i) {
        fmt_char(&f, ' ');
        fmt_f32_bits(&f, stats->x_final[i]);
    }
    fmt_str(&f, " checksum ");
    fmt_hex32(&f, stats->checksum);
    hal_log(line);

    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "final_x_decimal");
    for (int i = 0; i < 6; ++i) {
        fmt_char(&f, ' ');
        fmt_f32(&f, stats->x_final[i]);
    }
    hal_log(line);

    fc_log_min_max_mean("dpc_step cost", hal_cycle_unit(), stats->step_cost_min, stats->step_cost_max,
                        stats->step_cost_sum, stats->steps);
}
