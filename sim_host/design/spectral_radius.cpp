#include "spectral_radius.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace dpc::design {

double spectral_radius(const Eigen::MatrixXd &M) {
    if (M.size() == 0) return 0;
    if (!M.allFinite()) return std::numeric_limits<double>::infinity();
    const Eigen::RealSchur<Eigen::MatrixXd> schur(M, /*computeU=*/false);
    if (schur.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
    // T is quasi-triangular: 1x1 blocks are real eigenvalues, 2x2 blocks (normally) a
    // complex pair, of modulus sqrt(det).
    const Eigen::MatrixXd &T = schur.matrixT();
    const Eigen::Index n = T.rows();
    double rho = 0;
    for (Eigen::Index i = 0; i < n;) {
        if (i + 1 < n && T(i + 1, i) != 0.0) {
            const double half_trace = 0.5 * (T(i, i) + T(i + 1, i + 1));
            const double det = T(i, i) * T(i + 1, i + 1) - T(i, i + 1) * T(i + 1, i);
            const double disc = half_trace * half_trace - det;
            rho = std::max(rho, disc < 0 ? std::sqrt(det) : std::fabs(half_trace) + std::sqrt(disc));
            i += 2;
        } else {
            rho = std::max(rho, std::fabs(T(i, i)));
            ++i;
        }
    }
    return rho;
}

}  // namespace dpc::design
