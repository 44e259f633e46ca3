#include "damping.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace dpc::design {

double damping_ratio(std::complex<double> z, double sample_period_s) {
    const std::complex<double> s = std::log(z) / sample_period_s;
    const double magnitude = std::abs(s);
    return magnitude > 0 ? -s.real() / magnitude : 1;
}

Damping damping_of(const Eigen::MatrixXd &M, double T) {
    Damping d;
    if (M.size() == 0) return d;
    const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues();
    for (Eigen::Index i = 0; i < poles.size(); ++i) {
        const std::complex<double> z = poles(i);
        d.spectral_radius = std::max(d.spectral_radius, std::abs(z));
        const bool aperiodic = z.imag() == 0 && z.real() >= 0;  // a negative real pole alternates
        if (aperiodic || std::abs(z) < kOscillatoryPoleRadius) continue;
        const double zeta = damping_ratio(z, T);
        if (zeta < d.least_damping_ratio) {
            d.least_damping_ratio = zeta;
            d.least_damped_pole = z;
            d.least_damped_frequency_rad_s = std::fabs(std::log(z).imag()) / T;
        }
    }
    d.time_constant_s = d.spectral_radius < 1 ? -T / std::log(d.spectral_radius) : std::numeric_limits<double>::infinity();
    return d;
}

}  // namespace dpc::design
