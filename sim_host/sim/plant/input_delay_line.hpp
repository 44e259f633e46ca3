// The plant's input delay: what the rotor receives during sample k is the command issued
// h_p = n + f samples earlier, n whole and 0 <= f < 1 (u(j) = -M_d, the trim, before the
// first sample). Over sample k, command u(k - n - 1) acts for the first f T and u(k - n)
// for the rest; a discrete plant takes the linear blend (1 - f) u(k - n) + f u(k - n - 1).
// A plain FIFO of the last n + 1 commands, written independently of the controller's
// histories, so that a delay error on either side cannot cancel out in a test. Shared by
// every plant.
#pragma once

#include <cmath>
#include <limits>

#include "dpc/dims.hpp"

namespace dpc::sim {

/// h_p = delay_s / T as n + f. A ratio within 1e-9 relative of a whole number is whole.
template <typename Scalar>
bool split_delay(Scalar delay_s, Scalar sample_period_s, int max_whole, int &whole, Scalar &fraction) {
    if (!std::isfinite(delay_s) || !std::isfinite(sample_period_s) || !(delay_s >= 0) || !(sample_period_s > 0))
        return false;
    const Scalar ratio = delay_s / sample_period_s;
    if (!(ratio <= Scalar(max_whole))) return false;
    const Scalar nearest = std::round(ratio);
    const Scalar eps8 = Scalar(8) * std::numeric_limits<Scalar>::epsilon();
    const Scalar tolerance = (eps8 > Scalar(1e-9) ? eps8 : Scalar(1e-9)) * (nearest > 1 ? nearest : Scalar(1));
    if (std::fabs(ratio - nearest) <= tolerance) {
        whole = static_cast<int>(nearest);
        fraction = Scalar(0);
    } else {
        whole = static_cast<int>(std::floor(ratio));
        fraction = ratio - Scalar(whole);
    }
    return whole <= max_whole;
}

template <typename Scalar, int MaxDelay>
class InputDelayLine {
public:
    using VecU = typename HeliDims<Scalar>::VecU;

    /// False if the delay does not fit: 0 <= whole <= MaxDelay, 0 <= fraction < 1, and a
    /// fractional delay needs whole < MaxDelay.
    bool configure(const VecU &trim_input, int whole, Scalar fraction = Scalar(0)) {
        if (whole < 0 || whole > MaxDelay || !(fraction >= 0) || !(fraction < 1)) return false;
        if (fraction > 0 && whole == MaxDelay) return false;
        n_ = whole;
        f_ = fraction;
        slots_ = fraction > 0 ? whole + 1 : (whole > 0 ? whole : 1);
        for (int i = 0; i < MaxDelay + 1; ++i) pending_[i] = -trim_input;
        return true;
    }

    int whole() const { return n_; }
    Scalar fraction() const { return f_; }

    /// The two commands acting during sample k: `late` = u(k - n) acts from f T on, `early`
    /// = u(k - n - 1) before (equal to late when f = 0). Stores u(k) = u_now.
    void exchange(long k, const VecU &u_now, VecU &early, VecU &late) {
        if (f_ == Scalar(0)) {  // a whole delay: slot k mod n holds u(k - n)
            if (n_ == 0) {
                late = early = u_now;
                return;
            }
            VecU &slot = pending_[k % slots_];
            late = slot;
            early = late;
            slot = u_now;
            return;
        }
        // slots_ = n + 1: slot k mod (n + 1) holds u(k - n - 1), the next one u(k - n)
        VecU &oldest = pending_[k % slots_];
        early = oldest;
        late = n_ == 0 ? u_now : pending_[(k + 1) % slots_];
        oldest = u_now;
    }

    /// The input a discrete plant receives during sample k, (1 - f) u(k - n) + f u(k - n - 1)
    /// (exactly u(k - n) for a whole delay); stores u(k) = u_now.
    VecU exchange(long k, const VecU &u_now) {
        VecU early, late;
        exchange(k, u_now, early, late);
        if (f_ == Scalar(0)) return late;
        return (Scalar(1) - f_) * late + f_ * early;
    }

private:
    VecU pending_[MaxDelay + 1];
    int n_ = 1;
    int slots_ = 1;
    Scalar f_ = Scalar(0);
};

}  // namespace dpc::sim
