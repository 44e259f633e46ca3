#include "design_build.hpp"

#include "dpc/dpc.h"
#include "observer_design.hpp"
#include "sim/study_controller.hpp"

namespace dpc::design {

namespace {

/// The key a rejected configuration's status points at, and whether the design made it.
std::string culprit(Status s, const DesignFile &f) {
    switch (s) {
    case Status::OrderOutOfRange: return "controller.predictor_order";
    case Status::BadOmega0: return "controller.omega0_rad_s";
    case Status::BadFilterPole: return "controller.filter_pole";
    case Status::ClosedLoopNotSchur: return f.lqr ? "design.lqr" : "controller.K";
    case Status::ObserverNotSchur: return f.place_observer ? "design.observer_eigenvalues" : "controller.L";
    case Status::BadInputLimits: return "controller.u_min";
    case Status::DelayOutOfRange:
    case Status::DelayNotWhole: return "delay_s";
    case Status::BadSamplePeriod: return "sample_period_s";
    case Status::BadModelParams: return "model.heli";
    default: return "controller";
    }
}

/// The predictor rule, r <= h - 2 and 0 < omega0 T < 2, checked in every mode (the core checks
/// the order only in the modes that predict), named by the file key at fault.
std::string predictor_error(const DesignFile &f, const Design &d) {
    const std::string why = check_predictor(d.predictor_order, d.omega0_rad_s, d.sample_period_s, d.delay_steps);
    if (why.empty()) return "";
    const bool order = d.predictor_order < 0 || d.predictor_order > d.delay_steps - 2;
    return f.path + ": " + (order ? "controller.predictor_order" : "controller.omega0_rad_s") + ": " + why;
}

/// What dpc_init says of the float configuration the header would carry.
std::string init_error(const DesignFile &f) {
    dpc_config_t cfg;
    const Status derived = sim::study_controller_config(f.study.study, cfg);
    if (!ok(derived)) return f.path + ": " + culprit(derived, f) + ": " + status_string(derived);
    static dpc_t controller;  // a few hundred KiB at most: not on the stack
    const dpc_status_t st = dpc_init(&controller, &cfg);
    if (st == DPC_OK) return "";
    return f.path + ": " + culprit(static_cast<Status>(st), f) + ": dpc_init rejects the configuration: " +
           dpc_status_str(st);
}

}  // namespace

std::string study_design(const DesignFile &f, Design &out) {
    const Status st = sim::study_controller_params<double>(f.study.study, out);
    if (!ok(st)) return f.path + ": " + culprit(st, f) + ": " + status_string(st);
    const std::string predictor = predictor_error(f, out);
    if (!predictor.empty()) return predictor;
    return init_error(f);
}

std::string build_design(DesignFile &f, BuiltDesign &out) {
    Design model;
    const Status st = sim::study_controller_params<double>(f.study.study, model);
    if (!ok(st)) return f.path + ": " + culprit(st, f) + ": " + status_string(st);
    if (f.lqr) {
        out.riccati = design_lqr(model.A, model.B, f.weights.Q, f.weights.R);
        if (!out.riccati.error.empty()) return f.path + ": design.lqr: " + out.riccati.error;
        out.riccati_check = solve_dare_newton(model.A, model.B, f.weights.Q, f.weights.R, out.riccati.K);
        f.study.study.controller.K = out.riccati.K;
    }
    if (f.place_observer) {
        MatUX L;
        const std::string why = observer_gain_from_eigenvalues(model.B, f.observer_eigenvalues, L);
        if (!why.empty()) return f.path + ": design.observer_eigenvalues: " + why;
        f.study.study.controller.L = L;
    }
    return study_design(f, out.design);
}

}  // namespace dpc::design
