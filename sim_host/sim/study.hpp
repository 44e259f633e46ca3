// A study: everything one closed-loop run is made of, in one value. The controller's model
// and settings, the plant (which may differ from the model), the reference, the
// disturbance and the length of the run. It is the only home of these settings: the
// controller configuration, the plant, the reference lead and the feedforward are derived
// from it (study_controller.hpp, study_plant.hpp), and every tool takes a Study and applies
// its own overrides to it. Plain data, no heap: the target images build one too.
#pragma once

#include <cstdint>

#include "dpc/controller_params.hpp"
#include "dpc/discretize.hpp"
#include "dpc/heli_model.hpp"
#include "dpc/mode.hpp"
#include "sim/signal.hpp"

namespace dpc::sim {

enum class PlantKind {
    Discrete,    ///< x(k+1) = A_p x(k) + B_p [u(k - h_p) + M_d + d(k)] (MODEL.md section 2)
    Continuous,  ///< eq. (1) by RK4 at T/10, commands held over each sample, exact delay
    Nonlinear,   ///< rigid body with gyroscopic coupling and ZYX Euler kinematics, RK4 at T/10
};

constexpr PlantKind kPlantKinds[] = {PlantKind::Discrete, PlantKind::Continuous, PlantKind::Nonlinear};

/// The names study files and the command line use.
constexpr const char *plant_kind_name(PlantKind k) {
    return k == PlantKind::Discrete ? "discrete" : k == PlantKind::Continuous ? "continuous" : "nonlinear";
}
constexpr const char *discretization_name(Discretization d) { return d == Discretization::Euler ? "euler" : "zoh"; }

/// What the controller is configured with besides its model (MODEL.md sections 3 and 4).
template <typename Scalar>
struct ControllerSettings {
    using D = HeliDims<Scalar>;
    Mode mode = Mode::Proposed;
    typename D::MatUX K = D::MatUX::Zero();  ///< u = -K (chi - x_d(k+h)); A - B K Schur
    typename D::MatUX L = D::MatUX::Zero();  ///< observer gain; I - L B Schur
    int predictor_order = 0;                 ///< r
    Scalar omega0_rad_s = Scalar(0);         ///< [rad/s] predictor pole
    typename D::VecU u_min = no_input_limit<Scalar, 3>(false);  ///< [input units] trim included
    typename D::VecU u_max = no_input_limit<Scalar, 3>(true);   ///< [input units]
    bool feedforward = false;  ///< add u_ff(k+h) = B^+ (x_d(k+h+1) - A x_d(k+h)) (MODEL.md 3e)
    std::uint32_t max_dropouts = 0;  ///< [samples] consecutive dropouts the controller may bridge
    Scalar filter_pole = Scalar(0);  ///< [-] robustness filter on the eq. (29) correction, 0 <= p < 1 (0: none)
};

/// The simulated aircraft. It may differ from the controller's model in every field.
template <typename Scalar>
struct PlantSettings {
    PlantKind kind = PlantKind::Discrete;
    HeliParams<Scalar> heli{};  ///< its own helicopter (mass, inertia, C_mr, ...)
    Scalar delay_s = Scalar(0);  ///< [s] its true input delay; may be a fraction of a sample
    Discretization discretization = Discretization::Euler;  ///< of the discrete plant
    Scalar input_gain = Scalar(1);  ///< [-] factor on its input matrix (actuator effectiveness)
    Scalar servo_tau_s = Scalar(0);  ///< [s] first-order actuator lag, unmodelled by the controller (0: none)
};

/// How the loop bridges a sample without measurement: the controller's own model
/// (dpc_step_dropout), or the naive way, the last measurement repeated to dpc_step.
enum class DropoutHandling { Bridge, HoldLast };

constexpr const char *dropout_handling_name(DropoutHandling d) { return d == DropoutHandling::Bridge ? "bridge" : "hold"; }

/// What the controller measures: the true state plus white Gaussian noise, and the samples
/// at which no measurement arrives (dropouts). The figures of a run are computed on the true
/// state.
template <typename Scalar>
struct MeasurementSettings {
    static constexpr int kMaxGaps = 16;
    Scalar noise_angle_rad = Scalar(0);   ///< [rad] standard deviation on phi, theta, psi
    Scalar noise_rate_rad_s = Scalar(0);  ///< [rad/s] standard deviation on p, q, r
    std::uint64_t noise_seed = 1;         ///< the noise stream's seed (measurement_noise.hpp)
    int gap_count = 0;                    ///< dropout gaps in gap_start / gap_length
    long gap_start[kMaxGaps] = {};        ///< [samples] first sample of each gap
    long gap_length[kMaxGaps] = {};       ///< [samples] length of each gap
    DropoutHandling dropout_handling = DropoutHandling::Bridge;

    /// Does sample k fall in a gap?
    bool dropped(long k) const {
        for (int i = 0; i < gap_count; ++i)
            if (k >= gap_start[i] && k < gap_start[i] + gap_length[i]) return true;
        return false;
    }
};

/// x_d(k) = [phi theta psi p q r]: three angle signals [rad]; each rate [rad/s] is either
/// given or the angle's time derivative.
template <typename Scalar>
struct ReferenceSignals {
    Signal<Scalar> angle[3];
    Signal<Scalar> rate[3];
    bool rate_given[3] = {false, false, false};
};

/// d(k) per input channel [input units], matched (B_d = B).
template <typename Scalar>
struct DisturbanceSignals {
    Signal<Scalar> channel[3];
};

template <typename Scalar>
struct Study {
    Scalar sample_period_s = Scalar(0);  ///< [s] T, of controller and plant
    Scalar delay_s = Scalar(0);          ///< [s] h_c, the delay the controller compensates (h = h_c / T)
    HeliParams<Scalar> model{};          ///< the controller's helicopter model
    Discretization discretization = Discretization::Euler;  ///< of the controller's model
    ControllerSettings<Scalar> controller;
    PlantSettings<Scalar> plant;
    ReferenceSignals<Scalar> reference;
    DisturbanceSignals<Scalar> disturbance;
    MeasurementSettings<Scalar> measurement;
    long steps = 0;  ///< samples simulated, k = 0 .. steps - 1
};

/// The reference of a study as a function of the sample: x_d(k).
template <typename Scalar>
class Reference {
public:
    using VecX = typename HeliDims<Scalar>::VecX;
    Reference(const ReferenceSignals<Scalar> &signals, Scalar sample_period_s)
        : signals_(&signals), T_(sample_period_s) {}

    VecX at_sample(long k) const {
        VecX x_d;
        for (int a = 0; a < 3; ++a) {
            x_d(a) = signals_->angle[a].at_sample(k, T_);
            x_d(3 + a) = signals_->rate_given[a] ? signals_->rate[a].at_sample(k, T_)
                                                 : signals_->angle[a].rate_at_sample(k, T_);
        }
        return x_d;
    }

private:
    const ReferenceSignals<Scalar> *signals_;
    Scalar T_;
};

/// The disturbance of a study, d(k) and d(t). Holds its signals by value, so that a plant
/// can keep it.
template <typename Scalar>
class Disturbance {
public:
    using VecU = typename HeliDims<Scalar>::VecU;
    Disturbance() = default;
    Disturbance(const DisturbanceSignals<Scalar> &signals, Scalar sample_period_s)
        : signals_(signals), T_(sample_period_s) {}
    /// The same as constructing, without a temporary (the signals are a few KiB).
    void assign(const DisturbanceSignals<Scalar> &signals, Scalar sample_period_s) {
        signals_ = signals;
        T_ = sample_period_s;
    }

    VecU at_sample(long k) const {
        return VecU(signals_.channel[0].at_sample(k, T_), signals_.channel[1].at_sample(k, T_),
                    signals_.channel[2].at_sample(k, T_));
    }
    VecU at_time(Scalar t_s) const {
        return VecU(signals_.channel[0].at_time(t_s, T_), signals_.channel[1].at_time(t_s, T_),
                    signals_.channel[2].at_time(t_s, T_));
    }

private:
    DisturbanceSignals<Scalar> signals_{};
    Scalar T_ = Scalar(1);
};

}  // namespace dpc::sim
