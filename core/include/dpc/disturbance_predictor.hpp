// Exponentially stable disturbance predictor with a discrete Taylor series,
// eqs. (8)-(10), (21)-(22) / MODEL.md section 3b, run for all NU axes at once.
//
// Per axis i, with input xi(k) = dhat_i(k) and state xihat(k) in R^(r+1):
//   xihat_j(k+1) = xihat_j(k) + T xihat_{j+1}(k) + a_j T (xi(k) - xihat_0(k)),  xihat_{r+1} := 0
//   a_j = C(r+1, j+1) omega0^(j+1)                         (all eigenvalues of A_p: 1 - omega0 T)
//   Dhat_i(k) = dhat_i(k+h | k) = dhat_i(k) + C_p (xihat(k+1) - xihat(k)),  C_p[j] = T^j C(h, j+1)
//
// The order r is a runtime value up to the compile-time MaxOrder. A step computes and
// writes the r + 1 terms of the configured order only (a configuration, not data: the
// same operations at every step of a controller); the terms above r are never written, so
// they stay exactly zero as initial_state leaves them, and the cost of a step is that of
// its order.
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

    /// Prediction Dhat(k) = dhat(k+h|k) and the state for k+1, whose terms above the order
    /// are left as they are (zero). Returns the nonfinite_probe of the terms it wrote.
    /// Real-time: the fixed cost of the configured order.
    DPC_ALWAYS_INLINE Scalar update(const State &xihat, const VecU &xi, VecU &prediction, State &xihat_next) const {
        return update_from<0>(xihat, xi, prediction, xihat_next);
    }

    int order() const { return order_; }
    const Coeffs &gains_times_T() const { return gain_T_; }       ///< a_j T (zero above r)
    const Coeffs &horizon_coefficients() const { return horizon_; }  ///< C_p (zero above r)
    Scalar sample_period_s() const { return T_; }                    ///< [s] T

private:
    /// The update of order Order if that is the configured one, else of a higher one.
    template <int Order>
    DPC_ALWAYS_INLINE Scalar update_from(const State &xihat, const VecU &xi, VecU &prediction,
                                         State &xihat_next) const {
        if constexpr (Order < MaxOrder) {
            if (order_ != Order) return update_from<Order + 1>(xihat, xi, prediction, xihat_next);
        }
        return update_terms<Order + 1>(xihat, xi, prediction, xihat_next);
    }

    /// The terms j = 0 .. Terms-1, summed in that order. xihat_{Terms} is zero (the
    /// recursion's xihat_{r+1} := 0), so the last term has no T xihat_{j+1} part. Every
    /// coefficient and state value is read before the first write: the compiler cannot
    /// tell that xihat_next is not xihat, and would read them again after each store.
    template <int Terms>
    // cppcheck-suppress constParameter ; both are written through Eigen's operator(), which cppcheck does not parse
    DPC_ALWAYS_INLINE Scalar update_terms(const State &xihat, const VecU &xi, VecU &prediction,
                                          State &xihat_next) const {
        Scalar gain_T[Terms], horizon[Terms], now[NU][Terms], next[NU][Terms], predicted[NU];
        const Scalar T = T_;
        DPC_UNROLL
        for (int j = 0; j < Terms; ++j) {
            gain_T[j] = gain_T_(j);
            horizon[j] = horizon_(j);
        }
        DPC_UNROLL
        for (int i = 0; i < NU; ++i) {
            DPC_UNROLL
            for (int j = 0; j < Terms; ++j) now[i][j] = xihat(i, j);
        }
        DPC_UNROLL
        for (int i = 0; i < NU; ++i) {
            const Scalar innovation = xi(i) - now[i][0];
            predicted[i] = xi(i);
            DPC_UNROLL
            for (int j = 0; j < Terms; ++j) {
                Scalar delta = gain_T[j] * innovation;  // xihat_j(k+1) - xihat_j(k)
                if (j + 1 < Terms) delta += T * now[i][j + 1];
                predicted[i] += horizon[j] * delta;
                next[i][j] = now[i][j] + delta;
            }
        }
        Scalar probe = Scalar(0);
        DPC_UNROLL
        for (int i = 0; i < NU; ++i) {
            // cppcheck-suppress uninitvar ; predicted[i] is set at the top of axis i's loop above
            prediction(i) = predicted[i];
            DPC_UNROLL
            for (int j = 0; j < Terms; ++j) {
                xihat_next(i, j) = next[i][j];
                probe += Scalar(0) * next[i][j];
            }
        }
        return probe;
    }

    Scalar T_ = Scalar(0);
    int order_ = 0;
    Coeffs gain_T_ = Coeffs::Zero();
    Coeffs horizon_ = Coeffs::Zero();
};

}  // namespace dpc
