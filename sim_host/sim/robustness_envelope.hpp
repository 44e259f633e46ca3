// The off-nominal range a design is judged over: the true plant's mass and the true delay
// around the controller's h. The Monte Carlo campaign draws its plants within it and the
// robust design search requires stability over it (each property varied alone there); a
// study or design file may set its own.
#pragma once

namespace dpc::sim {

struct RobustnessEnvelope {
    static constexpr double mass_min_kg = 8;   ///< [kg]
    static constexpr double mass_max_kg = 15;  ///< [kg]
    static constexpr int delay_error_max = 2;  ///< [samples] true delay within h - e .. h + e
};

}  // namespace dpc::sim
