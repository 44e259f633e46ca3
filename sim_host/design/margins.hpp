// Exact robustness margins of a design, by the spectral radius of the closed loop
// (closed_loop.hpp): for each controller mode, how far one property of the real plant may
// differ from the model, everything else nominal, with the loop still stable (rho < 1).
//
//   delay_samples   true delay h_p = h + j, j whole, searched over j = -span .. +span
//   delay_fraction  h_p = h + t, t real, edges to `delay_resolution`
//   plant_mass_kg   the plant's mass (its A_p, B_p rebuilt; the model stays), edges to
//                   `mass_resolution` within [mass_min, mass_max]
//   input_gain      factor g on the plant's B, edges to `gain_resolution` in [gain_min, gain_max]
//
// What is reported is the connected interval of stable values that contains the nominal
// point. It is found by scanning outward from nominal with a coarse step (every whole
// sample; 0.1 sample; 0.5 kg; a factor 1.1) until the first unstable value, then bisecting
// that bracket; the reported edge is the last value found stable. Stable values beyond the
// first unstable one are not part of the interval (for whole delays, all 2 span + 1 are
// evaluated and listed). An unstable gap narrower than the scan step inside the interval
// could be missed. An edge that reaches the searched range's end is reported as that end
// and flagged. If the nominal point itself is unstable, every interval is empty.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "closed_loop.hpp"
#include "design_types.hpp"

namespace dpc::design {

struct MarginSearch {
    int delay_span_samples = 10;
    double delay_scan_step = 0.1, delay_resolution = 0.01;
    double mass_min_kg = 1, mass_max_kg = 30, mass_scan_step_kg = 0.5, mass_resolution_kg = 0.05;
    double gain_min = 0.1, gain_max = 10, gain_scan_factor = 1.1, gain_resolution = 0.005;
};

/// A stable interval [lo, hi]. `empty` when the nominal point is unstable (lo, hi NaN).
/// lo_at_limit / hi_at_limit: the edge is the searched range's end (the true edge is
/// beyond it, or exactly there).
struct StableRange {
    double lo = 0, hi = 0;
    bool lo_at_limit = false, hi_at_limit = false;
    bool empty = false;
};

struct ModeMargins {
    Mode mode = Mode::Proposed;
    double rho_nominal = 0;
    StableRange delay_samples;        ///< [samples] offsets h_p - h, whole
    std::vector<int> stable_delay_offsets;  ///< every whole offset in -span .. span found stable
    StableRange delay_fraction;       ///< [samples] offsets h_p - h
    StableRange plant_mass_kg;        ///< [kg]
    StableRange input_gain;           ///< [-]
    StableRange input_gain_dB;        ///< [dB] 20 log10 of input_gain
    int spectral_radii = 0;           ///< evaluations this report cost
};

struct Margins {
    std::vector<ModeMargins> modes;  ///< in dpc::Mode order: proposed, dob-hold, corrected, classic, none
    std::string error;               ///< empty on success
};

/// How the real plant is formed from its properties: the model's helicopter parameters
/// and discretization, so that another mass rebuilds A_p and B_p the same way.
struct PlantFamily {
    HeliParams<double> model_heli = paper_heli_params<double>();
    Discretization discretization = Discretization::Euler;
};

/// The stable interval of a gain factor g around 1 (nominal stable), as input_gain is found:
/// `plant_at(g)` is the plant with that factor (every channel, or one alone).
StableRange gain_range(const Design &design, const std::function<TruePlant(double)> &plant_at,
                       const MarginSearch &search, int &spectral_radii);

/// Margins of one mode (design.mode).
ModeMargins mode_margins(const Design &design, const PlantFamily &family, const MarginSearch &search = {});

/// Margins of every mode with the design's gains (the five in parallel, on up to `threads`).
Margins margins_all_modes(const Design &design, const PlantFamily &family, const MarginSearch &search = {},
                          int threads = 2);

/// The plant with one property changed from nominal.
TruePlant plant_with_mass(const Design &design, const PlantFamily &family, double mass_kg);
TruePlant plant_with_gain(const Design &design, double input_gain);  ///< every channel
TruePlant plant_with_channel_gain(const Design &design, int channel, double input_gain);  ///< channel 0 .. 2 only
TruePlant plant_with_delay(const Design &design, double delay_steps);

}  // namespace dpc::design
