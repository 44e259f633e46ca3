// Delay-horizon state prediction, eq. (5) / MODEL.md section 3c, as the literal sum:
//   xp(k) = A^h x(k) + sum_{i=0}^{h-1} A^i B w(k-1-i),   w(j) = u(j) + M_d + Dhat(j)
// A^h and the table A^i B (i < h) are formed once at init; a step is then h products of
// an NX x NU block with a stored input, i.e. h*NX*NU multiply-adds, the same every step.
// The build option DPC_HORIZON=direct selects it (delay_predictor.hpp); its table costs
// NX*NU scalars per delay sample, and its rounding does not depend on A's stability.
#pragma once

#include "dpc/dims.hpp"
#include "dpc/compiler.hpp"
#include "dpc/horizon_kernel.hpp"
#include "dpc/horizon_powers.hpp"
#include "dpc/ring_buffer.hpp"
#include "dpc/small_linalg.hpp"

namespace dpc {

template <typename Scalar, int NX, int NU, int Capacity>
class DirectHorizon {
public:
    using D = Dims<Scalar, NX, NU>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;
    using MatXX = typename D::MatXX;
    using MatXU = typename D::MatXU;
    /// The literal sum keeps no state of its own: the input history is all it reads.
    struct State {};
    static constexpr bool has_state = false;
    static State initial_state() { return State{}; }

    /// Init-time. Precondition: 1 <= delay_steps <= Capacity (the configuration checks).
    void configure(const MatXX &A, const MatXU &B, int delay_steps) {
        h_ = delay_steps;
        for (MatXU &entry : table_) entry.setZero();  // entries i >= h are never read; kept defined
        horizon_input_sum_.setZero();
        walk_input_powers(A, B, h_, [this](int i, const MatXU &A_i_B) {
            table_[i] = A_i_B;
            horizon_input_sum_ += A_i_B;
        });
        A_h_ = state_power(A, h_);
    }

    /// xp = A^h x + sum_{i<h} A^i B w(k-1-i), where `horizon_inputs.newest(i)` is w(k-1-i).
    /// Real-time: h table products, walked as at most two contiguous runs.
    template <typename StateVec, int Slots>
    DPC_ALWAYS_INLINE void predict(const StateVec &x, RingView<VecU, Slots> horizon_inputs, const State & /*none*/,
                                   VecX &xp) const {
        Scalar acc[NX];
        mat_vec(A_h_, x, acc);
        const typename RingView<VecU, Slots>::Window w = horizon_inputs.window(h_);
        horizon_accumulate(acc, table_, w.first, w.first_count);
        horizon_accumulate(acc, table_ + w.first_count, w.second, w.second_count);
        DPC_UNROLL
        for (int r = 0; r < NX; ++r) xp(r) = acc[r];
    }

    int delay_steps() const { return h_; }
    const MatXX &A_h() const { return A_h_; }
    const MatXU &A_i_B(int i) const { return table_[i]; }
    /// sum_{i<h} A^i B: the response to an input held over the whole horizon (dob-hold mode).
    const MatXU &horizon_input_sum() const { return horizon_input_sum_; }

private:
    MatXU table_[Capacity];
    MatXX A_h_;
    MatXU horizon_input_sum_;
    int h_ = 0;
};

}  // namespace dpc
