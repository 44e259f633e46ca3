// The plant of the paper's study behind one interface: the helicopter model built from its
// physical parameters, discrete (MODEL.md section 2) or continuous (eq. 1 by RK4), with
// the input delay inside and a disturbance acting. dpc_sim runs it in double; the HAL's
// simulated airframe runs it in float, on the host and on the target.
#pragma once

#include "continuous_plant.hpp"
#include "discrete_plant.hpp"
#include "dpc/discretize.hpp"
#include "dpc/heli_model.hpp"
#include "dpc/status.hpp"
#include "paper_scenario.hpp"

namespace dpc::sim {

enum class PlantKind { Discrete, Continuous };

template <typename Scalar, int MaxDelay>
class PaperPlant {
public:
    using D = HeliDims<Scalar>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;

    /// Starts at x = 0 with the trim -M_d in the delay line. Ok; the model's status for
    /// parameters it rejects (the discretization's for the discrete plant); or
    /// DelayOutOfRange unless 1 <= delay_steps <= MaxDelay.
    Status configure(PlantKind kind, const HeliParams<Scalar> &heli, Scalar sample_period_s,
                     Discretization discretization, int delay_steps, const PaperDisturbance<Scalar> &disturbance) {
        typename D::MatXX A_c, A;
        typename D::MatXU B_c, B;
        const Status model = continuous_heli_model(heli, A_c, B_c);
        if (!ok(model)) return model;
        kind_ = kind;
        disturbance_ = disturbance;
        const VecU trim = trim_disturbance_input(heli);
        const VecX x0 = VecX::Zero();
        if (kind == PlantKind::Continuous)
            return continuous_.configure(A_c, B_c, trim, sample_period_s, delay_steps, x0) ? Status::Ok
                                                                                           : Status::DelayOutOfRange;
        const Status s = discretize<Scalar, 6, 3>(A_c, B_c, sample_period_s, discretization, A, B);
        if (!ok(s)) return s;
        return discrete_.configure(A, B, trim, delay_steps, x0) ? Status::Ok : Status::DelayOutOfRange;
    }

    const VecX &state() const { return kind_ == PlantKind::Discrete ? discrete_.state() : continuous_.state(); }
    long sample() const { return kind_ == PlantKind::Discrete ? discrete_.sample() : continuous_.sample(); }
    /// d(k), the disturbance acting during sample k.
    VecU disturbance(long k) const { return disturbance_.at_sample(k); }

    /// Apply u(k) (it acts h samples later) and advance to sample k + 1.
    void advance(const VecU &u) {
        if (kind_ == PlantKind::Discrete)
            discrete_.advance(u, disturbance_);
        else
            continuous_.advance(u, disturbance_);
    }

private:
    PlantKind kind_ = PlantKind::Discrete;
    PaperDisturbance<Scalar> disturbance_{Scalar(0.01)};
    DiscretePlant<Scalar, MaxDelay> discrete_;
    ContinuousPlant<Scalar, MaxDelay> continuous_;
};

}  // namespace dpc::sim
