// Typedef family for one controller dimensioning. Every core header names its matrices
// through this, so that a signature reads in the paper's terms (VecX, MatXU) and the
// dimensions stay compile-time constants: Eigen then unrolls the small products and never
// reaches for the heap.
#pragma once

#include <Eigen/Core>

namespace dpc {

template <typename Scalar_, int NX_, int NU_>
struct Dims {
    static_assert(NX_ > 0 && NU_ > 0, "dimensions must be positive");
    using Scalar = Scalar_;
    static constexpr int NX = NX_;  ///< state dimension (2n for the helicopter)
    static constexpr int NU = NU_;  ///< input dimension (n)

    using VecX = Eigen::Matrix<Scalar, NX, 1>;
    using VecU = Eigen::Matrix<Scalar, NU, 1>;
    using MatXX = Eigen::Matrix<Scalar, NX, NX>;
    using MatXU = Eigen::Matrix<Scalar, NX, NU>;
    using MatUX = Eigen::Matrix<Scalar, NU, NX>;
    using MatUU = Eigen::Matrix<Scalar, NU, NU>;
};

/// The helicopter attitude problem of the paper: x = [phi theta psi p q r], u = [u1 u2 u3].
template <typename Scalar>
using HeliDims = Dims<Scalar, 6, 3>;

}  // namespace dpc
