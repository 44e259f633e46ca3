// Disturbance-observer gain from the requested eigenvalues of I - L B, the observer's
// error dynamics (MODEL.md 3a: dtilde(k+1) = (I - L B) dtilde(k) + (d(k+1) - d(k))), and the
// predictor's admissibility rules.
//
// L keeps the paper's structure: it reads the rate states only, L = [0_3, M]. Then
// L B = M B_r with B_r the rate rows of B (invertible for the helicopter), and the choice
//   M = diag(1 - mu) B_r^-1
// makes I - L B = diag(mu) exactly: each axis' estimate error decays with its own mu_i,
// with no coupling between the axes' estimates.
#pragma once

#include <string>

#include "design_types.hpp"

namespace dpc::design {

/// L with eig(I - L B) = mu (real, |mu_i| < 1). Empty string on success, else the reason.
std::string observer_gain_from_eigenvalues(const MatXU &B, const VecU &mu, MatUX &L);

/// Empty if the predictor order r and omega0 are admissible for delay h and period T:
/// 0 <= r <= h - 2 (eq. (15)) and 0 < omega0 T < 2 (eig(A_p) = 1 - omega0 T inside the unit
/// circle); else the rule broken, with the numbers.
std::string check_predictor(int order, double omega0_rad_s, double sample_period_s, int delay_steps);

}  // namespace dpc::design
