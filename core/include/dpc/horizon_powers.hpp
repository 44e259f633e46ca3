// The powers of the model over the delay horizon (MODEL.md 3c): A^i B for i = 0 .. h-1 and
// A^p for p = 1 .. h. Every part of dpc that needs them (the two horizon forms, the
// configuration check, the design engine's closed loop and frequency response) walks them
// here, so that all see the same bits: each power is the previous one multiplied by A on
// the left, formed and rounded as one product. Init-time, O(h NX^2 (NX + NU)).
#pragma once

#include <Eigen/Core>

namespace dpc {

/// Calls visit(i, A^i B) for i = 0 .. delay_steps - 1, in that order, and returns A^h B.
template <typename Scalar, int NX, int NU, typename Visit>
Eigen::Matrix<Scalar, NX, NU> walk_input_powers(const Eigen::Matrix<Scalar, NX, NX> &A,
                                                const Eigen::Matrix<Scalar, NX, NU> &B, int delay_steps,
                                                Visit &&visit) {
    Eigen::Matrix<Scalar, NX, NU> A_i_B = B;
    for (int i = 0; i < delay_steps; ++i) {
        visit(i, static_cast<const Eigen::Matrix<Scalar, NX, NU> &>(A_i_B));
        A_i_B = (A * A_i_B).eval();
    }
    return A_i_B;
}

/// Calls visit(p, A^p) for p = 1 .. delay_steps, in that order, and returns A^h (I at h = 0).
template <typename Scalar, int NX, typename Visit>
Eigen::Matrix<Scalar, NX, NX> walk_state_powers(const Eigen::Matrix<Scalar, NX, NX> &A, int delay_steps,
                                                Visit &&visit) {
    Eigen::Matrix<Scalar, NX, NX> A_p = Eigen::Matrix<Scalar, NX, NX>::Identity();
    for (int p = 1; p <= delay_steps; ++p) {
        A_p = (A * A_p).eval();
        visit(p, static_cast<const Eigen::Matrix<Scalar, NX, NX> &>(A_p));
    }
    return A_p;
}

/// A^h.
template <typename Scalar, int NX>
Eigen::Matrix<Scalar, NX, NX> state_power(const Eigen::Matrix<Scalar, NX, NX> &A, int delay_steps) {
    return walk_state_powers(A, delay_steps, [](int, const Eigen::Matrix<Scalar, NX, NX> &) {});
}

}  // namespace dpc
