#include "tracking.hpp"

#include <cmath>

#include "design_run.hpp"
#include "sim/paper_study.hpp"

namespace dpc::design {

Tracking paper_scenario_tracking(const Design &design, bool feedforward, long steps) {
    constexpr double kRadToDeg = 57.295779513082320876798;
    Tracking t;
    static const sim::Study<double> paper = sim::paper_study<double>();
    const sim::Reference<double> ref(paper.reference, design.sample_period_s);
    const sim::Disturbance<double> disturbance(paper.disturbance, design.sample_period_s);
    const long first = static_cast<long>(std::ceil(0.4 * static_cast<double>(steps)));
    std::array<double, 3> sum_sq{};
    const bool ran = run_design(design, nominal_plant(design), ref, disturbance, steps, feedforward,
                                [&](long k, const VecX &x, const VecX &x_d) {
                                    if (k < first) return true;
                                    for (int a = 0; a < 3; ++a) {
                                        const double e = (x(a) - x_d(a)) * kRadToDeg;
                                        if (!(std::fabs(e) <= 180)) t.diverged = true;
                                        sum_sq[static_cast<size_t>(a)] += e * e;
                                    }
                                    return !t.diverged;
                                });
    if (!ran || t.diverged) {
        t.diverged = true;
        return t;
    }
    for (size_t a = 0; a < 3; ++a) t.rms_deg[a] = std::sqrt(sum_sq[a] / static_cast<double>(steps - first));
    return t;
}

}  // namespace dpc::design
