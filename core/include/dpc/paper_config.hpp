// The paper's Sec. IV controller settings (MODEL.md section 5) in one place: the C API's
// dpc_config_paper() and the host tools' double-precision runs both build from here.
#pragma once

#include "dpc/config_check.hpp"
#include "dpc/controller_params.hpp"
#include "dpc/discretize.hpp"
#include "dpc/heli_model.hpp"

namespace dpc {

template <typename Scalar>
struct PaperSettings {
    static constexpr Scalar sample_period_s = Scalar(0.01);  ///< [s] T
    static constexpr Scalar delay_s = Scalar(0.3);           ///< [s] h_c (h = h_c / T = 30 samples)
    static constexpr int predictor_order = 2;                ///< r
    static constexpr Scalar omega0_rad_s = Scalar(0.35);     ///< [rad/s]
    /// [s] how long a measurement dropout may be bridged by the model (not the paper's:
    /// ours; 50 samples at T = 0.01 s)
    static constexpr Scalar dropout_bridge_s = Scalar(0.5);
};

/// Table II: u = -K (chi - x_ref).
template <typename Scalar>
typename HeliDims<Scalar>::MatUX paper_feedback_gain() {
    typename HeliDims<Scalar>::MatUX K;
    K << Scalar(0.2), 0, 0, Scalar(0.4), 0, 0,  //
        0, Scalar(0.7), 0, 0, Scalar(0.8), 0,   //
        0, 0, Scalar(0.45), 0, 0, Scalar(1);
    return K;
}

/// Table II: disturbance-observer gain.
template <typename Scalar>
typename HeliDims<Scalar>::MatUX paper_observer_gain() {
    typename HeliDims<Scalar>::MatUX L;
    L << 0, 0, 0, 1, 0, 0,  //
        0, 0, 0, 0, 4, 0,   //
        0, 0, 0, 0, 0, 10;
    return L;
}

/// The paper's controller choices (Table II's gains, the predictor, proposed mode, no input
/// limits) into `out`; the model, T and h are not touched.
template <typename Scalar>
void paper_controller_choices(ControllerParams<Scalar, 6, 3> &out) {
    using S = PaperSettings<Scalar>;
    out.K = paper_feedback_gain<Scalar>();
    out.L = paper_observer_gain<Scalar>();
    out.predictor_order = S::predictor_order;
    out.omega0_rad_s = S::omega0_rad_s;
    out.mode = Mode::Proposed;
    out.u_min = no_input_limit<Scalar, 3>(false);
    out.u_max = no_input_limit<Scalar, 3>(true);
    out.max_dropouts = static_cast<std::uint32_t>(std::lround(S::dropout_bridge_s / S::sample_period_s));
    out.filter_pole = Scalar(0);  // the paper's raw correction
}

/// Controller parameters of Sec. IV for the helicopter `heli` (proposed mode, no limits,
/// no robustness filter).
/// Returns the model's status (BadModelParams etc.); `out` is complete only on Ok.
template <typename Scalar>
Status paper_controller_params(const HeliParams<Scalar> &heli, Discretization method,
                               ControllerParams<Scalar, 6, 3> &out) {
    using S = PaperSettings<Scalar>;
    typename HeliDims<Scalar>::MatXX A_c;
    typename HeliDims<Scalar>::MatXU B_c;
    const Status model = continuous_heli_model(heli, A_c, B_c);
    if (!ok(model)) return model;
    const Status s = discretize<Scalar, 6, 3>(A_c, B_c, S::sample_period_s, method, out.A, out.B);
    if (!ok(s)) return s;
    const Status delay = delay_steps_from_seconds(S::delay_s, S::sample_period_s, out.delay_steps);
    if (!ok(delay)) return delay;
    out.sample_period_s = S::sample_period_s;
    out.trim_input = trim_disturbance_input(heli);
    paper_controller_choices(out);
    return Status::Ok;
}

}  // namespace dpc
