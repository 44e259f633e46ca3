// Validation of a controller configuration, done in full before anything is written, so
// that a rejected configuration leaves an existing controller as it was. Init-time only.
//
// Checks run in this order and the first failure is returned:
//   T, delay range, mode, predictor order, omega0, filter pole, finiteness of A B K L M_d, input limits,
//   A - B K Schur, I - L B Schur, finiteness of A^h, every A^i B, their sum, L (A - I),
//   L B and the predictor's coefficients, and last, where the constant-time horizon is built
//   (delay_predictor.hpp) and the mode predicts, the horizon's rounding amplification.
#pragma once

#include <cmath>
#include <limits>

#include "dpc/controller_params.hpp"
#include "dpc/delay_predictor.hpp"
#include "dpc/disturbance_predictor.hpp"
#include "dpc/finite.hpp"
#include "dpc/horizon_powers.hpp"
#include "dpc/schur.hpp"
#include "dpc/status.hpp"

namespace dpc {

/// h = h_c / T as a whole number of samples. The quotient must be whole within 1e-9
/// relative (MODEL.md section 2), or within 8 roundings of Scalar where Scalar is coarser
/// (0.3f / 0.01f is 30.0000019 in float, and means 30).
template <typename Scalar>
Status delay_steps_from_seconds(Scalar delay_s, Scalar sample_period_s, int &delay_steps) {
    if (!std::isfinite(sample_period_s) || !(sample_period_s > 0)) return Status::BadSamplePeriod;
    if (!std::isfinite(delay_s) || !(delay_s > 0)) return Status::DelayOutOfRange;
    const Scalar ratio = delay_s / sample_period_s;
    if (!(ratio < Scalar(std::numeric_limits<int>::max()))) return Status::DelayOutOfRange;
    const Scalar nearest = std::round(ratio);
    if (nearest < Scalar(1)) return Status::DelayOutOfRange;  // shorter than half a sample
    const Scalar eps8 = Scalar(8) * std::numeric_limits<Scalar>::epsilon();
    const Scalar tolerance = (eps8 > Scalar(1e-9) ? eps8 : Scalar(1e-9)) * nearest;
    if (!(std::fabs(ratio - nearest) <= tolerance)) return Status::DelayNotWhole;
    delay_steps = static_cast<int>(nearest);
    return Status::Ok;
}

/// Are A^h, every A^i B (i < h) and their sum all finite? (Formed as the horizon forms them.)
template <typename Scalar, int NX, int NU>
bool horizon_powers_finite(const Eigen::Matrix<Scalar, NX, NX> &A, const Eigen::Matrix<Scalar, NX, NU> &B,
                           int delay_steps) {
    Eigen::Matrix<Scalar, NX, NU> sum = Eigen::Matrix<Scalar, NX, NU>::Zero();
    bool finite = true;
    walk_input_powers(A, B, delay_steps, [&](int, const Eigen::Matrix<Scalar, NX, NU> &A_i_B) {
        finite = finite && all_finite(A_i_B);
        sum += A_i_B;
    });
    return finite && all_finite(state_power(A, delay_steps)) && all_finite(sum);
}

template <typename Scalar, int NU>
bool input_limits_valid(const Eigen::Matrix<Scalar, NU, 1> &u_min, const Eigen::Matrix<Scalar, NU, 1> &u_max) {
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    for (int i = 0; i < NU; ++i) {
        const Scalar lo = u_min(i), hi = u_max(i);
        if (std::isnan(lo) || std::isnan(hi) || lo == inf || hi == -inf || !(lo <= hi)) return false;
    }
    return true;
}

template <int Capacity, int MaxOrder, typename Scalar, int NX, int NU>
Status check_params(const ControllerParams<Scalar, NX, NU> &p) {
    using MatXX = Eigen::Matrix<Scalar, NX, NX>;
    using MatUU = Eigen::Matrix<Scalar, NU, NU>;
    const Scalar T = p.sample_period_s;
    if (!std::isfinite(T) || !(T > 0)) return Status::BadSamplePeriod;
    if (p.delay_steps < 1 || p.delay_steps > Capacity) return Status::DelayOutOfRange;
    if (!is_valid_mode(static_cast<int>(p.mode))) return Status::BadMode;
    if (p.predictor_order < 0 || p.predictor_order > MaxOrder) return Status::OrderOutOfRange;
    // The Taylor remainder needs r <= h - 2 (eq. (15)); only the proposed mode predicts.
    if (predicts_disturbance(p.mode) && p.predictor_order > p.delay_steps - 2)
        return Status::OrderOutOfRange;
    const Scalar w0 = p.omega0_rad_s;
    if (!std::isfinite(w0) || !(w0 > 0) || !(w0 * T < Scalar(2))) return Status::BadOmega0;
    const Scalar pole = p.filter_pole;  // the filter's own pole: stable and not an integrator
    if (!std::isfinite(pole) || !(pole >= Scalar(0)) || !(pole < Scalar(1))) return Status::BadFilterPole;
    if (!all_finite(p.A) || !all_finite(p.B) || !all_finite(p.K) || !all_finite(p.L) || !all_finite(p.trim_input))
        return Status::NonFiniteConfig;
    if (!input_limits_valid<Scalar, NU>(p.u_min, p.u_max)) return Status::BadInputLimits;
    if (!is_schur_stable<Scalar, NX>(MatXX(p.A - p.B * p.K))) return Status::ClosedLoopNotSchur;
    if (!is_schur_stable<Scalar, NU>(MatUU(MatUU::Identity() - p.L * p.B))) return Status::ObserverNotSchur;
    if (!horizon_powers_finite<Scalar, NX, NU>(p.A, p.B, p.delay_steps)) return Status::PrecomputeOverflow;
    // The other constants a step multiplies with: the observer's products and the
    // predictor's a_j T and C_p (huge T or omega0 can overflow them).
    const Eigen::Matrix<Scalar, NU, NX> L_A_minus_I = p.L * (p.A - MatXX::Identity());
    const MatUU L_B = p.L * p.B;
    DisturbancePredictor<Scalar, NU, MaxOrder> predictor;
    predictor.configure(T, p.delay_steps, p.predictor_order, w0);
    if (!all_finite(L_A_minus_I) || !all_finite(L_B) || !all_finite(predictor.gains_times_T()) ||
        !all_finite(predictor.horizon_coefficients()))
        return Status::PrecomputeOverflow;
    if (kConstantTimeHorizon && predicts_state(p.mode) &&
        !(static_cast<double>(horizon_amplification<Scalar, NX>(p.A, p.delay_steps)) <= kMaxHorizonAmplification))
        return Status::HorizonAmplification;
    return Status::Ok;
}

}  // namespace dpc
