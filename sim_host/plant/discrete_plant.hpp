// The discrete plant of MODEL.md section 2, eq. (4), with the input delay living here:
//   x(k+1) = A x(k) + B [u(k-h) + M_d + d(k)],   u(j) = -M_d for j < 0.
// Written independently of the controller's histories (a plain FIFO slot k mod h), so a
// delay error on either side cannot cancel out in a test.
#pragma once

#include "dpc/dims.hpp"

namespace dpc::sim {

template <typename Scalar, int MaxDelay>
class DiscretePlant {
public:
    using D = HeliDims<Scalar>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;

    /// False if the delay does not fit (1 <= h <= MaxDelay).
    bool configure(const typename D::MatXX &A, const typename D::MatXU &B, const VecU &trim_input, int delay_steps,
                   const VecX &x0) {
        if (delay_steps < 1 || delay_steps > MaxDelay) return false;
        A_ = A;
        B_ = B;
        trim_ = trim_input;
        h_ = delay_steps;
        x_ = x0;
        k_ = 0;
        for (int i = 0; i < MaxDelay; ++i) pending_[i] = -trim_input;
        return true;
    }

    const VecX &state() const { return x_; }
    long sample() const { return k_; }

    /// The input reaching the plant during the current sample: u(k-h).
    const VecU &delayed_input() const { return pending_[k_ % h_]; }

    /// Apply u(k) (it reaches the dynamics h samples later) and advance to k+1 under
    /// d(k) = disturbance.at_sample(k).
    template <typename Disturbance>
    void advance(const VecU &u_now, const Disturbance &disturbance) {
        VecU &slot = pending_[k_ % h_];  // holds u(k-h) until overwritten with u(k)
        const VecU acting = slot;
        slot = u_now;
        x_ = A_ * x_ + B_ * (acting + trim_ + disturbance.at_sample(k_));
        ++k_;
    }

private:
    typename D::MatXX A_;
    typename D::MatXU B_;
    VecU trim_;
    VecU pending_[MaxDelay];
    VecX x_;
    int h_ = 1;
    long k_ = 0;
};

}  // namespace dpc::sim
