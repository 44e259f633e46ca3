// The frequency response of the loop broken at the plant input: L(e^{jwT}), the 3x3 loop
// transfer from the plant input w around the plant, its delay and the controller back to
// the command v, with the sign that closes the loop as w = v (return difference I + L).
//
// It is evaluated from the controller's transfer-function form, which MODEL.md's
// equations give in the steady regime (k >= h, no saturation, the same regime as the
// closed-loop matrix of closed_loop.hpp):
//   (3a) dhat = [(z - 1) I + L B]^-1 [L (zI - A) x - L B z^-h v]
//   (3b) Dhat = q(z) dhat, q = 1 + (z - 1) C_p (zI - A_p)^-1 B_p on every axis (dob-hold: dhat)
//   (3c) xp = A^h x + sum_{i<h} A^i B z^(-1-i) (v + Dhat)   (dob-hold: + sum_{i<h} A^i B dhat)
//   (3d) chi = xp + F(z) (x - z^-h xp), F = (1 - p) z / (z - p)   (proposed, corrected)
//   (3e) v = -K chi - Dhat
//   plant x = (zI - A_p)^-1 B_p G z^-n ((1 - f) + f z^-1) w, true delay n + f.
// Solving (3e) for v gives v = (I - V_v)^-1 V_x x and L = -(I - V_v)^-1 V_x P. A frequency
// costs the h-term horizon sum and a few 6x6 and 3x3 solves: microseconds, where the
// state-space form (zI - A_ol)^-1 B_ol of the loop's ~400 states costs a millisecond and,
// through its Hessenberg form's rounding of the plant's Jordan block at z = 1, loses digits
// at low frequency. The two agree to 1e-9 wherever |L| <= 1e3
// (tests/test_design_frequency_response.cpp), and the closed-loop matrix itself is checked
// against the real controller. The plant's integrators put poles of L at z = 1, so w = 0 is
// excluded; every other frequency up to Nyquist is defined.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "closed_loop.hpp"

namespace dpc::design {

using Mat3c = Eigen::Matrix<std::complex<double>, 3, 3>;

class InputLoopResponse {
public:
    /// The loop of `design` against `plant`, broken at the plant input. "" on success, else
    /// why not (the closed-loop model's checks).
    std::string build(const Design &design, const TruePlant &plant);

    /// L(e^{jwT}) at w [rad/s], 0 < w <= Nyquist. Safe to call from several threads at once.
    Mat3c at(double omega_rad_s) const;

    /// The disturbance observer's own loop in proposed mode, Q(e^{jwT}) = q(z) [(z - 1) I + L B]^-1
    /// L B z^-h (3 x 3, diagonal when L B is): against the nominal plant dhat = Q_obs z^-h (w - v),
    /// so Dhat = Q (w - v), and the law and the horizon (whose input is v + Dhat = -K chi) give
    ///   L = (I - Q)^-1 (L_c + Q),   I + k L = (I - Q)^-1 [I + k L_c + (k - 1) Q],
    /// with L_c the loop of corrected mode (the same K, filter and horizon). At k = 1 the DOB
    /// drops out of the return difference: nominal stability is corrected mode's. Off nominal,
    /// where L_c has rolled off, the DOB loop alone loses stability at k = 1 + 1/|Q| where
    /// Q crosses -180 deg. Zero in the modes without a disturbance prediction.
    Mat3c disturbance_loop(double omega_rad_s) const;

    double sample_period_s() const { return design_.sample_period_s; }
    double nyquist_rad_s() const;  ///< pi / T
    int delay_steps() const { return design_.delay_steps; }

private:
    Design design_;
    TruePlant plant_;
    std::vector<MatXU> A_i_B_;  ///< A^i B, i = 0 .. h-1
    MatXX A_h_ = MatXX::Identity();
    MatXU horizon_sum_ = MatXU::Zero();  ///< sum_{i<h} A^i B (dob-hold's held estimate)
    Eigen::MatrixXd predictor_A_;        ///< A_p of one axis
    Eigen::VectorXd predictor_B_;
    Eigen::RowVectorXd predictor_C_;
};

}  // namespace dpc::design
