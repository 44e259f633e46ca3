// Discretization of x' = A_c x + B_c u for a sample period T (MODEL.md section 2):
// the paper's forward Euler, and the exact zero-order hold as an option. Init-time code only.
#pragma once

#include <cmath>

#include "dpc/dims.hpp"
#include "dpc/finite.hpp"
#include "dpc/status.hpp"

namespace dpc {

enum class Discretization { Euler, ZeroOrderHold };

/// e^M for a small fixed-size matrix: scaling and squaring around a degree-12 Taylor
/// polynomial. After scaling, ||M / 2^s||_1 <= 1/4, where the truncation error is below
/// (1/4)^13 / 13! ~ 2e-18, so the result is exact to working precision for double and float.
/// Heap-free: only fixed-size temporaries. Returns false for non-finite input.
template <typename Scalar, int N>
bool matrix_exponential(const Eigen::Matrix<Scalar, N, N> &M, Eigen::Matrix<Scalar, N, N> &E) {
    using Mat = Eigen::Matrix<Scalar, N, N>;
    if (!all_finite(M)) return false;
    const Scalar norm1 = M.cwiseAbs().colwise().sum().maxCoeff();
    int squarings = 0;
    Scalar scale = Scalar(1);
    while (norm1 * scale > Scalar(0.25) && squarings < 1000) {
        scale *= Scalar(0.5);
        ++squarings;
    }
    const Mat X = M * scale;
    constexpr int degree = 12;
    E = Mat::Identity();  // Horner: I + X (I + X/2 (I + X/3 (...)))
    for (int j = degree; j >= 1; --j) E = (Mat::Identity() + X.lazyProduct(E) / Scalar(j)).eval();
    for (int i = 0; i < squarings; ++i) E = E.lazyProduct(E).eval();
    return all_finite(E);
}

/// A, B of x(k+1) = A x(k) + B u(k) from A_c, B_c (MODEL.md section 2, eq. (4)).
template <typename Scalar, int NX, int NU>
Status discretize(const Eigen::Matrix<Scalar, NX, NX> &A_c, const Eigen::Matrix<Scalar, NX, NU> &B_c,
                  Scalar sample_period_s, Discretization method, Eigen::Matrix<Scalar, NX, NX> &A,
                  Eigen::Matrix<Scalar, NX, NU> &B) {
    if (!std::isfinite(sample_period_s) || !(sample_period_s > 0)) return Status::BadSamplePeriod;
    if (!all_finite(A_c) || !all_finite(B_c)) return Status::NonFiniteConfig;
    if (method == Discretization::Euler) {
        A = Eigen::Matrix<Scalar, NX, NX>::Identity() + A_c * sample_period_s;
        B = B_c * sample_period_s;
        return all_finite(A) && all_finite(B) ? Status::Ok : Status::PrecomputeOverflow;
    }
    // e^([[A_c, B_c], [0, 0]] T) = [[A, B], [0, I]]: the exact ZOH response over one sample.
    constexpr int NA = NX + NU;
    Eigen::Matrix<Scalar, NA, NA> M = Eigen::Matrix<Scalar, NA, NA>::Zero();
    M.template topLeftCorner<NX, NX>() = A_c * sample_period_s;
    M.template topRightCorner<NX, NU>() = B_c * sample_period_s;
    Eigen::Matrix<Scalar, NA, NA> E;
    if (!matrix_exponential(M, E)) return Status::PrecomputeOverflow;
    A = E.template topLeftCorner<NX, NX>();
    B = E.template topRightCorner<NX, NU>();
    return Status::Ok;
}

}  // namespace dpc
