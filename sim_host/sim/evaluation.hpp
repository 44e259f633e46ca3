// How every host tool judges a run, the study's report, the Monte Carlo campaign and the
// design engine's tracking measure alike: the window its RMS error is taken over (in the
// degrees of sim/units.hpp), and when a run counts as lost. Two different loss tests live
// here, on purpose, under two names:
//   diverged  a tracking error |x - x_d| (or, for a step response, an angle) past half a
//             turn, 180 deg: the linear analyses' "the loop ran away" (study, design);
//   bounded   every attitude angle |x| below 90 deg: the campaign's physical test, a
//             helicopter on its side (and the pitch where ZYX Euler angles are singular)
//             is lost whatever it was asked to track.
#pragma once

#include <cmath>

#include "sim/units.hpp"

namespace dpc::sim {

/// The first sample of the evaluation window of a run of `steps` samples: the last 60 %,
/// k >= ceil(0.4 steps), past the start-up transient of the paper's scenario.
inline long evaluation_window_start(long steps) { return static_cast<long>(std::ceil(0.4 * static_cast<double>(steps))); }

/// [deg] A run has diverged once an error (or an angle) leaves [-180, 180] deg.
constexpr double kDivergedDeg = 180;
/// True past the divergence limit, and for a value that is not a number.
inline bool past_divergence_limit(double deg) { return !(std::fabs(deg) <= kDivergedDeg); }

/// [deg] A campaign run stays bounded while every attitude angle is below this.
constexpr double kBoundedAngleDeg = 90;

}  // namespace dpc::sim
