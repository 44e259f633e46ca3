// The damping of a closed loop from its poles, the eigenvalues of the one-step matrix:
// the slowest mode (the spectral radius rho and its time constant -T / ln rho), and the
// least damped oscillatory mode, a pole z = e^{sT} with s = ln(z) / T and damping ratio
// zeta = -Re(s) / |s|.
//
// Which poles count as oscillatory modes: all but the real positive ones (a negative real
// pole alternates at Nyquist), with |z| >= e^{-1/2} (time
// constant at least two samples). Faster ones are gone within two samples, and their
// computed positions mean little: the loop's h-long shift registers carry poles at or near
// 0, which rounding scatters on a circle of radius about eps^(1/h) (0.29 at h = 30) at
// arbitrary angles.
#pragma once

#include <Eigen/Core>
#include <complex>

namespace dpc::design {

struct Damping {
    double spectral_radius = 0;     ///< [-] the slowest mode's |z|
    double time_constant_s = 0;     ///< [s] -T / ln rho (infinite at rho >= 1)
    double least_damping_ratio = 1;  ///< [-] over the oscillatory modes (1 if none)
    std::complex<double> least_damped_pole{0, 0};  ///< its z
    double least_damped_frequency_rad_s = 0;       ///< |Im s| of that pole
};

/// Smallest |z| of a pole that counts as an oscillatory mode.
constexpr double kOscillatoryPoleRadius = 0.6065306597126334;  // e^(-1/2)

Damping damping_of(const Eigen::MatrixXd &M, double sample_period_s);

/// The damping ratio of a discrete pole z (1 for z real positive, 0 on the unit circle).
double damping_ratio(std::complex<double> z, double sample_period_s);

}  // namespace dpc::design
