// The flying qualities of every mode (flying_qualities.hpp) as dpc_design tells them: a
// text section of the report, the keys they add under margins.<mode> of --report, and the
// figures of --plots (data files and the plotting script's PNGs).
//
// Keys under margins.<mode> (null where a figure does not exist: the nominal loop is
// unstable, no crossing bounds a margin, a step did not settle):
//   loop_at_a_time.{roll, pitch, yaw}: gain_margin [down, up] (factors), gain_margin_dB,
//     gain_margin_rad_s (where the loop crosses -1/k), phase_margin_deg, phase_margin_rad_s,
//     delay_margin_ms, delay_margin_rad_s, gain_crossovers_rad_s [...]
//   disk_margin: alpha, gain [lo, hi], phase_deg, frequency_rad_s
//   sensitivity: Ms, Ms_rad_s, Mt, Mt_rad_s
//   uniform: input_gain [lo, hi], input_gain_rad_s, delay_samples [-removed, +added]
//   corners.<corner>: stable, spectral_radius, time_constant_s, least_damping_ratio,
//     least_damped_rad_s, steps.{roll, pitch, yaw}.{rise_time_s, overshoot_pct,
//     settling_time_s, coupling_deg} (steps null where the corner is unstable)
//   tracking_split: the paper scenario's last-60 % RMS [deg] per axis by superposition,
//     reference_alone, reference_alone_feedforward, disturbance_alone, both,
//     both_feedforward (null if diverged), correlation, correlation_feedforward
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flying_qualities.hpp"

namespace dpc::design {

std::string qualities_text(const std::vector<FlyingQualities> &modes);

/// The keys above for one mode.
nlohmann::ordered_json qualities_json(const FlyingQualities &q);

/// DIR/loop_response.csv (per frequency: each channel's loop at a time, the singular values
/// of S and T, the eigenvalues of L), DIR/steps.csv (every corner's step responses), then
/// the figures by plot_flying_qualities.py from those and `report` (DIR/report.json).
/// "" on success, else what failed.
std::string write_quality_plots(const std::string &dir, const FlyingQualities &q, const std::string &report,
                                const std::string &title);

}  // namespace dpc::design
