// The controller of a study, derived: its configuration (the model discretized, h = h_c / T,
// the gains and settings), as the core's ControllerParams in any precision or as the C
// API's dpc_config_t, and the optional reference feedforward. Computed in the output
// precision from the study's values cast to it, exactly as dpc_heli_model() does for the
// float library.
#pragma once

#include "dpc/c_config.hpp"
#include "dpc/config_check.hpp"
#include "dpc/feedforward.hpp"
#include "sim/study.hpp"

namespace dpc::sim {

template <typename Out, typename In>
HeliParams<Out> cast_heli(const HeliParams<In> &p) {
    return HeliParams<Out>{Out(p.Ixx),        Out(p.Iyy),   Out(p.Izz),   Out(p.Ixz),      Out(p.K_beta),
                           Out(p.I_beta),     Out(p.gamma_beta), Out(p.S_beta), Out(p.h_R), Out(p.l_T),
                           Out(p.n_blades),   Out(p.mass),  Out(p.gravity), Out(p.C_mr)};
}

/// The discrete model x(k+1) = A x(k) + B [u + M_d + d] of helicopter `heli`.
template <typename Scalar>
Status discrete_heli_model(const HeliParams<Scalar> &heli, Scalar sample_period_s, Discretization method,
                           typename HeliDims<Scalar>::MatXX &A, typename HeliDims<Scalar>::MatXU &B) {
    typename HeliDims<Scalar>::MatXX A_c;
    typename HeliDims<Scalar>::MatXU B_c;
    const Status model = continuous_heli_model(heli, A_c, B_c);
    if (!ok(model)) return model;
    return discretize<Scalar, 6, 3>(A_c, B_c, sample_period_s, method, A, B);
}

/// [samples] h of the study's controller; DelayOutOfRange / DelayNotWhole as dpc_delay_steps.
template <typename Out, typename In>
Status study_delay_steps(const Study<In> &s, int &delay_steps) {
    return delay_steps_from_seconds(Out(s.delay_s), Out(s.sample_period_s), delay_steps);
}

/// The controller configuration of study `s` in precision Out. The model's status on a
/// rejected helicopter or discretization; the delay's on a bad h_c. The result is what
/// Controller::init validates (gains, order, omega0, limits are checked there).
template <typename Out, typename In>
Status study_controller_params(const Study<In> &s, ControllerParams<Out, 6, 3> &p) {
    const Out T = Out(s.sample_period_s);
    const HeliParams<Out> model = cast_heli<Out>(s.model);
    const Status m = discrete_heli_model(model, T, s.discretization, p.A, p.B);
    if (!ok(m)) return m;
    const Status h = study_delay_steps<Out>(s, p.delay_steps);
    if (!ok(h)) return h;
    p.sample_period_s = T;
    p.K = s.controller.K.template cast<Out>();
    p.L = s.controller.L.template cast<Out>();
    p.trim_input = trim_disturbance_input(model);
    p.predictor_order = s.controller.predictor_order;
    p.omega0_rad_s = Out(s.controller.omega0_rad_s);
    p.mode = s.controller.mode;
    p.u_min = s.controller.u_min.template cast<Out>();
    p.u_max = s.controller.u_max.template cast<Out>();
    p.max_dropouts = s.controller.max_dropouts;
    p.filter_pole = Out(s.controller.filter_pole);
    return Status::Ok;
}

/// The same for libdpc: a dpc_config_t ready for dpc_init. Besides the above, a delay or an
/// order that does not fit the C fields is DelayOutOfRange / OrderOutOfRange.
template <typename In>
Status study_controller_config(const Study<In> &s, dpc_config_t &cfg) {
    CParams p;
    const Status st = study_controller_params<float>(s, p);
    if (!ok(st)) return st;
    if (p.delay_steps > 65535) return Status::DelayOutOfRange;
    if (p.predictor_order < 0 || p.predictor_order > 255) return Status::OrderOutOfRange;
    if (p.max_dropouts > 65535u) return Status::DropoutLimit;
    cfg = config_from_params(p);
    return Status::Ok;
}

/// [samples] The reference lead of the study's controller (dpc::reference_lead); 0 if the
/// delay is invalid (the controller's init rejects such a study anyway).
template <typename In>
long study_reference_lead(const Study<In> &s) {
    int h = 0;
    return ok(study_delay_steps<In>(s, h)) ? reference_lead(s.controller.mode, h) : 0;
}

}  // namespace dpc::sim
