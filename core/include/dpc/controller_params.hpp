// Everything a controller is configured with. Plain data owned by the caller; the
// controller copies what it needs at init and never refers back to it.
#pragma once

#include <cstdint>
#include <limits>

#include "dpc/dims.hpp"
#include "dpc/mode.hpp"

namespace dpc {

template <typename Scalar, int NX, int NU>
struct ControllerParams {
    using D = Dims<Scalar, NX, NU>;

    Scalar sample_period_s = Scalar(0);    ///< [s] T
    int delay_steps = 0;                   ///< [samples] h = h_c / T, 1 <= h <= capacity
    typename D::MatXX A;                   ///< discrete state matrix
    typename D::MatXU B;                   ///< discrete input matrix (B_d = B: matched disturbance)
    typename D::MatUX K;                   ///< state feedback, u = -K (chi - x_ref); A - B K Schur
    typename D::MatUX L;                   ///< observer gain; I - L B Schur
    typename D::VecU trim_input;           ///< [input units] M_d, the known constant disturbance
    int predictor_order = 0;               ///< r, 0 <= r <= min(h - 2, MaxOrder)
    Scalar omega0_rad_s = Scalar(0);       ///< [rad/s] predictor pole: eig(A_p) = 1 - omega0 T
    Mode mode = Mode::Proposed;
    typename D::VecU u_min;                ///< [input units] lower limits, -Inf for none
    typename D::VecU u_max;                ///< [input units] upper limits, +Inf for none
    std::uint32_t max_dropouts = 0;        ///< [samples] consecutive samples step_dropout may bridge
    /// [-] pole p of the robustness filter on the eq. (29) correction, 0 <= p < 1:
    /// e_f(k) = p e_f(k-1) + (1 - p) (x(k) - xp(k-h)), chi = xp + e_f. 0 is the paper's raw
    /// correction. Our extension (the filtered Smith predictor), not the paper's.
    Scalar filter_pole = Scalar(0);
};

/// Limits that never bind.
template <typename Scalar, int NU>
Eigen::Matrix<Scalar, NU, 1> no_input_limit(bool upper) {
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    return Eigen::Matrix<Scalar, NU, 1>::Constant(upper ? inf : -inf);
}

}  // namespace dpc
