// The spectral radius max |eig(M)|, the exact stability test of a discrete linear system
// (stable iff < 1). Eigenvalues only: Hessenberg reduction and the real Schur form
// (Francis double-shift QR) without accumulating the transformations.
#pragma once

#include <Eigen/Core>

namespace dpc::design {

double spectral_radius(const Eigen::MatrixXd &M);

/// The same for a fixed-size matrix (gains, observer, predictor checks).
template <int N>
double spectral_radius(const Eigen::Matrix<double, N, N> &M) {
    return spectral_radius(Eigen::MatrixXd(M));
}

}  // namespace dpc::design
