#include "riccati.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

#include "dpc/finite.hpp"
#include "spectral_radius.hpp"

namespace dpc::design {

namespace {

double relative_change(const MatXX &next, const MatXX &previous) {
    const double scale = next.norm();
    return scale > 0 ? (next - previous).norm() / scale : (next - previous).norm();
}

/// Empty if Q and R are admissible weights, else the reason.
std::string check_weights(const MatXX &Q, const MatUU &R) {
    if (!all_finite(Q) || !all_finite(R)) return "LQR weights Q and R must be finite";
    if ((Q - Q.transpose()).norm() > 1e-12 * Q.norm()) return "LQR weight Q must be symmetric";
    if ((R - R.transpose()).norm() > 1e-12 * R.norm()) return "LQR weight R must be symmetric";
    const Eigen::SelfAdjointEigenSolver<MatXX> q(Q, Eigen::EigenvaluesOnly);
    if (q.eigenvalues().minCoeff() < -1e-12 * Q.norm()) return "LQR weight Q must be positive semidefinite";
    const Eigen::LLT<MatUU> r(R);
    if (r.info() != Eigen::Success) return "LQR weight R must be positive definite";
    return "";
}

RiccatiSolution finish(const MatXX &A, const MatXU &B, const MatXX &Q, const MatUU &R, const MatXX &P, int iterations,
                       double change, double tolerance) {
    RiccatiSolution s;
    s.P = 0.5 * (P + P.transpose());
    s.K = lqr_gain(A, B, R, s.P);
    s.iterations = iterations;
    s.relative_change = change;
    s.residual = dare_residual(A, B, Q, R, s.P);
    if (!(change <= tolerance)) s.error = "the Riccati iteration did not converge";
    if (!all_finite(s.P)) s.error = "the Riccati iteration diverged: (A, B) not stabilizable or (Q, A) not detectable?";
    return s;
}

}  // namespace

double dare_residual(const MatXX &A, const MatXU &B, const MatXX &Q, const MatUU &R, const MatXX &P) {
    const MatUU S = R + B.transpose() * P * B;
    const MatXU PB = P * B;
    const MatXX rhs = A.transpose() * P * A - A.transpose() * PB * S.ldlt().solve(PB.transpose() * A) + Q;
    return (P - rhs).norm() / std::max(P.norm(), Q.norm());
}

MatUX lqr_gain(const MatXX &A, const MatXU &B, const MatUU &R, const MatXX &P) {
    const MatUU S = R + B.transpose() * P * B;
    return S.ldlt().solve(B.transpose() * P * A);
}

RiccatiSolution solve_dare_doubling(const MatXX &A, const MatXU &B, const MatXX &Q, const MatUU &R, double tolerance,
                                    int max_iterations) {
    RiccatiSolution bad;
    bad.error = check_weights(Q, R);
    if (!bad.error.empty()) return bad;
    MatXX Ak = A;
    MatXX G = B * R.ldlt().solve(B.transpose());
    MatXX H = Q;
    double change = INFINITY;
    int k = 0;
    while (k < max_iterations && !(change <= tolerance)) {
        const Eigen::PartialPivLU<MatXX> W(MatXX::Identity() + G * H);
        const MatXX W_inv_A = W.solve(Ak);
        const MatXX W_inv_G = W.solve(G);
        const MatXX H_next = H + Ak.transpose() * H * W_inv_A;
        G = G + Ak * W_inv_G * Ak.transpose();
        Ak = Ak * W_inv_A;
        change = relative_change(H_next, H);
        H = 0.5 * (H_next + H_next.transpose());
        ++k;
        if (!all_finite(H)) break;
    }
    return finish(A, B, Q, R, H, k, change, tolerance);
}

RiccatiSolution solve_dare_newton(const MatXX &A, const MatXU &B, const MatXX &Q, const MatUU &R, const MatUX &K0,
                                  double tolerance, int max_iterations) {
    RiccatiSolution bad;
    bad.error = check_weights(Q, R);
    if (!bad.error.empty()) return bad;
    if (!(spectral_radius(MatXX(A - B * K0)) < 1)) {
        bad.error = "Newton's Riccati iteration needs a start gain K0 with A - B K0 Schur";
        return bad;
    }
    constexpr int N = D::NX, N2 = N * N;  // vec(P) has one entry per element of P
    MatUX K = K0;
    MatXX P = MatXX::Zero();
    double change = INFINITY;
    int k = 0;
    while (k < max_iterations && !(change <= tolerance)) {
        // Stein equation P = F^T P F + W by Kronecker: (I - F^T (x) F^T) vec(P) = vec(W).
        const MatXX F = A - B * K;
        const MatXX W = Q + K.transpose() * R * K;
        Eigen::Matrix<double, N2, N2> S = Eigen::Matrix<double, N2, N2>::Identity();
        for (int a = 0; a < N; ++a)
            for (int b = 0; b < N; ++b)
                for (int c = 0; c < N; ++c)
                    for (int d = 0; d < N; ++d) S(a * N + c, b * N + d) -= F(b, a) * F(d, c);
        const Eigen::Matrix<double, N2, 1> vecW = Eigen::Map<const Eigen::Matrix<double, N2, 1>>(W.data());
        const Eigen::Matrix<double, N2, 1> vecP = S.partialPivLu().solve(vecW);
        const MatXX P_next = Eigen::Map<const MatXX>(vecP.data());
        change = relative_change(P_next, P);
        P = 0.5 * (P_next + P_next.transpose());
        K = lqr_gain(A, B, R, P);
        ++k;
        if (!all_finite(P)) break;
    }
    return finish(A, B, Q, R, P, k, change, tolerance);
}

RiccatiSolution design_lqr(const MatXX &A, const MatXU &B, const MatXX &Q, const MatUU &R) {
    RiccatiSolution s = solve_dare_doubling(A, B, Q, R);
    if (!s.error.empty()) return s;
    if (!(s.residual <= 1e-10)) s.error = "the Riccati solution's residual is above 1e-10";
    else if (!(spectral_radius(MatXX(A - B * s.K)) < 1)) s.error = "the LQR gain does not make A - B K Schur";
    return s;
}

}  // namespace dpc::design
