// The discrete plant of MODEL.md section 2, eq. (4), with the input delay living here:
//   x(k+1) = A x(k) + B [v(k) + M_d + d(k)],   u(j) = -M_d for j < 0,
// where v(k) is the delayed command: u(k - h_p) for a whole delay, and for h_p = n + f the
// blend (1 - f) u(k - n) + f u(k - n - 1) of the two commands acting during the sample
// (fractional_delay_line.hpp), passed through the optional actuator lag (the mean of its
// response over the sample, servo_lag.hpp; tau = 0 is the identity).
#pragma once

#include "dpc/dims.hpp"
#include "sim/plant/fractional_delay_line.hpp"
#include "sim/plant/servo_lag.hpp"

namespace dpc::sim {

template <typename Scalar, int MaxDelay>
class DiscretePlant {
public:
    using D = HeliDims<Scalar>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;

    /// False if the delay does not fit (FractionalDelayLine::configure), T <= 0 or tau is
    /// negative or not finite.
    bool configure(const typename D::MatXX &A, const typename D::MatXU &B, const VecU &trim_input,
                   const PlantDelay<Scalar> &delay, const VecX &x0, Scalar sample_period_s = Scalar(1),
                   Scalar servo_tau_s = Scalar(0)) {
        if (!delay_.configure(trim_input, delay) || !servo_.configure(servo_tau_s, sample_period_s, -trim_input))
            return false;
        lagged_ = servo_tau_s > Scalar(0);
        A_ = A;
        B_ = B;
        trim_ = trim_input;
        x_ = x0;
        k_ = 0;
        return true;
    }
    /// A whole delay of delay_steps samples.
    bool configure(const typename D::MatXX &A, const typename D::MatXU &B, const VecU &trim_input, int delay_steps,
                   const VecX &x0) {
        return configure(A, B, trim_input, PlantDelay<Scalar>::whole(delay_steps), x0);
    }

    const VecX &state() const { return x_; }
    long sample() const { return k_; }

    /// Apply u(k) (it reaches the dynamics h_p samples later) and advance to k+1 under
    /// d(k) = disturbance.at_sample(k).
    template <typename Disturbance>
    void advance(const VecU &u_now, const Disturbance &disturbance) {
        const typename FractionalDelayLine<Scalar, MaxDelay>::Acting a = delay_.exchange(k_, u_now);
        const Scalar f = a.switch_fraction;
        VecU acting = f == Scalar(0) ? a.after : VecU((Scalar(1) - f) * a.after + f * a.before);
        if (lagged_) acting = servo_.filter(acting);
        x_ = A_ * x_ + B_ * (acting + trim_ + disturbance.at_sample(k_));
        ++k_;
    }

private:
    typename D::MatXX A_;
    typename D::MatXU B_;
    VecU trim_;
    FractionalDelayLine<Scalar, MaxDelay> delay_;
    SampledServoLag<Scalar> servo_;
    bool lagged_ = false;
    VecX x_ = VecX::Zero();
    long k_ = 0;
};

}  // namespace dpc::sim
