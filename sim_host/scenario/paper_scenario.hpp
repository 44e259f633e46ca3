// The paper's Sec. IV scenario (MODEL.md section 5): the attitude reference and the
// disturbance. Plain math, templated on the scalar so the target image can run it too
// (in float it uses portable_trig.hpp, so host and target compute the same bits).
#pragma once

#include <cmath>

#include "dpc/dims.hpp"
#include "portable_trig.hpp"

namespace dpc::sim {

/// x_d(k) = [p_d; dp_d/dt] with p_d = [5 sin(pi f t), 10 sin(2 pi f t), 10] deg, f = 1/20 Hz.
template <typename Scalar>
struct PaperReference {
    Scalar sample_period_s;  ///< [s] T

    /// [rad, rad/s] the desired state at sample k (t = k T).
    typename HeliDims<Scalar>::VecX at_sample(long k) const {
        const Scalar pi = Scalar(3.14159265358979323846);
        const Scalar deg = pi / Scalar(180);
        const Scalar f_Hz = Scalar(1) / Scalar(20);
        const Scalar t = sample_period_s * Scalar(k);
        const Scalar w1 = pi * f_Hz, w2 = Scalar(2) * pi * f_Hz;  // [rad/s]
        typename HeliDims<Scalar>::VecX xd;
        xd << Scalar(5) * deg * scenario_sin(w1 * t), Scalar(10) * deg * scenario_sin(w2 * t), Scalar(10) * deg,
            Scalar(5) * deg * w1 * scenario_cos(w1 * t), Scalar(10) * deg * w2 * scenario_cos(w2 * t), Scalar(0);
        return xd;
    }
};

/// d(k) = 0.01 sin(0.001 pi k) [1 1 1]^T in input units; as a function of time,
/// d(t) = 0.01 sin(0.001 pi t / T), so that d(t = kT) = d(k).
template <typename Scalar>
struct PaperDisturbance {
    Scalar sample_period_s;          ///< [s] T
    Scalar amplitude = Scalar(0.01);  ///< [input units]

    using VecU = typename HeliDims<Scalar>::VecU;

    VecU at_time(Scalar t_s) const { return at_fractional_sample(t_s / sample_period_s); }
    VecU at_sample(long k) const { return at_fractional_sample(Scalar(k)); }

private:
    VecU at_fractional_sample(Scalar k) const {
        const Scalar pi = Scalar(3.14159265358979323846);
        return VecU::Constant(amplitude * scenario_sin(Scalar(0.001) * pi * k));
    }
};

}  // namespace dpc::sim
