// One closed-loop run of a study on the host: its plant, reference, disturbance and
// controller (float through the C API, or double through the C++ core), recorded sample
// by sample. Host-side tool code: it may allocate; the controller never does.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "design_schedule.hpp"
#include "dpc/status.hpp"
#include "sim/study.hpp"

namespace dpc::sim {

enum class Precision { Float, Double };

const char *precision_name(Precision p);

/// Row k: x(k), x_d(k), u(k) (computed at k, trim included), d(k), dhat(k), Dhat(k),
/// and the controller's chi(k) and xp(k) (both predictions of x(k+h)).
struct Sample {
    long k;
    double t_s;
    std::array<double, 6> x, x_d;
    std::array<double, 3> u, d, dhat, dpred;
    std::array<double, 6> chi, xp;
};

struct SimResult {
    Study<double> study;
    Precision precision = Precision::Float;
    int delay_steps = 0;              ///< the controller's h
    Status init_status = Status::Ok;  ///< the configuration's result, of what init_stage names
    const char *init_stage = "";      ///< "controller", "plant" or "feedforward" when init_status is not Ok
    Status stop_status = Status::Ok;  ///< first rejected step, if any
    long stopped_at = -1;             ///< sample of the rejected step or non-finite state; -1 if none
    const char *stop_reason = "";     ///< why the run ended early ("" if it did not)
    long dropout_rejections = 0;      ///< dropouts beyond the controller's limit (safe command applied)
    std::vector<Sample> samples;
};

/// Runs the study and keeps every sample. Never throws for a controller or model error:
/// those are reported in init_status / stop_status and end the run. At each entry of
/// `schedule` the controller switches to its design before that sample's step
/// (dpc_switch_config); a refused switch ends the run like a rejected step. The loop's
/// feedforward then follows the design (its flag and its model).
SimResult run_simulation(const Study<double> &study, Precision precision, const DesignSchedule &schedule = {});

/// Receives each sample as it is recorded; returning false ends the run after it.
using SampleSink = std::function<bool(const Sample &)>;

/// The same run, handing each sample to `sink` instead of keeping it (samples stays empty).
SimResult simulate(const Study<double> &study, Precision precision, const SampleSink &sink,
                   const DesignSchedule &schedule = {});

}  // namespace dpc::sim
