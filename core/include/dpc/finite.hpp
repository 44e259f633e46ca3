// Finiteness tests without branches per element: 0 * v is +-0 for every finite v and NaN
// for NaN or +-Inf, so a sum of such products is exactly zero if and only if every value
// was finite. One multiply-add per value, the same work for every input.
#pragma once

#include <Eigen/Core>

#include "dpc/compiler.hpp"

#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "dpc relies on IEEE NaN and Inf (its input checks): do not build it with -ffast-math or -ffinite-math-only"
#endif

namespace dpc {

/// +-0 if every coefficient of m is finite, NaN otherwise. Sum several and test == 0.
template <typename Derived>
DPC_ALWAYS_INLINE typename Derived::Scalar nonfinite_probe(const Eigen::DenseBase<Derived> &m) {
    using Scalar = typename Derived::Scalar;
    constexpr int rows = Derived::RowsAtCompileTime, cols = Derived::ColsAtCompileTime;
    static_assert(rows > 0 && cols > 0, "fixed-size objects only");
    Scalar probe = Scalar(0);
    DPC_UNROLL
    for (int j = 0; j < cols; ++j) {
        DPC_UNROLL
        for (int i = 0; i < rows; ++i) probe += Scalar(0) * m(i, j);
    }
    return probe;
}

/// Init-time: whether every coefficient of m is finite. A plain loop, not the step's
/// unrolled probe: configuration checks are not real-time, and unrolled they would be most of
/// the configuration code's size.
template <typename Derived>
bool all_finite(const Eigen::DenseBase<Derived> &m) {
    using Scalar = typename Derived::Scalar;
    Scalar probe = Scalar(0);
    for (Eigen::Index j = 0; j < m.cols(); ++j)
        for (Eigen::Index i = 0; i < m.rows(); ++i) probe += Scalar(0) * m(i, j);
    return probe == Scalar(0);
}

}  // namespace dpc
