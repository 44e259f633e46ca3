// A run of a design's real controller (the core in double) against a true plant that may
// differ from its model (closed_loop.hpp's TruePlant: its own A and B, per-channel input
// gains, a whole or fractional delay), with a reference and a matched disturbance: the
// design engine's one simulation loop, behind the paper-scenario tracking and the step
// responses. The reference is fed h samples ahead (reference_lead), as in the studies.
#pragma once

#include <cmath>
#include <memory>

#include "closed_loop.hpp"
#include "design_limits.hpp"
#include "dpc/controller.hpp"
#include "dpc/feedforward.hpp"
#include "sim/plant/discrete_plant.hpp"
#include "sim/study.hpp"

namespace dpc::design {

/// Runs `steps` samples from rest: observe(k, x(k), x_d(k)) for each, before the plant
/// update; observe returning false ends the run. False if the controller or the plant
/// cannot be configured, a step is rejected or the state stops being finite.
template <typename Observe>
bool run_design(const Design &design, const TruePlant &plant, const sim::Reference<double> &reference,
                const sim::Disturbance<double> &disturbance, long steps, bool feedforward, const Observe &observe) {
    auto ctl = std::make_unique<Controller<double, 6, 3, kRunCapacity, kRunMaxOrder>>();
    auto sim = std::make_unique<sim::DiscretePlant<double, kRunCapacity>>();
    ReferenceFeedforward<double, 6, 3> ff;
    const int whole = static_cast<int>(std::floor(plant.delay_steps));
    const sim::PlantDelay<double> delay{whole, plant.delay_steps - whole};
    if (!ok(ctl->init(design)) || !ff.configure(design.A, design.B) ||
        !sim->configure(plant.A, MatXU(plant.B * plant.input_gain.asDiagonal()), design.trim_input, delay, VecX::Zero()))
        return false;
    const long lead = reference_lead(design.mode, design.delay_steps);
    for (long k = 0; k < steps; ++k) {
        const VecX x_ref = reference.at_sample(k + lead);
        const VecU u_ff = ff.input(reference.at_sample(k + lead + 1), x_ref);
        VecU u;
        if (!ok(ctl->step(sim->state(), x_ref, feedforward ? &u_ff : nullptr, u))) return false;
        if (!observe(k, sim->state(), reference.at_sample(k))) return true;
        sim->advance(u, disturbance);
        if (!all_finite(sim->state())) return false;
    }
    return true;
}

}  // namespace dpc::design
