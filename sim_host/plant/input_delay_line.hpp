// The plant's input delay: what the rotor receives at sample k is the command of sample
// k - h (u(j) = -M_d, the trim, before the first sample). A plain FIFO slot k mod h,
// written independently of the controller's histories, so that a delay error on either
// side cannot cancel out in a test. Shared by both plants.
#pragma once

#include "dpc/dims.hpp"

namespace dpc::sim {

template <typename Scalar, int MaxDelay>
class InputDelayLine {
public:
    using VecU = typename HeliDims<Scalar>::VecU;

    /// False if the delay does not fit (1 <= h <= MaxDelay).
    bool configure(const VecU &trim_input, int delay_steps) {
        if (delay_steps < 1 || delay_steps > MaxDelay) return false;
        h_ = delay_steps;
        for (int i = 0; i < MaxDelay; ++i) pending_[i] = -trim_input;
        return true;
    }

    /// u(k - h), the command acting during sample k.
    const VecU &acting(long k) const { return pending_[k % h_]; }

    /// Stores u(k) and returns u(k - h), which it replaces in the same slot.
    VecU exchange(long k, const VecU &u_now) {
        VecU &slot = pending_[k % h_];
        const VecU acting_now = slot;
        slot = u_now;
        return acting_now;
    }

private:
    VecU pending_[MaxDelay];
    int h_ = 1;
};

}  // namespace dpc::sim
