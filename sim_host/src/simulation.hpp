// One closed-loop run of the paper scenario on the host: plant, reference, disturbance and
// the controller (float through the C API, or double through the C++ core), recorded
// sample by sample. Host-side tool code: it may allocate; the controller never does.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dpc/discretize.hpp"
#include "dpc/mode.hpp"
#include "dpc/status.hpp"
#include "paper_plant.hpp"

namespace dpc::sim {

enum class Precision { Float, Double };

const char *precision_name(Precision p);
const char *plant_name(PlantKind p);

struct SimOptions {
    Mode mode = Mode::Proposed;
    long steps = 10000;                  ///< samples simulated, k = 0 .. steps-1
    Precision precision = Precision::Float;
    bool feedforward = false;            ///< add u_ff(k+h) = B^+ (x_d(k+h+1) - A x_d(k+h))
    double omega0_rad_s = 0.35;          ///< predictor pole
    int predictor_order = 2;             ///< r
    double mass_kg = 10.0;               ///< model mass (controller and plant)
    double plant_mass_kg = -1.0;         ///< plant-only mass for a mismatch study; < 0: same as model
    double counter_torque_N_m = 3.8;     ///< C_mr, known trim, in controller and plant
    PlantKind plant = PlantKind::Discrete;
    Discretization discretization = Discretization::Euler;
};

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
    SimOptions options;
    int delay_steps = 0;
    double sample_period_s = 0;
    Status init_status = Status::Ok;  ///< controller configuration result
    Status stop_status = Status::Ok;  ///< first rejected step, if any
    long stopped_at = -1;             ///< sample of the rejected step or non-finite state; -1 if none
    const char *stop_reason = "";     ///< why the run ended early ("" if it did not)
    std::vector<Sample> samples;
};

/// Runs the scenario. Never throws for a controller or model error: those are reported in
/// init_status / stop_status and end the run.
SimResult run_simulation(const SimOptions &options);

}  // namespace dpc::sim
