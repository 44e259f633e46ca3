// dpc_bench: host-side performance figures of dpc_step (the suite's host half; see
// sim_host/bench/run_bench.sh). Benchmarks print figures; nothing here is a test.
//
//   dpc_bench timing [--steps N] [--passes P] [--batch B]
//       ns per step, p50 and p99 over batches, for every mode through the C API and for
//       the naive and dynamic-Eigen baselines (proposed, h = 30); one JSON object on stdout.
//   dpc_bench replay IMPL N
//       replays N steps of the recorded paper scenario through IMPL (dpc-<mode>, naive,
//       dynamic-double, dynamic-float, constant-time-hH, direct-hH) and exits: for
//       instruction counts under callgrind, differenced between two N.
//   dpc_bench list
//       the implementations timing measures, one per line (dpc-<mode> for every mode, then
//       the baselines), for run_bench.sh.
//   dpc_bench horizons [--steps N] [--passes P] [--batch B]
//       ns per step of the core (proposed, r = 2) with each horizon form, constant-time
//       and direct, at h = 30, 300 and 1000 (kHorizonDelays), interleaved in one run; one
//       JSON object on stdout.
//
// Inputs are recorded once from the closed-loop paper scenario and replayed open-loop,
// so timing covers dpc_step alone and every implementation sees the same x(k), x_d(k+h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "baselines.hpp"
#include "dpc/constant_time_horizon.hpp"
#include "dpc/controller.hpp"
#include "dpc/direct_horizon.hpp"
#include "dpc/dpc.h"
#include "sim/mode_names.hpp"
#include "sim/paper_study.hpp"
#include "sim/plant/discrete_plant.hpp"
#include "sim/study_controller.hpp"
#include "simulation.hpp"

namespace {

using dpc::Mode;

struct Inputs {
    std::vector<std::array<float, 6>> x, x_ref;
};

/// x(k) and x_d(k + lead) of the closed-loop paper scenario in `mode` (float C API).
Inputs record(Mode mode, long steps) {
    dpc::sim::Study<double> study = dpc::sim::paper_study<double>();
    study.controller.mode = mode;
    study.steps = steps;
    const dpc::sim::SimResult r = dpc::sim::run_simulation(study, dpc::sim::Precision::Float);
    const dpc::sim::Reference<double> ref(study.reference, study.sample_period_s);
    const long lead = dpc::sim::study_reference_lead(study);
    Inputs in;
    for (const dpc::sim::Sample &s : r.samples) {
        std::array<float, 6> x{}, xr{};
        const auto xd = ref.at_sample(s.k + lead);
        for (size_t i = 0; i < 6; ++i) {
            x[i] = static_cast<float>(s.x[i]);
            xr[i] = static_cast<float>(xd(static_cast<Eigen::Index>(i)));
        }
        in.x.push_back(x);
        in.x_ref.push_back(xr);
    }
    return in;
}

/// One implementation behind a uniform step.
struct Impl {
    virtual ~Impl() = default;
    virtual void reset() = 0;
    virtual void step(const float *x, const float *x_ref, float *u) = 0;
};

struct CApi final : Impl {
    dpc_t ctl;
    explicit CApi(Mode mode) {
        dpc_config_t cfg;
        dpc_config_paper(&cfg);
        cfg.mode = static_cast<dpc_mode_t>(static_cast<int>(mode));
        if (dpc_init(&ctl, &cfg) != DPC_OK) std::abort();
    }
    void reset() override { dpc_reset(&ctl); }
    void step(const float *x, const float *x_ref, float *u) override { dpc_step(&ctl, x, x_ref, nullptr, u); }
};

struct Naive final : Impl {
    dpc::bench::NaiveStep<float> ctl;
    Naive() { ctl.init(dpc::bench::paper_params<float>()); }
    void reset() override { ctl.reset(); }
    void step(const float *x, const float *x_ref, float *u) override {
        const Eigen::Matrix<float, 3, 1> v =
            ctl.step(Eigen::Map<const Eigen::Matrix<float, 6, 1>>(x), Eigen::Map<const Eigen::Matrix<float, 6, 1>>(x_ref));
        for (int i = 0; i < 3; ++i) u[i] = v(i);
    }
};

template <typename Scalar>
struct Dynamic final : Impl {
    dpc::bench::DynamicStep<Scalar> ctl;
    Dynamic() { ctl.init(dpc::bench::paper_params<float>()); }
    void reset() override { ctl.reset(); }
    void step(const float *x, const float *x_ref, float *u) override {
        const auto v =
            ctl.step(Eigen::Map<const Eigen::Matrix<float, 6, 1>>(x), Eigen::Map<const Eigen::Matrix<float, 6, 1>>(x_ref));
        for (int i = 0; i < 3; ++i) u[i] = static_cast<float>(v(i));
    }
};

/// The core with a chosen horizon form at delay h: proposed, r = 2, the paper's gains. The
/// inputs are the paper scenario's (recorded at h = 30): the step's cost does not depend
/// on the data, only on h and the form.
constexpr int kHorizonCapacity = 1000;
constexpr int kHorizonDelays[] = {30, 300, 1000};
template <template <typename, int, int, int> class Horizon>
struct Core final : Impl {
    dpc::Controller<float, 6, 3, kHorizonCapacity, 2, Horizon> ctl;
    explicit Core(int h) {
        dpc::ControllerParams<float, 6, 3> p = dpc::bench::paper_params<float>();
        p.delay_steps = h;
        if (!dpc::ok(ctl.init(p))) std::abort();
    }
    void reset() override { ctl.reset(); }
    void step(const float *x, const float *x_ref, float *u) override {
        Eigen::Matrix<float, 3, 1> v;
        (void)ctl.step(Eigen::Map<const Eigen::Matrix<float, 6, 1>>(x), Eigen::Map<const Eigen::Matrix<float, 6, 1>>(x_ref),
                       nullptr, v);
        for (int i = 0; i < 3; ++i) u[i] = v(i);
    }
};

std::string horizon_impl_name(const char *form, int h) { return std::string(form) + "-h" + std::to_string(h); }

/// "dpc-<mode>": the C API in that mode.
bool dpc_impl_mode(const std::string &name, Mode &mode) {
    return name.rfind("dpc-", 0) == 0 && dpc::sim::mode_from_name(name.substr(4), mode);
}

std::unique_ptr<Impl> make(const std::string &name) {
    Mode mode;
    if (dpc_impl_mode(name, mode)) return std::make_unique<CApi>(mode);
    for (const int h : kHorizonDelays) {
        if (name == horizon_impl_name("constant-time", h)) return std::make_unique<Core<dpc::ConstantTimeHorizon>>(h);
        if (name == horizon_impl_name("direct", h)) return std::make_unique<Core<dpc::DirectHorizon>>(h);
    }
    if (name == "naive") return std::make_unique<Naive>();
    if (name == "dynamic-double") return std::make_unique<Dynamic<double>>();
    if (name == "dynamic-float") return std::make_unique<Dynamic<float>>();
    return nullptr;
}

Mode mode_of(const std::string &name) {
    Mode mode = Mode::Proposed;  // the baselines implement the proposed controller
    dpc_impl_mode(name, mode);
    return mode;
}

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const size_t i = static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
    return v[std::min(i, v.size() - 1)];
}

/// u(k) of `impl` in closed loop with the discrete paper plant (proposed mode scenario).
std::vector<std::array<float, 3>> closed_loop_commands(Impl &impl, long steps) {
    const auto p = dpc::bench::paper_params<double>();
    dpc::sim::DiscretePlant<double, 64> plant;
    plant.configure(p.A, p.B, p.trim_input, p.delay_steps, Eigen::Matrix<double, 6, 1>::Zero());
    const dpc::sim::Study<double> study = dpc::sim::paper_study<double>();
    const dpc::sim::Reference<double> ref(study.reference, study.sample_period_s);
    const dpc::sim::Disturbance<double> dist(study.disturbance, study.sample_period_s);
    std::vector<std::array<float, 3>> out;
    impl.reset();
    for (long k = 0; k < steps; ++k) {
        float x[6], xr[6], u[3];
        const auto xd = ref.at_sample(k + dpc::reference_lead(p.mode, p.delay_steps));
        for (int i = 0; i < 6; ++i) {
            x[i] = static_cast<float>(plant.state()(i));
            xr[i] = static_cast<float>(xd(i));
        }
        impl.step(x, xr, u);
        out.push_back({u[0], u[1], u[2]});
        plant.advance(Eigen::Matrix<double, 3, 1>(u[0], u[1], u[2]), dist);
    }
    return out;
}

/// Largest |u_impl - u_dpc| / (1 + |u_dpc|), each in its own closed loop: the baselines
/// must command what dpc commands. (Open-loop replay would not do: the controller's
/// internal u -> history -> prediction -> u recursion amplifies rounding differences
/// when the plant does not close the loop.)
double disagreement(Impl &impl, Impl &reference, long steps) {
    const auto a = closed_loop_commands(impl, steps), b = closed_loop_commands(reference, steps);
    double worst = 0;
    for (size_t k = 0; k < a.size(); ++k)
        for (size_t i = 0; i < 3; ++i)
            worst = std::max(worst, std::fabs(static_cast<double>(a[k][i]) - static_cast<double>(b[k][i])) /
                                        (1 + std::fabs(static_cast<double>(b[k][i]))));
    return worst;
}

struct Timing {
    double p50_ns, p99_ns, mean_ns;
    size_t batches;
};

Timing time_impl(Impl &impl, const Inputs &in, int passes, int batch) {
    using clock = std::chrono::steady_clock;
    std::vector<double> per_step;
    double sum = 0;
    float u[3];
    for (int pass = 0; pass < passes; ++pass) {
        impl.reset();
        for (size_t k0 = 0; k0 + static_cast<size_t>(batch) <= in.x.size(); k0 += static_cast<size_t>(batch)) {
            const auto t0 = clock::now();
            for (size_t k = k0; k < k0 + static_cast<size_t>(batch); ++k) impl.step(in.x[k].data(), in.x_ref[k].data(), u);
            const auto t1 = clock::now();
            const double ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / batch;
            per_step.push_back(ns);
            sum += ns;
        }
    }
    return {percentile(per_step, 0.5), percentile(per_step, 0.99), sum / static_cast<double>(per_step.size()),
            per_step.size()};
}

/// What timing measures and `dpc_bench list` names: dpc in every mode, then the baselines.
std::vector<std::string> implementations() {
    std::vector<std::string> impls;
    for (Mode m : dpc::sim::all_modes()) impls.push_back(std::string("dpc-") + dpc::mode_name(m));
    for (const char *baseline : {"naive", "dynamic-double", "dynamic-float"}) impls.emplace_back(baseline);
    return impls;
}

int timing(long steps, int passes, int batch) {
    const std::vector<std::string> impls = implementations();
    std::vector<Inputs> by_mode;  // indexed by the mode's value
    for (Mode m : dpc::sim::all_modes()) by_mode.push_back(record(m, steps));
    CApi reference(Mode::Proposed);
    std::printf("{\n  \"steps\": %ld, \"passes\": %d, \"batch\": %d,\n  \"implementations\": {\n", steps, passes, batch);
    // Interleave the implementations round-robin so that machine noise hits all alike.
    std::vector<std::unique_ptr<Impl>> runners;
    for (const std::string &name : impls) runners.push_back(make(name));
    std::vector<std::vector<Timing>> rounds(runners.size());
    const int rounds_n = 5;
    for (int round = 0; round < rounds_n; ++round)
        for (size_t i = 0; i < runners.size(); ++i)
            rounds[i].push_back(time_impl(*runners[i], by_mode[static_cast<size_t>(mode_of(impls[i]))], passes, batch));
    for (size_t i = 0; i < runners.size(); ++i) {
        std::vector<double> p50, p99, mean;
        for (const Timing &t : rounds[i]) {
            p50.push_back(t.p50_ns);
            p99.push_back(t.p99_ns);
            mean.push_back(t.mean_ns);
        }
        const bool baseline = impls[i].rfind("dpc-", 0) != 0;
        const double agree = baseline ? disagreement(*runners[i], reference, steps) : 0.0;
        std::printf("    \"%s\": {\"ns_p50\": %.2f, \"ns_p99\": %.2f, \"ns_mean\": %.2f, \"batches_per_round\": %zu, "
                    "\"rounds\": %d, \"max_rel_u_difference_vs_dpc\": %.3g}%s\n",
                    impls[i].c_str(), percentile(p50, 0.5), percentile(p99, 0.5), percentile(mean, 0.5), rounds[i][0].batches,
                    rounds_n, agree, i + 1 < runners.size() ? "," : "");
    }
    std::printf("  }\n}\n");
    return 0;
}

/// Both horizon forms at each of kHorizonDelays, interleaved round-robin like timing().
int horizons(long steps, int passes, int batch) {
    const Inputs in = record(Mode::Proposed, steps);
    std::vector<std::string> names;
    std::vector<std::unique_ptr<Impl>> runners;
    for (const int h : kHorizonDelays)
        for (const char *form : {"constant-time", "direct"}) {
            names.push_back(horizon_impl_name(form, h));
            runners.push_back(make(names.back()));
        }
    std::vector<std::vector<Timing>> rounds(runners.size());
    const int rounds_n = 5;
    for (int round = 0; round < rounds_n; ++round)
        for (size_t i = 0; i < runners.size(); ++i) rounds[i].push_back(time_impl(*runners[i], in, passes, batch));
    std::printf("{\n  \"steps\": %ld, \"passes\": %d, \"batch\": %d,\n  \"implementations\": {\n", steps, passes, batch);
    for (size_t i = 0; i < runners.size(); ++i) {
        std::vector<double> p50, p99;
        for (const Timing &t : rounds[i]) {
            p50.push_back(t.p50_ns);
            p99.push_back(t.p99_ns);
        }
        std::printf("    \"%s\": {\"ns_p50\": %.2f, \"ns_p99\": %.2f, \"rounds\": %d}%s\n", names[i].c_str(),
                    percentile(p50, 0.5), percentile(p99, 0.5), rounds_n, i + 1 < runners.size() ? "," : "");
    }
    std::printf("  }\n}\n");
    return 0;
}

int replay(const std::string &name, long steps) {
    std::unique_ptr<Impl> impl = make(name);
    if (!impl) {
        std::fprintf(stderr, "dpc_bench: unknown implementation '%s'\n", name.c_str());
        return 2;
    }
    // A fixed recording length, so that two replay lengths differ only in replayed steps.
    constexpr long kRecorded = 10000;
    if (steps < 0 || steps > kRecorded) {
        std::fprintf(stderr, "dpc_bench: replay needs 0 <= N <= %ld\n", kRecorded);
        return 2;
    }
    const Inputs in = record(mode_of(name), kRecorded);
    impl->reset();
    float u[3], acc = 0;
    for (long k = 0; k < steps; ++k) {
        impl->step(in.x[static_cast<size_t>(k)].data(), in.x_ref[static_cast<size_t>(k)].data(), u);
        acc += u[0];
    }
    std::printf("%s %ld steps, sum u1 %.9g\n", name.c_str(), steps, static_cast<double>(acc));
    return 0;
}

}  // namespace

int main(int argc, char **argv) {
    const std::vector<std::string> a(argv + 1, argv + argc);
    if (a.size() >= 1 && (a[0] == "timing" || a[0] == "horizons")) {
        long steps = 10000;
        int passes = 4, batch = 50;
        for (size_t i = 1; i + 1 < a.size(); i += 2) {
            if (a[i] == "--steps") steps = std::atol(a[i + 1].c_str());
            else if (a[i] == "--passes") passes = std::atoi(a[i + 1].c_str());
            else if (a[i] == "--batch") batch = std::atoi(a[i + 1].c_str());
            else {
                std::fprintf(stderr, "dpc_bench: unknown option %s\n", a[i].c_str());
                return 2;
            }
        }
        if (steps < batch || passes < 1 || batch < 1) {
            std::fprintf(stderr, "dpc_bench: need steps >= batch >= 1 and passes >= 1\n");
            return 2;
        }
        return a[0] == "timing" ? timing(steps, passes, batch) : horizons(steps, passes, batch);
    }
    if (a.size() == 3 && a[0] == "replay") return replay(a[1], std::atol(a[2].c_str()));
    if (a.size() == 1 && a[0] == "list") {
        for (const std::string &impl : implementations()) std::printf("%s\n", impl.c_str());
        return 0;
    }
    std::fprintf(stderr, "usage: dpc_bench timing|horizons [--steps N] [--passes P] [--batch B] | dpc_bench replay IMPL N"
                         " | dpc_bench list\n");
    return 2;
}
