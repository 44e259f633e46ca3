// First-order actuator lag in front of the plant, which the controller does not model:
//   tau y'(t) = u(t) - y(t)   per input channel,
// u the command, y what the actuator delivers. Over an interval of length dt with the
// command held at u, the exact solution is
//   y(t0 + s) = u + (y(t0) - u) e^(-s/tau),
//   mean of y over the interval = u + (y(t0) - u) (tau/dt)(1 - e^(-dt/tau)).
// Continuous plants evaluate y at their integration nodes from the first formula, so the
// lag is exact in continuous time whatever the step (no stiffness for a small tau). A
// discrete plant, whose input term B v(k) stands for an input held over the sample, gets
// the mean: the constant with the same integral over the sample, so that an integrating
// plant receives exactly the impulse the lagged command delivers.
// tau = 0 is the identity, bit for bit: the command passes through untouched.
// The lag and the plant's pure delay commute (both are linear and time-invariant and start
// from the same trim), so the order in which a plant applies them does not matter.
#pragma once

#include <cmath>

#include "dpc/dims.hpp"

namespace dpc::sim {

/// How much of y - u an interval of length dt leaves, at its end and in its mean.
template <typename Scalar>
struct LagDecay {
    Scalar remaining = Scalar(0);       ///< e^(-dt/tau)
    Scalar mean_remaining = Scalar(0);  ///< (tau/dt)(1 - e^(-dt/tau))
};

template <typename Scalar>
class ServoLag {
public:
    using VecU = typename HeliDims<Scalar>::VecU;

    /// False (nothing changed) unless tau is finite and >= 0. position is y at the start.
    bool configure(Scalar tau_s, const VecU &position) {
        if (!std::isfinite(tau_s) || !(tau_s >= Scalar(0))) return false;
        tau_ = tau_s;
        y_ = position;
        return true;
    }

    bool is_identity() const { return tau_ == Scalar(0); }
    Scalar time_constant_s() const { return tau_; }
    /// y at the end of the last interval settled.
    const VecU &position() const { return y_; }

    /// Init-time: the decay over an interval of duration_s > 0 (exp and expm1 live here,
    /// not in the real-time path).
    LagDecay<Scalar> decay(Scalar duration_s) const {
        if (is_identity()) return LagDecay<Scalar>{};
        const Scalar x = duration_s / tau_;
        return LagDecay<Scalar>{std::exp(-x), -std::expm1(-x) / x};
    }

    /// y at the start of an interval with the command held at u.
    VecU output_at_start(const VecU &u) const { return is_identity() ? u : y_; }

    /// y at the end of an interval with the command held at u (y itself is not advanced).
    VecU output_after(const LagDecay<Scalar> &decay, const VecU &u) const {
        if (is_identity()) return u;
        return u + (y_ - u) * decay.remaining;
    }

    /// The mean of y over an interval with the command held at u.
    VecU mean_over(const LagDecay<Scalar> &decay, const VecU &u) const {
        if (is_identity()) return u;
        return u + (y_ - u) * decay.mean_remaining;
    }

    /// Advances y over an interval with the command held at u.
    void settle(const LagDecay<Scalar> &decay, const VecU &u) { y_ = output_after(decay, u); }

private:
    Scalar tau_ = Scalar(0);
    VecU y_ = VecU::Zero();
};

/// The lag in front of a discrete plant: one call per sample, the command held over it.
template <typename Scalar>
class SampledServoLag {
public:
    using VecU = typename HeliDims<Scalar>::VecU;

    /// False unless tau is finite and >= 0 and T > 0. position is y at sample 0: the trim
    /// command -M_d, for a plant that starts in trim.
    bool configure(Scalar tau_s, Scalar sample_period_s, const VecU &position) {
        if (!std::isfinite(sample_period_s) || !(sample_period_s > Scalar(0))) return false;
        ServoLag<Scalar> lag;
        if (!lag.configure(tau_s, position)) return false;
        lag_ = lag;
        over_sample_ = lag_.decay(sample_period_s);
        return true;
    }

    /// What the plant receives for command u(k): the mean of y over sample k. y then
    /// advances to its value at (k+1) T.
    VecU filter(const VecU &u) {
        VecU mean = lag_.mean_over(over_sample_, u);
        lag_.settle(over_sample_, u);
        return mean;
    }

    const VecU &position() const { return lag_.position(); }

private:
    ServoLag<Scalar> lag_;
    LagDecay<Scalar> over_sample_;
};

}  // namespace dpc::sim
