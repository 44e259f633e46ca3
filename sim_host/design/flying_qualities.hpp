// What a flight-control engineer reads off a design, per controller mode: the margins at
// the plant input (input_margins.hpp) at nominal, and at nominal and at every corner of the
// requirements (requirements.hpp) the damping of the closed loop (damping.hpp) and the
// step responses of the three axes (step_response.hpp); and the paper scenario's tracking
// split by superposition (tracking.hpp).
#pragma once

#include <string>
#include <vector>

#include "damping.hpp"
#include "input_margins.hpp"
#include "requirements.hpp"
#include "step_response.hpp"
#include "tracking.hpp"

namespace dpc::design {

struct CornerQualities {
    std::string corner;
    bool stable = false;  ///< rho < 1
    Damping damping;
    std::array<StepTrace, 3> steps;  ///< roll, pitch, yaw
};

struct FlyingQualities {
    Mode mode = Mode::Proposed;
    bool nominal_stable = false;  ///< the margins exist only when it is
    InputMargins margins;
    GridResponse response;  ///< L on the grid, for the figures
    std::vector<CornerQualities> corners;  ///< nominal first (required_corners)
    TrackingSplit tracking;                ///< the paper scenario, by superposition
};

/// One mode (design.mode).
FlyingQualities flying_qualities(const Design &design, const PlantFamily &family, const Requirements &required);

/// Every mode with the design's gains, in dpc::Mode order, on up to `threads` threads.
std::vector<FlyingQualities> flying_qualities_all_modes(const Design &design, const PlantFamily &family,
                                                        const Requirements &required, int threads = 2);

}  // namespace dpc::design
