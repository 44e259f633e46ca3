// The plant of a study behind one interface: the study's own helicopter (which may differ
// from the controller's model), discrete (MODEL.md section 2) or continuous (eq. 1 by
// RK4), with its true input delay inside, its input gain, and the study's disturbance.
// dpc_sim runs it in double; the HAL's simulated airframe runs it in float, on the host and
// on the target.
#pragma once

#include "dpc/status.hpp"
#include "sim/plant/continuous_plant.hpp"
#include "sim/plant/discrete_plant.hpp"
#include "sim/study.hpp"
#include "sim/study_controller.hpp"

namespace dpc::sim {

template <typename Scalar, int MaxDelay>
class StudyPlant {
public:
    using D = HeliDims<Scalar>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;

    /// Starts at x = 0 with the trim -M_d in the delay line. Ok; the model's status for a
    /// helicopter it rejects (the discretization's for the discrete plant); BadSamplePeriod;
    /// DelayOutOfRange unless 0 <= h_p <= MaxDelay samples; NonFiniteConfig for an input
    /// gain that is not finite.
    Status configure(const Study<Scalar> &study) {
        const PlantSettings<Scalar> &p = study.plant;
        const Scalar T = study.sample_period_s;
        if (!std::isfinite(T) || !(T > 0)) return Status::BadSamplePeriod;
        if (!std::isfinite(p.input_gain)) return Status::NonFiniteConfig;
        int whole = 0;
        Scalar fraction = Scalar(0);
        if (!split_delay(p.delay_s, T, MaxDelay, whole, fraction)) return Status::DelayOutOfRange;
        typename D::MatXX A_c;
        typename D::MatXU B_c;
        const Status model = continuous_heli_model(p.heli, A_c, B_c);
        if (!ok(model)) return model;
        if (p.input_gain != Scalar(1)) B_c *= p.input_gain;
        kind_ = p.kind;
        disturbance_.assign(study.disturbance, T);
        const VecU trim = trim_disturbance_input(p.heli);
        const VecX x0 = VecX::Zero();
        if (kind_ == PlantKind::Continuous)
            return continuous_.configure(A_c, B_c, trim, T, whole, x0, fraction) ? Status::Ok : Status::DelayOutOfRange;
        typename D::MatXX A;
        typename D::MatXU B;
        const Status s = discretize<Scalar, 6, 3>(A_c, B_c, T, p.discretization, A, B);
        if (!ok(s)) return s;
        return discrete_.configure(A, B, trim, whole, x0, fraction) ? Status::Ok : Status::DelayOutOfRange;
    }

    const VecX &state() const { return kind_ == PlantKind::Discrete ? discrete_.state() : continuous_.state(); }
    long sample() const { return kind_ == PlantKind::Discrete ? discrete_.sample() : continuous_.sample(); }
    /// d(k), the disturbance acting during sample k.
    VecU disturbance(long k) const { return disturbance_.at_sample(k); }

    /// Apply u(k) (it acts h_p samples later) and advance to sample k + 1.
    void advance(const VecU &u) {
        if (kind_ == PlantKind::Discrete)
            discrete_.advance(u, disturbance_);
        else
            continuous_.advance(u, disturbance_);
    }

private:
    PlantKind kind_ = PlantKind::Discrete;
    Disturbance<Scalar> disturbance_;
    DiscretePlant<Scalar, MaxDelay> discrete_;
    ContinuousPlant<Scalar, MaxDelay> continuous_;
};

}  // namespace dpc::sim
