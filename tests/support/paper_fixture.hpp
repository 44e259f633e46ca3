// Shared test fixtures: the paper study and its controller in double, and small helpers.
// The model itself is checked against MODEL.md's numbers in test_heli_model.cpp, so the
// other tests may build on it.
#pragma once

#include <cmath>

#include "dpc/controller.hpp"
#include "dpc/dpc.h"
#include "sim/paper_study.hpp"
#include "sim/study_controller.hpp"

namespace dpc::test {

using D = HeliDims<double>;
using VecX = D::VecX;
using VecU = D::VecU;
using MatXX = D::MatXX;
using MatXU = D::MatXU;
using ParamsD = ControllerParams<double, 6, 3>;

template <int Capacity = DPC_MAX_DELAY, int MaxOrder = DPC_MAX_ORDER>
using ControllerD = Controller<double, 6, 3, Capacity, MaxOrder>;

/// The paper study (MODEL.md section 5), built once.
inline const sim::Study<double> &paper_study() {
    static const sim::Study<double> study = sim::paper_study<double>();
    return study;
}
inline sim::Reference<double> paper_reference() { return {paper_study().reference, paper_study().sample_period_s}; }
inline sim::Disturbance<double> paper_disturbance() {
    return {paper_study().disturbance, paper_study().sample_period_s};
}

/// The paper study's controller in `mode`, with the trim C_mr.
inline ParamsD paper_params(Mode mode = Mode::Proposed, double counter_torque_N_m = 3.8) {
    sim::Study<double> s = paper_study();
    s.controller.mode = mode;
    s.model.C_mr = counter_torque_N_m;
    ParamsD p;
    sim::study_controller_params<double>(s, p);
    return p;
}

/// Largest absolute difference of two fixed-size objects.
template <typename A, typename B>
double max_abs_diff(const A &a, const B &b) {
    return (a - b).cwiseAbs().maxCoeff();
}

/// A deterministic, non-trivial sequence in [-1, 1] (no <random>: identical everywhere).
inline double wobble(long k, int channel) {
    return std::sin(0.37 * static_cast<double>(k) + 1.3 * channel) * std::cos(0.011 * static_cast<double>(k * (channel + 1)));
}

}  // namespace dpc::test
