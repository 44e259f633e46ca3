// Schur-stability test without an eigenvalue solver (small flash, no heap, deterministic).
// rho(M) < 1 if and only if ||M^k|| < 1 for some k; squaring reaches k = 2^j cheaply.
// Init-time code only.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace dpc {

/// Squarings tried: powers up to M^(2^40) (about 1e12 samples) are examined, so any
/// spectral radius below 1 - 1e-11 is recognized. In exact arithmetic a matrix with
/// rho >= 1 never passes; in floating point the rounding of the powers decides within a
/// few ulp of 1 (in float, rho up to about 1 + 2e-7 has been seen to pass).
constexpr int kSchurMaxSquarings = 40;

template <typename Scalar, int N>
bool is_schur_stable(const Eigen::Matrix<Scalar, N, N> &M) {
    Eigen::Matrix<Scalar, N, N> P = M;
    for (int j = 0; j <= kSchurMaxSquarings; ++j) {
        const Scalar inf_norm = P.cwiseAbs().rowwise().sum().maxCoeff();
        if (!std::isfinite(inf_norm)) return false;  // NaN input, or powers that overflowed
        if (inf_norm < Scalar(1)) return true;
        P = P.lazyProduct(P).eval();  // coefficient-based: no GEMM path, no heap fallback
    }
    return false;
}

}  // namespace dpc
