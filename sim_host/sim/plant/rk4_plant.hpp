// A continuous-time plant x' = f(x, v(t)) integrated by classical RK4 at T/10 per sample,
// with the rotor input v(t) = y(t) + M_d + d(t):
//   - u(k) is held over each sample and delayed by the true delay h_c = (n + f) T, which
//     need not be whole (fractional_delay_line.hpp). The substep that contains the switch
//     at t = kT + h_c is split there, so RK4 never steps across a jump of its input: the
//     delay is exact in continuous time, not rounded to the integration grid;
//   - y(t) is the delayed command through the servo lag (servo_lag.hpp), evaluated in
//     closed form at every RK4 node; tau = 0 passes the command through bit for bit.
// The dynamics f are a policy: LinearAttitudeDynamics (eq. 1, A_c x + B_c v) here, the
// rigid body in nonlinear_plant.hpp. With the linear dynamics, a whole delay and tau = 0
// this computes ContinuousPlant's bits. Header-only, scalar-templated, heap-free.
#pragma once

#include <cmath>

#include "dpc/dims.hpp"
#include "sim/plant/fractional_delay_line.hpp"
#include "sim/plant/servo_lag.hpp"

namespace dpc::sim {

/// Eq. (1): x' = A_c x + B_c v.
template <typename Scalar>
struct LinearAttitudeDynamics {
    using D = HeliDims<Scalar>;
    typename D::MatXX A_c;
    typename D::MatXU B_c;

    typename D::VecX rate(const typename D::VecX &x, const typename D::VecU &input) const { return A_c * x + B_c * input; }
};

template <typename Scalar, int MaxDelay, typename Dynamics>
class Rk4Plant {
public:
    using D = HeliDims<Scalar>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;
    static constexpr int kSubsteps = 10;

    /// Starts at x0 with the servo at rest at the trim command -M_d (the command history
    /// before sample 0). False, and nothing usable, unless T > 0, the delay fits
    /// (0 <= h_c <= MaxDelay T) and the servo time constant is finite and >= 0.
    bool configure(const Dynamics &dynamics, const VecU &trim_input, Scalar sample_period_s,
                   const PlantDelay<Scalar> &delay, Scalar servo_tau_s, const VecX &x0) {
        if (!std::isfinite(sample_period_s) || !(sample_period_s > Scalar(0))) return false;
        if (!delay_.configure(trim_input, delay) || !servo_.configure(servo_tau_s, -trim_input)) return false;
        dynamics_ = dynamics;
        trim_ = trim_input;
        T_ = sample_period_s;
        plan_substeps(delay.fraction);
        x_ = x0;
        k_ = 0;
        return true;
    }

    const VecX &state() const { return x_; }
    long sample() const { return k_; }
    /// y(kT): what the servo delivers at the start of the current sample.
    const VecU &actuator_position() const { return servo_.position(); }

    /// Apply u(k) and integrate over [kT, (k+1)T]; `disturbance.at_time(t)` gives d(t).
    template <typename Disturbance>
    void advance(const VecU &u_now, const Disturbance &disturbance) {
        const typename FractionalDelayLine<Scalar, MaxDelay>::Acting acting = delay_.exchange(k_, u_now);
        const Scalar dt = T_ / Scalar(kSubsteps);
        const Scalar t0 = T_ * Scalar(k_);
        for (int s = 0; s < kSubsteps; ++s) {
            const Scalar t = t0 + dt * Scalar(s);
            if (s == split_substep_) {
                integrate(t, split_first_, acting.before, disturbance);
                integrate(t + split_first_.duration, split_second_, acting.after, disturbance);
            } else {
                integrate(t, whole_, s < switch_substep_ ? acting.before : acting.after, disturbance);
            }
        }
        ++k_;
    }

private:
    /// One RK4 step: its length and the servo's decay over it and over its half.
    struct Piece {
        Scalar duration = Scalar(0);
        LagDecay<Scalar> half, full;
    };

    Piece piece(Scalar duration) const { return Piece{duration, servo_.decay(duration / Scalar(2)), servo_.decay(duration)}; }

    /// Where the switch at f T falls on the grid of substeps: on a node (substeps before it
    /// take the old command) or inside substep s, which is split in two.
    void plan_substeps(Scalar fraction) {
        const Scalar dt = T_ / Scalar(kSubsteps);
        whole_ = piece(dt);
        const Scalar position = fraction * Scalar(kSubsteps);  // [substeps] in [0, kSubsteps)
        const int s = static_cast<int>(std::floor(position));
        const Scalar first = fraction * T_ - dt * Scalar(s), second = dt * Scalar(s + 1) - fraction * T_;
        if (position == Scalar(s) || !(first > Scalar(0)) || !(second > Scalar(0))) {
            switch_substep_ = static_cast<int>(std::nearbyint(position));  // a node, to rounding
            split_substep_ = -1;
            return;
        }
        switch_substep_ = s + 1;
        split_substep_ = s;
        split_first_ = piece(first);
        split_second_ = piece(second);
    }

    template <typename Disturbance>
    void integrate(Scalar t, const Piece &p, const VecU &held, const Disturbance &disturbance) {
        const Scalar h = p.duration;
        const VecU d0 = disturbance.at_time(t);
        const VecU dm = disturbance.at_time(t + h / Scalar(2));
        const VecU d1 = disturbance.at_time(t + h);
        const VecU y0 = servo_.output_at_start(held);
        const VecU ym = servo_.output_after(p.half, held);
        const VecU y1 = servo_.output_after(p.full, held);
        const VecX k1 = dynamics_.rate(x_, (y0 + trim_) + d0);
        const VecX k2 = dynamics_.rate(x_ + (h / Scalar(2)) * k1, (ym + trim_) + dm);
        const VecX k3 = dynamics_.rate(x_ + (h / Scalar(2)) * k2, (ym + trim_) + dm);
        const VecX k4 = dynamics_.rate(x_ + h * k3, (y1 + trim_) + d1);
        x_ += (h / Scalar(6)) * (k1 + Scalar(2) * k2 + Scalar(2) * k3 + k4);
        servo_.settle(p.full, held);
    }

    Dynamics dynamics_{};
    VecU trim_ = VecU::Zero();
    FractionalDelayLine<Scalar, MaxDelay> delay_;
    ServoLag<Scalar> servo_;
    Piece whole_, split_first_, split_second_;
    int switch_substep_ = 0;  ///< substeps before it take the old command
    int split_substep_ = -1;  ///< the substep cut at the switch, or -1
    VecX x_ = VecX::Zero();
    Scalar T_ = Scalar(0);
    long k_ = 0;
};

/// The continuous plant of eq. (1): the linear model by RK4, exact delay, optional lag.
template <typename Scalar, int MaxDelay>
using ContinuousPlant = Rk4Plant<Scalar, MaxDelay, LinearAttitudeDynamics<Scalar>>;

}  // namespace dpc::sim
