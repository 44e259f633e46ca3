#include "observer_design.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

namespace dpc::design {

std::string observer_gain_from_eigenvalues(const MatXU &B, const VecU &mu, MatUX &L) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(mu(i)) || !(std::fabs(mu(i)) < 1)) {
            std::ostringstream m;
            m << "observer eigenvalue " << i + 1 << " of I - L B must be finite with |mu| < 1, got " << mu(i);
            return m.str();
        }
    const MatUU B_rate = B.bottomRows<3>();
    const Eigen::FullPivLU<MatUU> lu(B_rate);
    if (!lu.isInvertible()) return "the rate rows of B are singular: no rate-only observer gain places I - L B";
    L.setZero();
    L.rightCols<3>() = (VecU::Ones() - mu).asDiagonal() * lu.inverse();
    return "";
}

std::string check_predictor(int order, double omega0_rad_s, double sample_period_s, int delay_steps) {
    std::ostringstream m;
    if (order < 0 || order > delay_steps - 2) {
        m << "predictor order r = " << order << " must satisfy 0 <= r <= h - 2 = " << delay_steps - 2;
        return m.str();
    }
    const double wT = omega0_rad_s * sample_period_s;
    if (!std::isfinite(wT) || !(wT > 0) || !(wT < 2)) {
        m << "predictor omega0 T = " << wT << " must satisfy 0 < omega0 T < 2";
        return m.str();
    }
    return "";
}

}  // namespace dpc::design
