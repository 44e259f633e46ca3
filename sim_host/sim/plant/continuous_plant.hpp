// The continuous plant, eq. (1): x' = A_c x + B_c [u(t - h_c) + M_d + d(t)], integrated
// with classical RK4 at T/10 per sample. The commands are held over each sample (zero-order
// hold) and delayed by exactly the true delay h_p T: with h_p = n + f, u(k - n - 1) acts
// over [kT, kT + fT) and u(k - n) over [kT + fT, (k+1)T), and the RK4 substep that holds
// the switch is split there. A model-mismatch case for a controller designed on the Euler
// model.
#pragma once

#include "dpc/compiler.hpp"
#include "dpc/dims.hpp"
#include "sim/plant/input_delay_line.hpp"

namespace dpc::sim {

template <typename Scalar, int MaxDelay>
class ContinuousPlant {
public:
    using D = HeliDims<Scalar>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;
    static constexpr int kSubsteps = 10;

    bool configure(const typename D::MatXX &A_c, const typename D::MatXU &B_c, const VecU &trim_input,
                   Scalar sample_period_s, int delay_steps, const VecX &x0, Scalar delay_fraction = Scalar(0)) {
        if (!(sample_period_s > 0) || !delay_.configure(trim_input, delay_steps, delay_fraction)) return false;
        A_c_ = A_c;
        B_c_ = B_c;
        trim_ = trim_input;
        T_ = sample_period_s;
        x_ = x0;
        k_ = 0;
        return true;
    }

    const VecX &state() const { return x_; }
    long sample() const { return k_; }

    /// Apply u(k) and integrate over [kT, (k+1)T]; `disturbance.at_time(t)` gives d(t).
    template <typename Disturbance>
    void advance(const VecU &u_now, const Disturbance &disturbance) {
        VecU early, late;
        delay_.exchange(k_, u_now, early, late);
        const VecU held_early = early + trim_, held = late + trim_;  // u(t - h_c) + M_d
        const Scalar dt = T_ / Scalar(kSubsteps);
        const Scalar t0 = T_ * Scalar(k_);
        const Scalar f = delay_.fraction();
        const Scalar t_switch = t0 + f * T_;
        for (int s = 0; s < kSubsteps; ++s) {
            const Scalar t = t0 + dt * Scalar(s);
            const Scalar t_end = t0 + dt * Scalar(s + 1);
            if (f > Scalar(0) && t < t_switch && t_switch < t_end) {  // the command switches inside
                rk4(t, t_switch - t, held_early, disturbance);
                rk4(t_switch, t_end - t_switch, held, disturbance);
                continue;
            }
            rk4(t, dt, f > Scalar(0) && t < t_switch ? held_early : held, disturbance);
        }
        ++k_;
    }

private:
    VecX rate(const VecX &x, const VecU &input) const { return A_c_ * x + B_c_ * input; }

    /// Inlined: the target's float build contracts a*b + c across it as it did in one body.
    template <typename Disturbance>
    DPC_ALWAYS_INLINE void rk4(Scalar t, Scalar dt, const VecU &held, const Disturbance &disturbance) {
        const VecU d0 = disturbance.at_time(t);
        const VecU dm = disturbance.at_time(t + dt / Scalar(2));
        const VecU d1 = disturbance.at_time(t + dt);
        const VecX k1 = rate(x_, held + d0);
        const VecX k2 = rate(x_ + (dt / Scalar(2)) * k1, held + dm);
        const VecX k3 = rate(x_ + (dt / Scalar(2)) * k2, held + dm);
        const VecX k4 = rate(x_ + dt * k3, held + d1);
        x_ += (dt / Scalar(6)) * (k1 + Scalar(2) * k2 + Scalar(2) * k3 + k4);
    }

    typename D::MatXX A_c_;
    typename D::MatXU B_c_;
    VecU trim_;
    InputDelayLine<Scalar, MaxDelay> delay_;
    VecX x_ = VecX::Zero();
    Scalar T_ = Scalar(0);
    long k_ = 0;
};

}  // namespace dpc::sim
