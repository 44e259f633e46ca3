// What a design must tolerate: the ranges of true delay, plant mass and input gain around
// nominal, each varied alone with the rest nominal. The robust search requires stability
// over them, and the flying-qualities report evaluates damping and step responses at their
// corners.
#pragma once

#include <string>
#include <vector>

#include "closed_loop.hpp"
#include "margins.hpp"
#include "sim/robustness_envelope.hpp"

namespace dpc::design {

struct Requirements {
    /// [samples] relative to h, fractional included; by default the robustness envelope's
    double delay_lo = -sim::RobustnessEnvelope::delay_error_max, delay_hi = sim::RobustnessEnvelope::delay_error_max;
    double mass_lo_kg = sim::RobustnessEnvelope::mass_min_kg, mass_hi_kg = sim::RobustnessEnvelope::mass_max_kg;
    double gain_lo = 0.5, gain_hi = 2;
    bool feedforward_too = false;  ///< also better than the comparison with feedforward
    /// [-] damping: the slowest mode's spectral radius at most this at every check point
    /// (1: stable is enough; 0.998 is a time constant of 5 s at T = 0.01 s).
    double slowest_spectral_radius = 1;
    double disk_margin = 0;  ///< [-] the multi-loop disk margin at the input, nominal, at least this
    bool feedforward_not_worse = false;  ///< with feedforward, no axis tracks worse than without it
    /// On every axis the paper scenario's error is at least each of its parts, from the
    /// reference alone and from the disturbance alone (tracking.hpp): they do not cancel.
    bool no_cancellation = false;
};

/// One property of the real plant off nominal, the others nominal.
struct OffNominal {
    enum Kind { Delay, Mass, Gain } kind = Gain;
    double value = 1;  ///< offset from h [samples], mass [kg] or gain factor [-]

    std::string name() const;  ///< "delay h+2", "mass 15 kg", "input gain 0.5"
    TruePlant plant(const Design &design, const PlantFamily &family) const;
};

/// A corner of the requirement (or the nominal plant), with the name the reports use.
struct Corner {
    std::string name;
    OffNominal at;
};

/// Nominal first, then delay lo and hi, mass lo and hi, input gain lo and hi.
std::vector<Corner> required_corners(const Requirements &required);

}  // namespace dpc::design
