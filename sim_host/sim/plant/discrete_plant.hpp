// The discrete plant of MODEL.md section 2, eq. (4), with the input delay living here:
//   x(k+1) = A x(k) + B [u_p(k) + M_d + d(k)],   u(j) = -M_d for j < 0,
// where u_p(k) = u(k - h_p) for a whole delay and the blend of the two neighbouring
// commands for a fractional one (input_delay_line.hpp).
#pragma once

#include "dpc/dims.hpp"
#include "sim/plant/input_delay_line.hpp"

namespace dpc::sim {

template <typename Scalar, int MaxDelay>
class DiscretePlant {
public:
    using D = HeliDims<Scalar>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;

    /// False if the delay does not fit (see InputDelayLine::configure).
    bool configure(const typename D::MatXX &A, const typename D::MatXU &B, const VecU &trim_input, int delay_steps,
                   const VecX &x0, Scalar delay_fraction = Scalar(0)) {
        if (!delay_.configure(trim_input, delay_steps, delay_fraction)) return false;
        A_ = A;
        B_ = B;
        trim_ = trim_input;
        x_ = x0;
        k_ = 0;
        return true;
    }

    const VecX &state() const { return x_; }
    long sample() const { return k_; }

    /// Apply u(k) (it reaches the dynamics h_p samples later) and advance to k+1 under
    /// d(k) = disturbance.at_sample(k).
    template <typename Disturbance>
    void advance(const VecU &u_now, const Disturbance &disturbance) {
        const VecU acting = delay_.exchange(k_, u_now);
        x_ = A_ * x_ + B_ * (acting + trim_ + disturbance.at_sample(k_));
        ++k_;
    }

private:
    typename D::MatXX A_;
    typename D::MatXU B_;
    VecU trim_;
    InputDelayLine<Scalar, MaxDelay> delay_;
    VecX x_ = VecX::Zero();
    long k_ = 0;
};

}  // namespace dpc::sim
