// Step responses of a design: a 5 deg step of one attitude angle's reference (its rate
// reference 0), the other axes held at 0, from rest, no disturbance, against a true plant
// (nominal or a corner of the requirements), with the real controller in double.
//
// The step is at t_s = 1 s, and the controller sees it h samples ahead (the reference lead
// of every study), so the response is measured from t_s:
//   rise time      from 10 % to 90 % of the step;
//   overshoot      the peak beyond the step, in % of it (0 if none);
//   settling time  from t_s to the last time the error is above 2 % of the step (infinite
//                  if it still is at the end of the run);
//   coupling       the largest excursion of the other two angles [deg].
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "closed_loop.hpp"

namespace dpc::design {

constexpr double kStepSize_deg = 5;
constexpr double kStepTime_s = 1;
constexpr double kStepRunLength_s = 40;

struct StepMetrics {
    double rise_time_s = std::numeric_limits<double>::infinity();
    double overshoot_pct = 0;
    double settling_time_s = std::numeric_limits<double>::infinity();
    double coupling_deg = 0;
    bool diverged = false;  ///< the run failed or an angle passed the divergence limit (sim/evaluation.hpp)
};

/// The stepped axis's angle and the others, sampled: the trace behind the metrics.
struct StepTrace {
    std::vector<double> t_s;
    std::vector<std::array<double, 3>> angle_deg;
    StepMetrics metrics;
};

/// The response of `axis` (0 roll, 1 pitch, 2 yaw) against `plant`.
StepTrace step_response(const Design &design, const TruePlant &plant, int axis);

/// The metrics of a trace of a step on `axis` (exposed for tests on known curves).
StepMetrics step_metrics(const std::vector<double> &t_s, const std::vector<std::array<double, 3>> &angle_deg, int axis);

}  // namespace dpc::design
