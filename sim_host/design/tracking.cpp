#include "tracking.hpp"

#include <cmath>
#include <vector>

#include "design_run.hpp"
#include "sim/evaluation.hpp"
#include "sim/paper_study.hpp"

namespace dpc::design {

namespace {

const sim::Study<double> &paper() {
    static const sim::Study<double> study = sim::paper_study<double>();
    return study;
}

/// The run's error x - x_d [deg] at every sample of the window, to `sink(e)`; false if the
/// run diverged (failed, or an error past the divergence limit).
template <typename Sink>
bool window_errors(const Design &design, const sim::ReferenceSignals<double> &reference,
                   const sim::DisturbanceSignals<double> &disturbance, bool feedforward, long steps, const Sink &sink) {
    const sim::Reference<double> ref(reference, design.sample_period_s);
    const sim::Disturbance<double> dist(disturbance, design.sample_period_s);
    const long first = sim::evaluation_window_start(steps);
    bool diverged = false;
    const bool ran = run_design(design, nominal_plant(design), ref, dist, steps, feedforward,
                                [&](long k, const VecX &x, const VecX &x_d) {
                                    if (k < first) return true;
                                    std::array<double, 3> e{};
                                    for (size_t a = 0; a < 3; ++a) {
                                        const Eigen::Index i = static_cast<Eigen::Index>(a);
                                        e[a] = (x(i) - x_d(i)) * sim::kDegPerRad;
                                        if (sim::past_divergence_limit(e[a])) diverged = true;
                                    }
                                    sink(e);
                                    return !diverged;
                                });
    return ran && !diverged;
}

Tracking rms_of(const std::vector<std::array<double, 3>> &e, bool ran) {
    Tracking t;
    t.diverged = !ran;
    if (!ran) return t;
    std::array<double, 3> sum_sq{};
    for (const auto &v : e)
        for (size_t a = 0; a < 3; ++a) sum_sq[a] += v[a] * v[a];
    for (size_t a = 0; a < 3; ++a) t.rms_deg[a] = std::sqrt(sum_sq[a] / static_cast<double>(e.size()));
    return t;
}

std::array<double, 3> correlation(const std::vector<std::array<double, 3>> &x, const std::vector<std::array<double, 3>> &y) {
    std::array<double, 3> c{};
    for (size_t a = 0; a < 3; ++a) {
        double xy = 0, xx = 0, yy = 0;
        for (size_t k = 0; k < x.size() && k < y.size(); ++k) {
            xy += x[k][a] * y[k][a];
            xx += x[k][a] * x[k][a];
            yy += y[k][a] * y[k][a];
        }
        c[a] = xx > 0 && yy > 0 ? xy / std::sqrt(xx * yy) : 0;
    }
    return c;
}

}  // namespace

Tracking paper_scenario_tracking(const Design &design, bool feedforward, long steps) {
    Tracking t;
    std::array<double, 3> sum_sq{};
    const bool ran = window_errors(design, paper().reference, paper().disturbance, feedforward, steps,
                                   [&](const std::array<double, 3> &e) {
                                       for (size_t a = 0; a < 3; ++a) sum_sq[a] += e[a] * e[a];
                                   });
    if (!ran) {
        t.diverged = true;
        return t;
    }
    const long first = sim::evaluation_window_start(steps);
    for (size_t a = 0; a < 3; ++a) t.rms_deg[a] = std::sqrt(sum_sq[a] / static_cast<double>(steps - first));
    return t;
}

TrackingSplit paper_scenario_split(const Design &design, long steps) {
    const sim::ReferenceSignals<double> no_reference{};
    const sim::DisturbanceSignals<double> no_disturbance{};
    struct Run {
        std::vector<std::array<double, 3>> e;
        bool ran = false;
    };
    auto run = [&](const sim::ReferenceSignals<double> &r, const sim::DisturbanceSignals<double> &d, bool ff) {
        Run out;
        out.ran = window_errors(design, r, d, ff, steps, [&](const std::array<double, 3> &e) { out.e.push_back(e); });
        return out;
    };
    const Run ref = run(paper().reference, no_disturbance, false), ref_ff = run(paper().reference, no_disturbance, true);
    const Run dist = run(no_reference, paper().disturbance, false);
    const Run both = run(paper().reference, paper().disturbance, false), both_ff = run(paper().reference, paper().disturbance, true);
    TrackingSplit s;
    s.reference_alone = rms_of(ref.e, ref.ran);
    s.reference_alone_feedforward = rms_of(ref_ff.e, ref_ff.ran);
    s.disturbance_alone = rms_of(dist.e, dist.ran);
    s.both = rms_of(both.e, both.ran);
    s.both_feedforward = rms_of(both_ff.e, both_ff.ran);
    s.correlation = correlation(ref.e, dist.e);
    s.correlation_feedforward = correlation(ref_ff.e, dist.e);
    s.diverged = !(ref.ran && ref_ff.ran && dist.ran && both.ran && both_ff.ran);
    return s;
}

}  // namespace dpc::design
