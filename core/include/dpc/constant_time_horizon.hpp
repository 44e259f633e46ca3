// Delay-horizon state prediction, eq. (5) / MODEL.md section 3c, at a cost independent of h:
//   xp(k) = A^h x(k) + S(k),   S(k) = sum_{i=0}^{h-1} A^i B w(k-1-i) = sum_{j=k-h}^{k-1} A^{k-1-j} B w(j).
//
// The plain recursion S(k+1) = A S(k) + B w(k) - A^h B w(k-h) is exact in exact arithmetic,
// but A propagates its rounding errors forever; with A's eigenvalues on the unit circle
// (the angles integrate the rates) they drift, outside it they grow without bound (the
// "safe implementation" problem of distributed-delay laws). This form restarts from an
// exactly accumulated value every h steps, so that no rounding error lives longer than h
// steps. Inputs are grouped in blocks of h consecutive samples. Two accumulators:
//
//   P(k) = sum_{j=k-t}^{k-1}   A^{k-1-j} B w(j)   the t newest inputs, of the current block (1 <= t <= h),
//                                                 built from zero by Horner: P <- A P + B w
//   R(k) = sum_{j=k-h}^{k-t-1} A^{k-1-j} B w(j)   the previous block's inputs still in the window,
//                                                 carried forward: R <- A R - A^h B w(leaving)
//
// so S(k) = P(k) + R(k). Advancing from k to k+1 with the new input w(k) and the leaving one
// w(k-h) (index check: A R(k) holds j = k-h .. k-t-1 with powers k-j, and the j = k-h term is
// A^h B w(k-h)):
//   t < h:  P(k+1) = A P(k) + B w(k),   R(k+1) = A R(k) - A^h B w(k-h),   t(k+1) = t + 1;
//   t = h:  the block is complete, so P(k) = S(k) exactly accumulated and R(k) = 0 up to
//           rounding: R is dropped, P becomes the carried sum and a new block starts,
//           R(k+1) = A P(k) - A^h B w(k-h),   P(k+1) = 0 A R(k) + B w(k),   t(k+1) = 1.
// The two accumulators sit in two slots; a block boundary swaps their roles (an index) and
// multiplies the retired slot by 0 (a weight), so every step does the same operations.
// The rounding error of R is that of P at the boundary, propagated by at most h powers of A:
// it is bounded by about max_{p <= h} ||A^p|| times the direct sum's (horizon_amplification,
// checked at init against kMaxHorizonAmplification).
//
// A step: predict() reads S(k) = P + R; advance() forms the next state into caller scratch
// (committed by the caller after the step was accepted). No table: the constants are A^h and
// A^h B, and A and B come from the caller.
#pragma once

#include <limits>

#include "dpc/compiler.hpp"
#include "dpc/constant_time_kernel.hpp"
#include "dpc/dims.hpp"
#include "dpc/horizon_powers.hpp"
#include "dpc/ring_buffer.hpp"
#include "dpc/small_linalg.hpp"

namespace dpc {

/// Models whose horizon_amplification exceeds this are refused for the constant-time form
/// (Status::HorizonAmplification): its rounding error may then exceed the direct sum's by
/// that factor, which in float (eps = 6e-8) would leave fewer than 4 correct digits of S.
constexpr double kMaxHorizonAmplification = 1000.0;

/// max_{0 <= p <= h} ||A^p||_inf: how much A can amplify a rounding error over one block
/// of h steps. Init-time, O(h NX^3).
template <typename Scalar, int NX>
Scalar horizon_amplification(const Eigen::Matrix<Scalar, NX, NX> &A, int delay_steps) {
    Scalar worst = Scalar(1);
    bool overflowed = false;  // a NaN norm: no bound
    walk_state_powers(A, delay_steps, [&](int, const Eigen::Matrix<Scalar, NX, NX> &A_p) {
        const Scalar norm = A_p.cwiseAbs().rowwise().sum().maxCoeff();
        worst = norm > worst ? norm : worst;
        overflowed = overflowed || !(norm == norm);
    });
    return overflowed ? std::numeric_limits<Scalar>::quiet_NaN() : worst;
}

template <typename Scalar, int NX, int NU, int Capacity>
class ConstantTimeHorizon {
public:
    using D = Dims<Scalar, NX, NU>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;
    using MatXX = typename D::MatXX;
    using MatXU = typename D::MatXU;

    /// What a step advances: the two accumulators of the top of this file.
    struct State {  // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): the name is the index of the implicit copy of an array member, which clang-tidy 14 reports as declared here
        VecX block[2];   ///< block[fresh] = P, the current block's Horner sum; the other = R
        unsigned fresh = 0;  ///< which slot is P
        int filled = 0;      ///< t: inputs of the current block in P, 1..h (h: complete)
    };
    static constexpr bool has_state = true;

    /// Init-time. Precondition: 1 <= delay_steps <= Capacity (the configuration checks).
    /// A^h and the held-input sum are formed exactly as by DirectHorizon (the same bits).
    void configure(const MatXX &A, const MatXU &B, int delay_steps) {
        h_ = delay_steps;
        horizon_input_sum_.setZero();
        A_h_B_ = walk_input_powers(A, B, h_, [this](int, const MatXU &A_i_B) { horizon_input_sum_ += A_i_B; });
        A_h_ = state_power(A, h_);
    }

    /// The history w(j) = 0 for j < 0 (what reset fills in): S = 0, a complete block.
    State initial_state() const { return State{{VecX::Zero(), VecX::Zero()}, 0, h_}; }

    /// xp = A^h x + S(k), S(k) = P + R. Real-time: NX^2 + 2 NX operations.
    template <typename StateVec, int Slots>
    DPC_ALWAYS_INLINE void predict(const StateVec &x, RingView<VecU, Slots> /*inputs: S(k) holds them*/, const State &s,
                                   VecX &xp) const {
        horizon_predict(A_h_, x.derived(), s.block[0].data(), s.block[1].data(), xp.data());
    }

    /// next = the state of step k+1 from s (step k), given the model (A, B), the input that
    /// leaves the window, w(k-h) (the history's newest(h-1) as step k reads it), and the new
    /// input w(k). Writes only next (which must not be s); returns the nonfinite_probe of
    /// P + R there (a sum with an Inf or NaN term is not finite). Real-time:
    /// 2 NX^2 + 2 NX NU multiply-adds and NX multiplies, the twelve sums held in registers.
    DPC_ALWAYS_INLINE Scalar advance(const MatXX &A, const MatXU &B, const State &s, const VecU &leaving,
                                     const VecU &entering, State &next) const {
        const bool complete = s.filled >= h_;
        const unsigned carried = complete ? s.fresh : 1u - s.fresh;
        const unsigned fresh = 1u - carried;
        const Scalar keep = complete ? Scalar(0) : Scalar(1);
        const Scalar probe = horizon_advance(A, A_h_B_, B, s.block[carried].data(), s.block[fresh].data(), keep,
                                             leaving.data(), entering.data(), next.block[carried].data(),
                                             next.block[fresh].data());
        next.fresh = fresh;
        next.filled = complete ? 1 : s.filled + 1;
        return probe;
    }

    int delay_steps() const { return h_; }
    const MatXX &A_h() const { return A_h_; }
    const MatXU &A_h_B() const { return A_h_B_; }
    /// sum_{i<h} A^i B: the response to an input held over the whole horizon (dob-hold mode).
    const MatXU &horizon_input_sum() const { return horizon_input_sum_; }

private:
    MatXX A_h_;
    MatXU A_h_B_;
    MatXU horizon_input_sum_;
    int h_ = 0;
};

}  // namespace dpc
