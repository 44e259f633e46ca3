// The plant of a study behind one interface: the study's own helicopter (which may differ
// from the controller's model), discrete (MODEL.md section 2), continuous (eq. 1 by RK4) or
// nonlinear (the rigid body by RK4), with its true input delay inside, its input gain, its
// actuator lag and the study's disturbance. dpc_sim runs it in double; the HAL's simulated
// airframe runs it in float, on the host and on the target.
#pragma once

#include "dpc/status.hpp"
#include "sim/plant/discrete_plant.hpp"
#include "sim/plant/nonlinear_plant.hpp"
#include "sim/plant/rk4_plant.hpp"
#include "sim/study.hpp"
#include "sim/study_controller.hpp"

namespace dpc::sim {

template <typename Scalar, int MaxDelay>
class StudyPlant {
public:
    using D = HeliDims<Scalar>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;

    /// Starts at x = 0 with the trim -M_d in the delay line (and the actuator). Ok; the
    /// model's status for a helicopter it rejects (the discretization's for the discrete
    /// plant); BadSamplePeriod; DelayOutOfRange unless 0 <= h_p <= MaxDelay samples;
    /// NonFiniteConfig for an input gain or a servo lag that is not finite (or negative).
    Status configure(const Study<Scalar> &study) {
        const PlantSettings<Scalar> &p = study.plant;
        const Scalar T = study.sample_period_s;
        if (!std::isfinite(T) || !(T > 0)) return Status::BadSamplePeriod;
        if (!std::isfinite(p.input_gain) || !std::isfinite(p.servo_tau_s) || !(p.servo_tau_s >= 0))
            return Status::NonFiniteConfig;
        PlantDelay<Scalar> delay;
        if (!plant_delay_from_seconds(p.delay_s, T, delay) || delay.whole_samples > MaxDelay)
            return Status::DelayOutOfRange;
        typename D::MatXX A_c;
        typename D::MatXU B_c;
        const Status model = continuous_heli_model(p.heli, A_c, B_c);
        if (!ok(model)) return model;
        if (p.input_gain != Scalar(1)) B_c *= p.input_gain;
        kind_ = p.kind;
        disturbance_.assign(study.disturbance, T);
        const VecU trim = trim_disturbance_input(p.heli);
        const VecX x0 = VecX::Zero();
        bool fits = false;
        if (kind_ == PlantKind::Continuous) {
            fits = continuous_.configure(LinearAttitudeDynamics<Scalar>{A_c, B_c}, trim, T, delay, p.servo_tau_s, x0);
        } else if (kind_ == PlantKind::Nonlinear) {
            fits = nonlinear_.configure(A_c, B_c, inertia_tensor_kg_m2(p.heli), trim, T, delay, x0, p.servo_tau_s);
        } else {
            typename D::MatXX A;
            typename D::MatXU B;
            const Status s = discretize<Scalar, 6, 3>(A_c, B_c, T, p.discretization, A, B);
            if (!ok(s)) return s;
            fits = discrete_.configure(A, B, trim, delay, x0, T, p.servo_tau_s);
        }
        return fits ? Status::Ok : Status::DelayOutOfRange;
    }

    const VecX &state() const {
        return kind_ == PlantKind::Discrete ? discrete_.state()
                                            : kind_ == PlantKind::Continuous ? continuous_.state() : nonlinear_.state();
    }
    long sample() const {
        return kind_ == PlantKind::Discrete ? discrete_.sample()
                                            : kind_ == PlantKind::Continuous ? continuous_.sample() : nonlinear_.sample();
    }
    /// d(k), the disturbance acting during sample k.
    VecU disturbance(long k) const { return disturbance_.at_sample(k); }

    /// Apply u(k) (it acts h_p samples later) and advance to sample k + 1.
    void advance(const VecU &u) {
        if (kind_ == PlantKind::Discrete)
            discrete_.advance(u, disturbance_);
        else if (kind_ == PlantKind::Continuous)
            continuous_.advance(u, disturbance_);
        else
            nonlinear_.advance(u, disturbance_);
    }

private:
    PlantKind kind_ = PlantKind::Discrete;
    Disturbance<Scalar> disturbance_;
    DiscretePlant<Scalar, MaxDelay> discrete_;
    ContinuousPlant<Scalar, MaxDelay> continuous_;
    NonlinearPlant<Scalar, MaxDelay> nonlinear_;
};

}  // namespace dpc::sim
