// The closed loop of a dpc controller and a plant that differs from its model, as one
// linear map s(k+1) = M s(k): the steady regime k >= h (the eq. (29) correction active),
// no saturation, reference 0, no disturbance. Its spectral radius decides stability exactly.
//
// The plant: x(k+1) = A_p x(k) + B_p G [(1 - f) v(k-n) + f v(k-n-1)], with its own A_p and
// B_p, input-gain factors G = diag(g1, g2, g3) per channel, and a true delay h_p = n + f that
// may be fractional (a linear blend of the two neighbouring delayed inputs). v = u + M_d is
// the net input: the trim is taken as known, so the loop is homogeneous in the deviations.
//
// The state holds only what feeds back (the controller's signals no mode uses are left
// out, so that rho is the loop's, not an idle observer's):
//   x(k)                                            6
//   z(k), the observer state                        3        proposed, dob-hold
//   xihat(k), the predictor states, axis by axis    3(r+1)   proposed
//   K e_f(k-1), the filter state seen through K     3        proposed, corrected, p > 0
//   v(k-1) .. v(k-N)                                3N       the plant's delay line and the
//                                                            controller's input history are
//                                                            one signal: N = max(h, n or n+1)
//   Dhat(k-1) .. Dhat(k-h)                          3h       proposed (w = v + Dhat)
//   K xp(k-1) .. K xp(k-h)                          3h       proposed, corrected
// Only K chi enters the law, and the filter is the same scalar low-pass on every state,
// so the xp history and the filter state are kept through K: 3 numbers per sample, not 6.
//
// The same loop broken at the plant input (build_loop_at_input): the plant's delay line is
// then a signal of its own, w, fed from outside, while the controller keeps its record of
// the commands it sent. s(k+1) = A s(k) + B w(k), v(k) = C s(k), and the loop transfer at
// the input is L(z) = -C (zI - A)^-1 B: w = v closes it again (A + B C has the spectrum of
// M), and a perturbation between the command and the actuators, w = F(z) v, acts on it.
#pragma once

#include <string>

#include "design_types.hpp"
#include "dpc/discretize.hpp"
#include "dpc/heli_model.hpp"

namespace dpc::design {

/// The plant the controller actually meets.
struct TruePlant {
    MatXX A = MatXX::Identity();  ///< the plant's own discrete state matrix
    MatXU B = MatXU::Zero();      ///< its own input matrix (before the gain factor)
    VecU input_gain = VecU::Ones();  ///< [-] factor g_i on column i of B (channel i)
    double delay_steps = 0;       ///< [samples] true input delay h_p >= 0, fractional allowed
};

/// The model itself: the design's A, B, gain 1, delay h.
TruePlant nominal_plant(const Design &design);

/// A_p, B_p from the plant's own helicopter parameters (gain and delay left as they are).
/// Empty string on success, else the model's reason.
std::string set_plant_model(const HeliParams<double> &heli, double sample_period_s, Discretization method,
                            TruePlant &plant);

/// Where each part of s(k) starts (-1: absent) and how long the histories are.
struct ClosedLoopLayout {
    int size = 0;
    int x = 0;
    int observer = -1;    ///< z, 3
    int predictor = -1;   ///< xihat, axis i at predictor + i (r+1) .. + r
    int filter = -1;      ///< K e_f(k-1), 3
    int inputs = -1;      ///< v(k-j) at inputs + 3 (j-1), j = 1 .. input_count
    int input_count = 0;
    int plant_inputs = -1;     ///< the plant's w(k-j), j = 1 .. plant_input_count (= inputs when closed)
    int plant_input_count = 0;
    int plant_input_now = -1;  ///< broken at the input: the column of w(k) after s(k) (-1: closed)
    int predicted_disturbances = -1;  ///< Dhat(k-j) at + 3 (j-1), j = 1 .. h
    int predictions = -1;             ///< K xp(k-j) at + 3 (j-1), j = 1 .. h
    int history_count = 0;            ///< h, the length of the two histories above
};

struct ClosedLoop {
    Eigen::MatrixXd M;        ///< s(k+1) = M s(k)
    Eigen::MatrixXd command;  ///< 3 x size: v(k) = u(k) + M_d = command s(k)
    ClosedLoopLayout layout;
};

/// The loop broken at the plant input: s(k+1) = A s(k) + B w(k), v(k) = C s(k).
struct LoopAtInput {
    Eigen::MatrixXd A;  ///< size x size
    Eigen::MatrixXd B;  ///< size x 3: where the plant input w(k) enters
    Eigen::MatrixXd C;  ///< 3 x size: the controller's command v(k)
    ClosedLoopLayout layout;
};

/// The checks every loop model makes: a design the core accepts within the design range and a
/// finite plant with a true delay in 0 .. kDesignMaxDelay samples (design_limits.hpp). "" when they pass, else the reason.
std::string check_loop_inputs(const Design &design, const TruePlant &plant);

/// Builds the one-step matrix. Empty string on success, else why not (a design the core
/// would reject, a negative or non-finite delay, a non-finite plant).
std::string build_closed_loop(const Design &design, const TruePlant &plant, ClosedLoop &out);

/// The same loop broken at the plant input, with the same checks.
std::string build_loop_at_input(const Design &design, const TruePlant &plant, LoopAtInput &out);

/// rho(M) of that loop; NaN if it cannot be built.
double closed_loop_spectral_radius(const Design &design, const TruePlant &plant);

}  // namespace dpc::design
