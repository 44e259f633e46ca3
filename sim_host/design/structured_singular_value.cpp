#include "structured_singular_value.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>

namespace dpc::design {

namespace {

using Complex = std::complex<double>;
using Mat3c = Eigen::Matrix<Complex, 3, 3>;
using Vec3c = Eigen::Matrix<Complex, 3, 1>;

struct Scaled {
    double sigma = 0;  ///< sigma_max(D M D^-1)
    Vec3c u, v;        ///< its left and right singular vectors
};

Scaled scaled(const Mat3c &M, const Eigen::Vector2d &x) {
    const Eigen::Vector3d e(std::exp(x(0)), std::exp(x(1)), 1.0);
    const Mat3c N = e.asDiagonal() * M * e.cwiseInverse().asDiagonal();
    const Eigen::JacobiSVD<Mat3c> svd(N, Eigen::ComputeFullU | Eigen::ComputeFullV);
    return {svd.singularValues()(0), svd.matrixU().col(0), svd.matrixV().col(0)};
}

/// Gradient of sigma / sigma over x1, x2 (valid where the top singular value is simple).
Eigen::Vector2d relative_gradient(const Scaled &s) {
    return {std::norm(s.u(0)) - std::norm(s.v(0)), std::norm(s.u(1)) - std::norm(s.v(1))};
}

/// Steepest descent with backtracking; stops where it no longer makes progress (optimum or
/// kink), or after `iterations`.
void descend(const Mat3c &M, int iterations, Eigen::Vector2d &x, Scaled &at) {
    for (int iteration = 0; iteration < iterations; ++iteration) {
        const Eigen::Vector2d g = relative_gradient(at);
        if (g.norm() < 1e-13) return;
        bool moved = false;
        for (double t = 1; t > 1e-12; t *= 0.5) {
            const Eigen::Vector2d trial = x - t * g;
            const Scaled s = scaled(M, trial);
            if (s.sigma < at.sigma * (1 - 1e-4 * t * g.squaredNorm())) {
                x = trial;
                at = s;
                moved = true;
                break;
            }
        }
        if (!moved) return;
    }
}

/// Pattern search in eight directions, halving the step down to `resolution`.
void polish(const Mat3c &M, double resolution, Eigen::Vector2d &x, Scaled &at) {
    const double r = std::sqrt(0.5);
    const Eigen::Vector2d directions[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {r, r}, {-r, -r}, {r, -r}, {-r, r}};
    for (double step = 0.05; step > resolution;) {
        bool moved = false;
        for (const Eigen::Vector2d &d : directions) {
            const Eigen::Vector2d trial = x + step * d;
            const Scaled s = scaled(M, trial);
            if (s.sigma < at.sigma) {
                x = trial;
                at = s;
                moved = true;
            }
        }
        if (!moved) step *= 0.5;
    }
}

/// The eigenvalue of largest modulus of diag(e^{j theta1}, e^{j theta2}, 1) M.
Complex dominant_eigenvalue(const Mat3c &M, const Eigen::Vector2d &theta) {
    const Eigen::Vector3cd q(std::polar(1.0, theta(0)), std::polar(1.0, theta(1)), 1.0);
    const Eigen::Vector3cd e = Eigen::ComplexEigenSolver<Mat3c>(Mat3c(q.asDiagonal() * M), false).eigenvalues();
    Eigen::Index best = 0;
    e.cwiseAbs().maxCoeff(&best);
    return e(best);
}

/// mu(M) = max over diagonal unitary Q of rho(Q M) (Doyle 1982): a pattern search over the
/// two relative phases from `theta`. Returns the dominant eigenvalue at the best Q found.
Complex maximize_radius(const Mat3c &M, Eigen::Vector2d &theta) {
    const double r = std::sqrt(0.5);
    const Eigen::Vector2d directions[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {r, r}, {-r, -r}, {r, -r}, {-r, r}};
    Complex best = dominant_eigenvalue(M, theta);
    for (double step = 0.1; step > 1e-12;) {
        bool moved = false;
        for (const Eigen::Vector2d &d : directions) {
            const Eigen::Vector2d trial = theta + step * d;
            const Complex lambda = dominant_eigenvalue(M, trial);
            if (std::abs(lambda) > std::abs(best)) {
                theta = trial;
                best = lambda;
                moved = true;
            }
        }
        if (!moved) step *= 0.5;
    }
    return best;
}

}  // namespace

double mu_upper_estimate(const Mat3c &M, Eigen::Vector2d &scaling) {
    if (!scaling.allFinite()) scaling.setZero();
    Scaled at = scaled(M, scaling);
    if (at.sigma > 0) descend(M, 3, scaling, at);
    return at.sigma;
}

MuBound mu_diagonal(const Mat3c &M, const Eigen::Vector2d &start) {
    MuBound b;
    Eigen::Vector2d x = start.allFinite() ? start : Eigen::Vector2d::Zero();
    Scaled at = scaled(M, x);
    if (!(at.sigma > 0)) return b;
    descend(M, 100, x, at);
    polish(M, 1e-11, x, at);
    descend(M, 100, x, at);
    b.upper = at.sigma;
    b.log_scaling = x;
    // The phases of the perturbation the singular vectors give (Delta commutes with D, so
    // (I + Delta N) v = 0 with d_i = -(v_i / u_i) / sigma), then the lower bound refined.
    Eigen::Vector3d phase = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
        if (std::abs(at.u(i)) > 1e-9) phase(i) = std::arg(-(at.v(i) / at.u(i)));  // else unperturbed: any phase
    Eigen::Vector2d theta(phase(0) - phase(2), phase(1) - phase(2));
    const Complex lambda = maximize_radius(M, theta);
    b.lower = std::abs(lambda);
    const Eigen::Vector3d q(theta(0), theta(1), 0);
    for (int i = 0; i < 3; ++i) b.worst[static_cast<size_t>(i)] = -std::polar(1.0, q(i)) / lambda;
    return b;
}

}  // namespace dpc::design
