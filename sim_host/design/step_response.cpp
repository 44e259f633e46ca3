#include "step_response.hpp"

#include <algorithm>
#include <cmath>

#include "design_run.hpp"
#include "sim/evaluation.hpp"

namespace dpc::design {

using sim::kDegPerRad;

StepMetrics step_metrics(const std::vector<double> &t_s, const std::vector<std::array<double, 3>> &angle_deg, int axis) {
    StepMetrics m;
    const double A = kStepSize_deg;
    double t10 = -1, t90 = -1, peak = 0, last_outside = kStepTime_s;
    bool settled_at_end = true;
    for (size_t k = 0; k < t_s.size(); ++k) {
        if (t_s[k] < kStepTime_s) continue;
        const double y = angle_deg[k][static_cast<size_t>(axis)];
        if (t10 < 0 && y >= 0.1 * A) t10 = t_s[k];
        if (t90 < 0 && y >= 0.9 * A) t90 = t_s[k];
        peak = std::max(peak, y);
        const bool outside = std::fabs(y - A) > 0.02 * A;
        if (outside) last_outside = t_s[k];
        settled_at_end = !outside;
        for (int b = 0; b < 3; ++b)
            if (b != axis) m.coupling_deg = std::max(m.coupling_deg, std::fabs(angle_deg[k][static_cast<size_t>(b)]));
    }
    if (t10 >= 0 && t90 >= 0) m.rise_time_s = t90 - t10;
    m.overshoot_pct = std::max(0.0, 100 * (peak - A) / A);
    if (settled_at_end) m.settling_time_s = last_outside - kStepTime_s;
    return m;
}

StepTrace step_response(const Design &design, const TruePlant &plant, int axis) {
    sim::ReferenceSignals<double> signals;
    sim::SignalTerm<double> step;
    step.kind = sim::TermKind::Step;
    step.value = kStepSize_deg / kDegPerRad;
    step.time_s = kStepTime_s;
    signals.angle[axis].add(step);
    const sim::Reference<double> reference(signals, design.sample_period_s);
    const sim::Disturbance<double> none(sim::DisturbanceSignals<double>{}, design.sample_period_s);
    const long steps = static_cast<long>(std::lround(kStepRunLength_s / design.sample_period_s));
    StepTrace trace;
    bool left = false;
    const bool ran = run_design(design, plant, reference, none, steps, false, [&](long k, const VecX &x, const VecX &) {
        std::array<double, 3> deg{};
        for (int a = 0; a < 3; ++a) deg[static_cast<size_t>(a)] = x(a) * kDegPerRad;
        left = left || sim::past_divergence_limit(deg[0]) || sim::past_divergence_limit(deg[1]) ||
               sim::past_divergence_limit(deg[2]);
        trace.t_s.push_back(static_cast<double>(k) * design.sample_period_s);
        trace.angle_deg.push_back(deg);
        return !left;
    });
    trace.metrics = step_metrics(trace.t_s, trace.angle_deg, axis);
    trace.metrics.diverged = !ran || left;
    return trace;
}

}  // namespace dpc::design
