// Discrete LQR: the stabilizing solution P of the discrete algebraic Riccati equation
//   P = A^T P A - A^T P B (R + B^T P B)^-1 B^T P A + Q,   K = (R + B^T P B)^-1 B^T P A,
// so that u = -K x minimizes sum x^T Q x + u^T R u and A - B K is Schur.
//
// Two independent solvers:
//   - structure-preserving doubling (SDA; Chu, Fan, Lin 2005), the primary one. It works on
//     the symplectic pencil without forming it, converges quadratically, and needs no
//     stabilizing start: A_0 = A, G_0 = B R^-1 B^T, H_0 = Q, then with W = I + G_k H_k
//       A_{k+1} = A_k W^-1 A_k,  G_{k+1} = G_k + A_k W^-1 G_k A_k^T,
//       H_{k+1} = H_k + A_k^T H_k W^-1 A_k,     H_k -> P.
//   - Hewer's Newton iteration from a stabilizing gain K_0: P_j solves the Stein equation
//     P = (A - B K_j)^T P (A - B K_j) + Q + K_j^T R K_j, then K_{j+1} from P_j.
// Convergence: the relative change ||P_{k+1} - P_k||_F / ||P_{k+1}||_F falls below the
// tolerance; the result then reports the relative DARE residual, which the caller checks.
#pragma once

#include <string>

#include "design_types.hpp"

namespace dpc::design {

struct RiccatiSolution {
    MatXX P = MatXX::Zero();     ///< stabilizing solution (symmetrized)
    MatUX K = MatUX::Zero();     ///< LQR gain, u = -K x
    int iterations = 0;
    double relative_change = 0;  ///< ||P_last - P_before||_F / ||P_last||_F at the stop
    double residual = 0;         ///< dare_residual(A, B, Q, R, P)
    std::string error;           ///< empty on success; else why there is no solution
};

/// ||P - (A^T P A - A^T P B (R + B^T P B)^-1 B^T P A + Q)||_F / max(||P||_F, ||Q||_F).
double dare_residual(const MatXX &A, const MatXU &B, const MatXX &Q, const MatUU &R, const MatXX &P);

/// K = (R + B^T P B)^-1 B^T P A.
MatUX lqr_gain(const MatXX &A, const MatXU &B, const MatUU &R, const MatXX &P);

/// Structure-preserving doubling. Requires Q = Q^T >= 0, R = R^T > 0 (checked), (A, B)
/// stabilizable and (Q, A) detectable (an error is returned when the iteration fails).
RiccatiSolution solve_dare_doubling(const MatXX &A, const MatXU &B, const MatXX &Q, const MatUU &R,
                                    double tolerance = 1e-14, int max_iterations = 200);

/// Hewer's Newton iteration from K0, which must make A - B K0 Schur (checked).
RiccatiSolution solve_dare_newton(const MatXX &A, const MatXU &B, const MatXX &Q, const MatUU &R, const MatUX &K0,
                                  double tolerance = 1e-14, int max_iterations = 100);

/// The LQR design: K by doubling, accepted only if the residual is below 1e-10 and
/// A - B K is Schur. Returns the solution with `error` set otherwise.
RiccatiSolution design_lqr(const MatXX &A, const MatXU &B, const MatXX &Q, const MatUU &R);

}  // namespace dpc::design
