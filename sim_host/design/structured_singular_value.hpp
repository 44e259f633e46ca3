// The structured singular value of a 3x3 complex matrix for three independent complex
// scalar perturbations, Delta = diag(d1, d2, d3): mu(M) = 1 / min{ max|d_i| : det(I + Delta M) = 0 }.
//
// Upper bound: mu(M) <= min over D = diag(e^x1, e^x2, 1) > 0 of sigma_max(D M D^-1), and for
// three or fewer complex scalar blocks the bound equals mu (Doyle, "Analysis of feedback
// systems with structured uncertainties", IEE Proc. D, 1982). sigma_max(e^X M e^-X) is convex
// in x (Sezginer and Overton, Systems & Control Letters, 1990), so a descent finds the global
// minimum: gradient steps, d sigma / d x_i = sigma (|u_i|^2 - |v_i|^2) with u, v the top
// singular vectors, then a pattern search in eight directions that also works where the top
// singular value is repeated and the function has a kink.
//
// Lower bound and the worst perturbation: mu(M) = max over diagonal unitary Q of rho(Q M)
// (Doyle 1982), and for the maximizing Q with dominant eigenvalue lambda, Delta = -Q / lambda
// makes I + Delta M singular with |d_i| = 1 / |lambda|. The search over Q's two relative
// phases starts from the phases of -v_i / u_i, which are optimal where the top singular
// value of D M D^-1 is simple (N v = sigma u, |u_i| = |v_i| at the optimum), and a pattern
// search takes it the rest of the way where it is not. Where `lower` meets `upper`, both are
// mu, and the perturbation is the smallest that destabilizes.
#pragma once

#include <array>
#include <complex>

#include <Eigen/Core>

namespace dpc::design {

struct MuBound {
    double upper = 0;                          ///< min_D sigma_max(D M D^-1)
    double lower = 0;                          ///< rho(Q M) at the best Q found: 1 / |d_i| of `worst`
    Eigen::Vector2d log_scaling = Eigen::Vector2d::Zero();  ///< x1, x2 of the optimal D (x3 = 0)
    std::array<std::complex<double>, 3> worst{};           ///< d_i: det(I + diag(d) M) = 0, |d_i| = 1 / lower
};

/// mu of M for diag(d1, d2, d3), to rounding, started from the scaling `start` (the
/// neighbouring frequency's optimum is a good start).
MuBound mu_diagonal(const Eigen::Matrix<std::complex<double>, 3, 3> &M,
                    const Eigen::Vector2d &start = Eigen::Vector2d::Zero());

/// A cheap upper bound of mu for a frequency scan: three descent steps from `scaling`,
/// which is updated for the next frequency. At least mu; near it where D changes slowly.
double mu_upper_estimate(const Eigen::Matrix<std::complex<double>, 3, 3> &M, Eigen::Vector2d &scaling);

}  // namespace dpc::design
