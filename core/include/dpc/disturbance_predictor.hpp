// Exponentially stable disturbance predictor with a discrete Taylor series,
// eqs. (8)-(10), (21)-(22) / MODEL.md section 3b, run for all NU axes at once.
//
// Per axis i, with input xi(k) = dhat_i(k) and state xihat(k) in R^(r+1):
//   xihat_j(k+1) = xihat_j(k) + T xihat_{j+1}(k) + a_j T (xi(k) - xihat_0(k)),  xihat_{r+1} := 0
//   a_j = C(r+1, j+1) omega0^(j+1)                         (all eigenvalues of A_p: 1 - omega0 T)
//   Dhat_i(k) = dhat_i(k+h | k) = dhat_i(k) + C_p (xihat(k+1) - xihat(k)),  C_p[j] = T^j C(h, j+1)
//
// The order r is a runtime value up to the compile-time MaxOrder. Columns above r carry
// zero coefficients and stay exactly zero, so the result equals an order-r predictor bit
// for bit while the cost is always that of MaxOrder: the step's operation count does not
// depend on the configuration.
#pragma once

#include "dpc/compiler.hpp"
#include "dpc/dims.hpp"

namespace dpc {

/// C(n, k) in floating point, exact while the result is representable.
template <typename Scalar>
constexpr Scalar binomial(int n, int k) {
    Scalar c = Scalar(1);
    for (int i = 1; i <= k; ++i) c = c * Scalar(n - k + i) / Scalar(i);
    return c;
}

template <typename Scalar, int NU, int MaxOrder>
class DisturbancePredictor {
    static_assert(MaxOrder >= 0, "predictor order must be >= 0");

public:
    static constexpr int kTerms = MaxOrder + 1;
    using VecU = Eigen::Matrix<Scalar, NU, 1>;
    using Coeffs = Eigen::Matrix<Scalar, kTerms, 1>;
    using State = Eigen::Matrix<Scalar, NU, kTerms>;  ///< row i: xihat of axis i

    /// Init-time. Preconditions (the configuration checks): 0 <= order <= MaxOrder,
    /// order <= h - 2 where the predictor is used, 0 < omega0 T < 2.
    void configure(Scalar sample_period_s, int delay_steps, int order, Scalar omega0_rad_s) {
        T_ = sample_period_s;
        order_ = order;
        Scalar omega_power = Scalar(1), T_power = Scalar(1);
        for (int j = 0; j < kTerms; ++j) {
            omega_power *= omega0_rad_s;
            const bool used = j <= order;
            gain_T_(j) = used ? binomial<Scalar>(order + 1, j + 1) * omega_power * sample_period_s : Scalar(0);
            horizon_(j) = used ? T_power * binomial<Scalar>(delay_steps, j + 1) : Scalar(0);
            T_power *= sample_period_s;
        }
    }

    /// xihat(0) = [xi(0), 0, ..., 0] per axis.
    static State initial_state(const VecU &xi0 = VecU::Zero()) {
        State s = State::Zero();
        s.col(0) = xi0;
        return s;
    }

    /// Prediction Dhat(k) = dhat(k+h|k) and the state for k+1. Real-time: fixed cost.
    /// The terms j = 0, 1, ... are summed in that order, so padded terms add exact zeros
    /// at the end and a padded predictor gives the bits of an unpadded one.
    // cppcheck-suppress constParameter ; both are written through Eigen's operator(), which cppcheck does not parse
    DPC_ALWAYS_INLINE void update(const State &xihat, const VecU &xi, VecU &prediction, State &xihat_next) const {
        DPC_UNROLL
        for (int i = 0; i < NU; ++i) {
            const Scalar innovation = xi(i) - xihat(i, 0);
            Scalar predicted = xi(i);
            DPC_UNROLL
            for (int j = 0; j < kTerms; ++j) {
                Scalar delta = gain_T_(j) * innovation;  // xihat_j(k+1) - xihat_j(k)
                if (j + 1 < kTerms) delta += T_ * xihat(i, j + 1);
                predicted += horizon_(j) * delta;
                xihat_next(i, j) = xihat(i, j) + delta;
            }
            prediction(i) = predicted;
        }
    }

    const Coeffs &gains_times_T() const { return gain_T_; }       ///< a_j T (zero above r)
    const Coeffs &horizon_coefficients() const { return horizon_; }  ///< C_p (zero above r)
    int order() const { return order_; }                             ///< r
    Scalar sample_period_s() const { return T_; }                    ///< [s] T

private:
    Scalar T_ = Scalar(0);
    Coeffs gain_T_ = Coeffs::Zero();
    Coeffs horizon_ = Coeffs::Zero();
    int order_ = 0;
};

}  // namespace dpc
