// Pi and the degree, the host tools' one definition of each: SI (radians) everywhere,
// degrees only at the edges, in reports, plots and command-line flags.
#pragma once

namespace dpc::sim {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 57.295779513082320876798;  ///< 180 / pi (the same double as 180 / M_PI)
constexpr double kRadPerDeg = kPi / 180.0;

}  // namespace dpc::sim
