// The tracking measure of the design search: the last-60 % RMS of x(k) - x_d(k) per axis,
// in degrees, of the paper scenario (MODEL.md section 5) run with the real core controller
// in double against the discrete plant of the model, with the paper's reference and
// disturbance, with or without reference feedforward. Kept small and on its own: it is the
// one place the engine simulates the study, to be rewired to the study's own simulation.
#pragma once

#include <array>

#include "design_types.hpp"

namespace dpc::design {

struct Tracking {
    std::array<double, 3> rms_deg{};  ///< [deg] phi, theta, psi over k >= 0.4 steps
    bool diverged = false;            ///< a rejected step, a non-finite state or an error above 180 deg
};

Tracking paper_scenario_tracking(const Design &design, bool feedforward, long steps = 10000);

}  // namespace dpc::design
