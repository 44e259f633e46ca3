// The target benchmark image: exact instructions per dpc_step on the emulated Cortex-M
// (see exact_count.h), for every mode over the paper scenario, against the naive and the
// dynamic-Eigen baselines, across delays and predictor orders, plus the stack of a step
// and sizeof(dpc_t) against capacity. Prints one parseable line per figure; the host
// script sim_host/bench/run_bench.sh collects them. Figures, not a test.
//
// Build-time settings: BENCH_STEPS (scenario samples per mode), BENCH_BASELINE_STEPS,
// BENCH_OPT (the optimisation level's name, for the output).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "baselines.hpp"
#include "board/board.h"
#include "copy_words.h"
#include "sim/plant/discrete_plant.hpp"
#include "dpc/controller.hpp"
#include "dpc/dpc.h"
#include "dpc/mode.hpp"
#include "exact_count.h"
#include "hal/fmt.h"
#include "hal/hal.h"
#include "hal_sim/airframe.hpp"
#include "sim/paper_study.hpp"
#include "sim/study_controller.hpp"

#ifndef BENCH_STEPS
#define BENCH_STEPS 10000
#endif
#ifndef BENCH_BASELINE_STEPS
#define BENCH_BASELINE_STEPS 300
#endif
#ifndef BENCH_OPT
#define BENCH_OPT "?"
#endif

namespace {

using Vec6 = Eigen::Matrix<float, 6, 1>;
using Vec3 = Eigen::Matrix<float, 3, 1>;

struct Line {
    char buf[200] = {};
    fmt_t f{};
    Line() { fmt_init(&f, buf, sizeof buf); }
    Line &s(const char *t) {
        fmt_str(&f, t);
        return *this;
    }
    Line &u(uint32_t v) {
        fmt_char(&f, ' ');
        fmt_u32(&f, v);
        return *this;
    }
    Line &kv(const char *key, uint32_t v) {
        fmt_char(&f, ' ');
        fmt_str(&f, key);
        return u(v);
    }
    Line &kf(const char *key, float v) {
        fmt_char(&f, ' ');
        fmt_str(&f, key);
        fmt_char(&f, ' ');
        fmt_f32(&f, v);
        return *this;
    }
    void log() { hal_log(buf); }
};

/// min, median, max, mean of counts[0..n) (sorts in place; no heap).
void log_stats(Line &line, uint32_t *counts, uint32_t n) {
    if (n == 0) {
        line.s(" min 0 median 0 max 0 mean 0").log();
        return;
    }
    std::sort(counts, counts + n);
    uint64_t sum = 0;
    for (uint32_t i = 0; i < n; ++i) sum += counts[i];
    line.kv("min", counts[0]).kv("median", counts[n / 2]).kv("max", counts[n - 1]);
    line.kf("mean", static_cast<float>(static_cast<double>(sum) / n)).log();
}

uint32_t g_counts[BENCH_STEPS > BENCH_BASELINE_STEPS ? BENCH_STEPS : BENCH_BASELINE_STEPS];

// ----- dpc_step through the C API -------------------------------------------------------
struct StepCall {
    dpc_t *live;
    const dpc_t *saved;
    const float *x, *x_ref;
    float *u;
    dpc_status_t status;
};
void call_step(void *c) {
    StepCall *s = static_cast<StepCall *>(c);
    s->status = dpc_step(s->live, s->x, s->x_ref, nullptr, s->u);
}
void restore_step(void *c) {
    StepCall *s = static_cast<StepCall *>(c);
    bench_copy_words(s->live, s->saved, sizeof(dpc_t));
}
void nothing(void * /*call: none*/) {}

dpc_t g_live, g_saved;

/// The paper study: the airframe's plant, the reference and (with its mode) the controller.
/// Built before main, so that no frame of the benchmark holds it.
const dpc::sim::Study<float> g_study = dpc::sim::paper_study<float>();

void read_inputs(uint32_t k, uint16_t lead, float x[6], float x_ref[6]) {
    hal_read_state(x);
    const Vec6 xd = dpc::sim::Reference<float>(g_study.reference, g_study.sample_period_s)
                        .at_sample(static_cast<long>(k) + lead);
    for (int i = 0; i < 6; ++i) x_ref[i] = xd(i);
}

bool start_airframe() { return hal_sim_airframe_init(g_study) == 0; }

/// The study's controller configuration (the paper's: it cannot fail).
void study_config(dpc_config_t &cfg) {
    if (!dpc::ok(dpc::sim::study_controller_config(g_study, cfg))) hal_exit(1);
}

uint16_t lead_of(const dpc_config_t &cfg) {
    uint16_t lead = 0;
    if (dpc_reference_lead(cfg.mode, cfg.delay_steps, &lead) != DPC_OK) hal_exit(1);
    return lead;
}

/// Every step of the paper scenario in `mode`, each counted exactly.
void bench_mode(dpc_mode_t mode) {
    dpc_config_t cfg;
    study_config(cfg);
    cfg.mode = mode;
    if (!start_airframe() || dpc_init(&g_live, &cfg) != DPC_OK) hal_exit(1);
    const uint16_t lead = lead_of(cfg);
    uint32_t accepted = 0, rejected = 0;
    for (uint32_t k = 0; k < BENCH_STEPS; ++k) {
        float x[6], x_ref[6], u[3];
        read_inputs(k, lead, x, x_ref);
        bench_copy_words(&g_saved, &g_live, sizeof(dpc_t));
        StepCall call{&g_live, &g_saved, x, x_ref, u, DPC_OK};
        const uint32_t n = bench_exact_instructions(call_step, restore_step, &call);
        if (call.status == DPC_OK)
            g_counts[accepted++] = n;
        else
            ++rejected;  // mode none overflows float; its early-out is not a step's cost
        if (call.status != DPC_OK) dpc_reset(&g_live);
        hal_write_actuators(u);
        hal_wait_tick();
    }
    Line line;
    line.s("mode ").s(dpc_mode_str(mode)).kv("steps", BENCH_STEPS).kv("accepted", accepted).kv("rejected", rejected);
    log_stats(line, g_counts, accepted);
}

/// Deepest stack of one dpc_step beyond an empty call of the same shape (stack painting).
void bench_stack() {
    dpc_config_t cfg;
    study_config(cfg);
    if (!start_airframe() || dpc_init(&g_live, &cfg) != DPC_OK) hal_exit(1);
    float x[6], x_ref[6], u[3];
    read_inputs(0, lead_of(cfg), x, x_ref);
    StepCall call{&g_live, &g_saved, x, x_ref, u, DPC_OK};
    bench_call_t volatile empty = nothing, step = call_step;
    board_stack_paint();
    empty(&call);
    const uint32_t base = board_stack_high_water_bytes();
    board_stack_paint();
    step(&call);
    const uint32_t with_step = board_stack_high_water_bytes();
    Line().s("stack dpc_step").kv("bytes", with_step - base).kv("painted_total", with_step).log();
}

// ----- the baselines (proposed, h = 30) -------------------------------------------------
template <typename Impl>
struct BaselineCall {
    // cppcheck-suppress unusedStructMember ; read by call_baseline and restore_baseline, templates cppcheck does not instantiate
    Impl *live;
    // cppcheck-suppress unusedStructMember ; as live
    const Impl *saved;
    Vec6 x, x_ref;
    Vec3 u;
};

template <typename Impl>
void call_baseline(void *c) {
    auto *s = static_cast<BaselineCall<Impl> *>(c);
    const auto u = s->live->step(s->x, s->x_ref);
    for (int i = 0; i < 3; ++i) s->u(i) = static_cast<float>(u(i));
}

template <typename Impl>
void restore_baseline(void *c) {
    auto *s = static_cast<BaselineCall<Impl> *>(c);
    *s->live = *s->saved;  // dynamic Eigen: a deep copy through the heap (not measured)
}

template <typename Impl>
void bench_baseline(const char *name, Impl &live, Impl &saved) {
    dpc_config_t cfg;
    study_config(cfg);
    if (!start_airframe()) hal_exit(1);
    live.init(dpc::bench::paper_params<float>());
    for (uint32_t k = 0; k < BENCH_BASELINE_STEPS; ++k) {
        float x[6], x_ref[6];
        read_inputs(k, lead_of(cfg), x, x_ref);
        saved = live;
        BaselineCall<Impl> call{&live, &saved, Eigen::Map<const Vec6>(x), Eigen::Map<const Vec6>(x_ref), Vec3::Zero()};
        g_counts[k] = bench_exact_instructions(call_baseline<Impl>, restore_baseline<Impl>, &call);
        hal_write_actuators(call.u.data());
        hal_wait_tick();
    }
    Line line;
    line.s("baseline ").s(name).kv("steps", BENCH_BASELINE_STEPS);
    log_stats(line, g_counts, BENCH_BASELINE_STEPS);
}

/// The C++ core as the baselines are called (same harness shape), for the ratios.
struct CoreR2 {
    dpc::Controller<float, 6, 3, 64, 2> ctl;
    void init(const dpc::ControllerParams<float, 6, 3> &p) { ctl.init(p); }
    Vec3 step(const Vec6 &x, const Vec6 &x_ref) {
        Vec3 u;
        ctl.step(x, x_ref, nullptr, u);
        return u;
    }
};
struct CApiCore {
    dpc_t ctl;
    void init(const dpc::ControllerParams<float, 6, 3> & /*params: the study's, through dpc_config_t*/) {
        dpc_config_t cfg;
        study_config(cfg);
        dpc_init(&ctl, &cfg);
    }
    Vec3 step(const Vec6 &x, const Vec6 &x_ref) {
        Vec3 u;
        dpc_step(&ctl, x.data(), x_ref.data(), nullptr, u.data());
        return u;
    }
};

CApiCore g_capi_live, g_capi_saved;
CoreR2 g_core_live, g_core_saved;
dpc::bench::NaiveStep<float> g_naive_live, g_naive_saved;
dpc::bench::DynamicStep<double> g_dyn_d_live, g_dyn_d_saved;
dpc::bench::DynamicStep<float> g_dyn_f_live, g_dyn_f_saved;

// ----- scaling in h and r ---------------------------------------------------------------
constexpr int kScaleCapacity = 1000;

template <typename Ctl>
struct ScaleCall {
    Ctl *live;
    const Ctl *saved;
    Vec6 x, x_ref;
    Vec3 u;
    dpc::Status status = dpc::Status::Ok;
};
template <typename Ctl>
void call_scale(void *c) {
    auto *s = static_cast<ScaleCall<Ctl> *>(c);
    s->status = s->live->step(s->x, s->x_ref, nullptr, s->u);
}
template <typename Ctl>
void restore_scale(void *c) {
    auto *s = static_cast<ScaleCall<Ctl> *>(c);
    bench_copy_words(s->live, s->saved, sizeof(Ctl));
}

/// Exact counts at k = 0, h - 1, h, 2h + 2 of a closed loop with delay h on the discrete
/// plant (the controller's own model), order R = MaxOrder (no padding), with the horizon
/// sum Horizon (the build's by default).
template <int R, template <typename, int, int, int> class Horizon = dpc::DelayPredictor>
void bench_scale_point(dpc_mode_t mode, int h) {
    using Ctl = dpc::Controller<float, 6, 3, kScaleCapacity, R, Horizon>;
    const char *horizon = Ctl::Horizon::has_state ? "constant-time" : "direct";
    static_assert(sizeof(Ctl) % 4 == 0, "bench_copy_words copies whole words");
    static Ctl live_storage, saved_storage;
    Ctl *live = &live_storage, *saved = &saved_storage;
    dpc::ControllerParams<float, 6, 3> p = dpc::bench::paper_params<float>();
    p.delay_steps = h;
    p.predictor_order = R;
    p.mode = static_cast<dpc::Mode>(static_cast<int>(mode));
    if (!dpc::ok(live->init(p))) {
        Line().s("scale ").s(dpc_mode_str(mode)).kv("r", R).kv("h", static_cast<uint32_t>(h)).s(" horizon ").s(horizon)
            .s(" invalid").log();
        return;
    }
    static dpc::sim::DiscretePlant<float, kScaleCapacity> plant;  // its input history is too large for the stack
    plant.configure(p.A, p.B, p.trim_input, h, Vec6::Zero());
    const dpc::sim::Reference<float> reference(g_study.reference, g_study.sample_period_s);
    const dpc::sim::Disturbance<float> disturbance(g_study.disturbance, g_study.sample_period_s);
    const long last = 2L * h + 2;
    uint32_t lo = UINT32_MAX, hi = 0, measured = 0;
    bool all_ok = true;
    for (long k = 0; k <= last; ++k) {
        ScaleCall<Ctl> call{live, saved, plant.state(), reference.at_sample(k + dpc::reference_lead(p.mode, h)),
                            Vec3::Zero(), dpc::Status::Ok};
        if (k == 0 || k == h - 1 || k == h || k == last) {
            bench_copy_words(saved, live, sizeof(Ctl));
            const uint32_t n = bench_exact_instructions(call_scale<Ctl>, restore_scale<Ctl>, &call);
            lo = n < lo ? n : lo;
            hi = n > hi ? n : hi;
            ++measured;
        } else {
            call_scale<Ctl>(&call);
        }
        all_ok &= call.status == dpc::Status::Ok;
        plant.advance(call.u, disturbance);
    }
    Line()
        .s("scale ")
        .s(dpc_mode_str(mode))
        .kv("r", R)
        .kv("h", static_cast<uint32_t>(h))
        .s(" horizon ")
        .s(horizon)
        .kv("min", lo)
        .kv("max", hi)
        .kv("points", measured)
        .s(all_ok ? " ok" : " rejected")
        .log();
}

void bench_scaling() {
    const int delays[] = {1, 2, 5, 10, 30, 60, 120, 250, 300, 1000};
    for (int h : delays) {
        bench_scale_point<0>(DPC_MODE_PROPOSED, h);
        bench_scale_point<1>(DPC_MODE_PROPOSED, h);
        bench_scale_point<2>(DPC_MODE_PROPOSED, h);
        bench_scale_point<4>(DPC_MODE_PROPOSED, h);
        bench_scale_point<0>(DPC_MODE_CLASSIC, h);
        // Both horizon forms side by side in one image, whatever the build's default; the
        // classic mode has no predictor, so h = 1 and 2 are valid for it.
        bench_scale_point<2, dpc::ConstantTimeHorizon>(DPC_MODE_PROPOSED, h);
        bench_scale_point<2, dpc::DirectHorizon>(DPC_MODE_PROPOSED, h);
        bench_scale_point<0, dpc::ConstantTimeHorizon>(DPC_MODE_CLASSIC, h);
        bench_scale_point<0, dpc::DirectHorizon>(DPC_MODE_CLASSIC, h);
    }
}

template <int C>
void log_sizeof() {
    Line().s("sizeof capacity").kv("", C).kv("order4_bytes", sizeof(dpc::Controller<float, 6, 3, C, 4>))
        .kv("order2_bytes", sizeof(dpc::Controller<float, 6, 3, C, 2>)).log();
}

}  // namespace

int main() {
    Line().s("bench board ").s(DPC_BOARD_NAME).s(" opt ").s(BENCH_OPT).kv("sizeof_dpc_t", sizeof(dpc_t)).log();
    bench_exact_count_begin();
    if (bench_exact_count_self_check() == 0) {
        hal_log("selfcheck FAILED: the exact counting method does not hold on this emulator");
        return 1;
    }
    hal_log("selfcheck ok");
    log_sizeof<8>();
    log_sizeof<16>();
    log_sizeof<32>();
    log_sizeof<64>();
    log_sizeof<128>();
    log_sizeof<250>();
    log_sizeof<300>();
    bench_stack();
    for (int m = 0; dpc::is_valid_mode(m); ++m) bench_mode(static_cast<dpc_mode_t>(m));
    bench_baseline("dpc-c-api", g_capi_live, g_capi_saved);
    bench_baseline("core-order2", g_core_live, g_core_saved);
    bench_baseline("naive", g_naive_live, g_naive_saved);
    bench_baseline("dynamic-double", g_dyn_d_live, g_dyn_d_saved);
    bench_baseline("dynamic-float", g_dyn_f_live, g_dyn_f_saved);
    bench_scaling();
    hal_log("bench done");
    return 0;
}
