// The plant's true input delay as a time, not only a whole number of samples:
// h_c = (n + f) T with n whole and 0 <= f < 1. The command u(j), issued at t = jT, reaches
// the rotor at t = jT + h_c, so during sample k the rotor receives
//   u(k - n - 1) on [kT, kT + fT)   and   u(k - n) on [kT + fT, (k+1)T),
// with u(j) = -M_d (the trim) for j < 0. A continuous plant integrates the two pieces
// separately, which makes the delay exact in continuous time: the held command switches
// at t = kT + h_c and at no other instant. With f = 0 this is InputDelayLine's u(k - h).
#pragma once

#include <cmath>

#include "dpc/config_check.hpp"
#include "dpc/dims.hpp"

namespace dpc::sim {

/// h_c = (whole_samples + fraction) T.
template <typename Scalar>
struct PlantDelay {
    int whole_samples = 0;        ///< [samples] n >= 0
    Scalar fraction = Scalar(0);  ///< [samples] f, 0 <= f < 1

    static PlantDelay whole(int samples) { return PlantDelay{samples, Scalar(0)}; }
};

/// The plant delay of delay_s seconds at sample period T. A quotient that the controller's
/// rule accepts as whole (dpc::delay_steps_from_seconds: 1e-9 relative, or 8 roundings of
/// Scalar) is taken as exactly whole, so that 0.3 s at 0.01 s is 30 samples and not
/// 29.999999999999996. Zero and delays shorter than a sample are valid for a plant.
/// False for a non-finite or negative delay or a bad sample period; out is then unchanged.
template <typename Scalar>
bool plant_delay_from_seconds(Scalar delay_s, Scalar sample_period_s, PlantDelay<Scalar> &out) {
    if (!std::isfinite(sample_period_s) || !(sample_period_s > 0)) return false;
    if (!std::isfinite(delay_s) || !(delay_s >= 0)) return false;
    int whole = 0;
    if (delay_s == Scalar(0) || ok(delay_steps_from_seconds(delay_s, sample_period_s, whole))) {
        out = PlantDelay<Scalar>{whole, Scalar(0)};
        return true;
    }
    const Scalar ratio = delay_s / sample_period_s;
    if (!(ratio < Scalar(1 << 30))) return false;
    const Scalar n = std::floor(ratio);
    out = PlantDelay<Scalar>{static_cast<int>(n), ratio - n};
    return true;
}

template <typename Scalar, int MaxDelay>
class FractionalDelayLine {
public:
    using VecU = typename HeliDims<Scalar>::VecU;

    /// The two commands reaching the rotor during one sample and where they switch.
    struct Acting {
        VecU before;             ///< u(k - n - 1), on [kT, kT + fT)
        VecU after;              ///< u(k - n), on [kT + fT, (k+1)T)
        Scalar switch_fraction;  ///< f: the switch at t = kT + f T
    };

    /// False unless 0 <= n, n + f <= MaxDelay and 0 <= f < 1.
    bool configure(const VecU &trim_input, const PlantDelay<Scalar> &delay) {
        const Scalar f = delay.fraction;
        if (delay.whole_samples < 0 || !(f >= Scalar(0) && f < Scalar(1))) return false;
        if (delay.whole_samples > MaxDelay || (delay.whole_samples == MaxDelay && f > Scalar(0))) return false;
        slots_ = delay.whole_samples + 1;
        fraction_ = f;
        for (int i = 0; i < MaxDelay + 1; ++i) pending_[i] = -trim_input;
        return true;
    }

    Scalar switch_fraction() const { return fraction_; }

    /// Stores u(k) and returns what acts during sample k. The slot of u(k - n - 1) is
    /// the one u(k) takes over, since n + 1 slots hold u(k - n) .. u(k).
    Acting exchange(long k, const VecU &u_now) {
        VecU &slot = pending_[k % slots_];
        const VecU before = slot;
        slot = u_now;
        return Acting{before, pending_[(k + 1) % slots_], fraction_};
    }

private:
    VecU pending_[MaxDelay + 1];
    int slots_ = 1;
    Scalar fraction_ = Scalar(0);
};

}  // namespace dpc::sim
