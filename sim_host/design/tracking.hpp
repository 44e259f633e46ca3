// The tracking measure of the design search: the RMS of x(k) - x_d(k) per axis, in degrees,
// over the evaluation window (sim/evaluation.hpp, the study's and the campaign's too), of
// the paper scenario (MODEL.md section 5) run with the real core controller in double
// against the discrete plant of the model (design_run.hpp), with the paper's reference and
// disturbance, with or without reference feedforward.
//
// And the same error split by superposition, which explains what feedforward does to a
// design: without saturation the loop is linear, so e = e_ref + e_dist, with e_ref the run
// with the reference alone and e_dist the run with the disturbance alone; feedforward acts
// on the reference only, so e_dist is the same with and without it. Then
//   rms(e)^2 = rms(e_ref)^2 + rms(e_dist)^2 + 2 c rms(e_ref) rms(e_dist),
// c the correlation of the two over the window: feedforward that shrinks e_ref can still
// make the whole worse where e_ref was cancelling part of e_dist (c < 0).
#pragma once

#include <array>

#include "design_types.hpp"

namespace dpc::design {

struct Tracking {
    std::array<double, 3> rms_deg{};  ///< [deg] phi, theta, psi over the evaluation window
    bool diverged = false;            ///< a rejected step, a non-finite state or an error past the divergence limit
};

Tracking paper_scenario_tracking(const Design &design, bool feedforward, long steps = 10000);

struct TrackingSplit {
    Tracking reference_alone, reference_alone_feedforward, disturbance_alone, both, both_feedforward;
    std::array<double, 3> correlation{}, correlation_feedforward{};  ///< c of e_ref and e_dist per axis
    bool diverged = false;  ///< any of the runs
};

TrackingSplit paper_scenario_split(const Design &design, long steps = 10000);

}  // namespace dpc::design
