#include "tracking.hpp"

#include <cmath>
#include <memory>

#include "dpc/controller.hpp"
#include "dpc/feedforward.hpp"
#include "sim/paper_study.hpp"
#include "sim/plant/discrete_plant.hpp"

namespace dpc::design {

Tracking paper_scenario_tracking(const Design &design, bool feedforward, long steps) {
    constexpr int kCapacity = 256, kMaxOrder = 8;
    constexpr double kRadToDeg = 57.295779513082320876798;
    Tracking t;
    auto ctl = std::make_unique<Controller<double, 6, 3, kCapacity, kMaxOrder>>();
    auto plant = std::make_unique<sim::DiscretePlant<double, kCapacity>>();
    ReferenceFeedforward<double, 6, 3> ff;
    if (!ok(ctl->init(design)) || !plant->configure(design.A, design.B, design.trim_input, design.delay_steps, VecX::Zero()) ||
        !ff.configure(design.A, design.B)) {
        t.diverged = true;
        return t;
    }
    static const sim::Study<double> paper = sim::paper_study<double>();
    const sim::Reference<double> ref(paper.reference, design.sample_period_s);
    const sim::Disturbance<double> disturbance(paper.disturbance, design.sample_period_s);
    const long lead = reference_lead(design.mode, design.delay_steps);
    const long first = static_cast<long>(std::ceil(0.4 * static_cast<double>(steps)));
    std::array<double, 3> sum_sq{};
    for (long k = 0; k < steps; ++k) {
        const VecX x_ref = ref.at_sample(k + lead);
        const VecU u_ff = ff.input(ref.at_sample(k + lead + 1), x_ref);
        VecU u;
        if (!ok(ctl->step(plant->state(), x_ref, feedforward ? &u_ff : nullptr, u))) {
            t.diverged = true;
            return t;
        }
        if (k >= first) {
            const VecX x_d = ref.at_sample(k);
            for (int a = 0; a < 3; ++a) {
                const double e = (plant->state()(a) - x_d(a)) * kRadToDeg;
                if (!(std::fabs(e) <= 180)) t.diverged = true;
                sum_sq[static_cast<size_t>(a)] += e * e;
            }
        }
        plant->advance(u, disturbance);
        if (t.diverged || !all_finite(plant->state())) {
            t.diverged = true;
            return t;
        }
    }
    for (size_t a = 0; a < 3; ++a) t.rms_deg[a] = std::sqrt(sum_sq[a] / static_cast<double>(steps - first));
    return t;
}

}  // namespace dpc::design
