// The nonlinear airframe: the rotor moments of MODEL.md section 1 acting on a rigid body.
//
// What is kept linear. The linear model's angular-acceleration rows are
//   omega' = A_w x + B_w v,   A_w = [0_3, -(kappa / (Omega gamma)) I_H^-1 D],  B_w = kappa I_H^-1 G,
// with v = u(t - h_c) + M_d + d(t) (A_w, B_w the lower halves of A_c, B_c). They are
// Euler's equation linearized at hover, I_H omega' = M, so the moment the model stands for is
//   M = I_H (A_w x + B_w v) = -(kappa / (Omega gamma)) D omega + kappa G v.
// That moment is the rotor's (quasi-steady flapping: hub spring and thrust offset in kappa,
// aerodynamic damping and cross-coupling in D, cyclic mixing and the tail rotor in G, the
// counter torque M_d and the disturbance d), linear in the body rates and the input and
// independent of the attitude. This plant keeps it exactly.
//
// What is not. The two things the linearization dropped are restored:
//   - Euler's equations with the full inertia tensor: I_H omega' = M - omega x (I_H omega),
//     so omega' = (A_w x + B_w v) - I_H^-1 (omega x I_H omega): the gyroscopic coupling,
//     quadratic in the rates (Ixz couples roll and yaw, Ixx << Iyy ~ Izz couples the axes);
//   - ZYX Euler-angle kinematics (rigid_body.hpp) instead of the identity [phi' theta' psi']
//     = omega of A_c's upper rows: products of the rates with sines, cosines and tangents
//     of the angles.
// Both differences are of second order in the amplitude (omega x I_H omega is quadratic;
// the kinematics are the identity plus terms like r theta), so at small angles and rates
// the two plants agree with a gap that shrinks with the square of the amplitude.
// Still not modelled, as in the linear model: gravity (no moment about the CG),
// translation, rotor-speed changes and the flapping states. Singular at theta = +-90 deg.
//
// Integration: RK4 at T/10, the command held over each sample, delayed by exactly the
// true delay (which may be fractional) and passed through the servo lag (rk4_plant.hpp).
#pragma once

#include <Eigen/Cholesky>

#include "dpc/dims.hpp"
#include "dpc/finite.hpp"
#include "sim/plant/rigid_body.hpp"
#include "sim/plant/rk4_plant.hpp"

namespace dpc::sim {

template <typename Scalar>
class RigidBodyAttitudeDynamics {
public:
    using D = HeliDims<Scalar>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;

    /// False unless every entry is finite, A_c and B_c have the helicopter model's upper
    /// rows ([0_3, I_3] and 0: the small-angle kinematics this plant replaces), and the
    /// inertia is symmetric positive definite.
    bool configure(const typename D::MatXX &A_c, const typename D::MatXU &B_c, const Mat3<Scalar> &inertia_kg_m2) {
        if (!all_finite(A_c) || !all_finite(B_c) || !all_finite(inertia_kg_m2)) return false;
        const bool small_angle_kinematics = A_c.template topLeftCorner<3, 3>().isZero(Scalar(0)) &&
                                            A_c.template topRightCorner<3, 3>().isIdentity(Scalar(0)) &&
                                            B_c.template topRows<3>().isZero(Scalar(0));
        if (!small_angle_kinematics || !(inertia_kg_m2 == inertia_kg_m2.transpose())) return false;
        const Eigen::LLT<Mat3<Scalar>> cholesky(inertia_kg_m2);
        if (cholesky.info() != Eigen::Success) return false;
        A_c_ = A_c;
        B_c_ = B_c;
        inertia_ = inertia_kg_m2;
        inertia_inverse_ = inertia_kg_m2.inverse();
        return all_finite(inertia_inverse_);
    }

    /// x' at state x under rotor input v = u(t - h_c) + M_d + d.
    VecX rate(const VecX &x, const VecU &input) const {
        const VecX linear = A_c_ * x + B_c_ * input;  // lower half: I_H^-1 M, as the linear plant has it
        const Vec3<Scalar> omega = x.template tail<3>();
        VecX x_dot;
        x_dot.template head<3>() = euler_zyx_rates(x(0), x(1), omega);
        x_dot.template tail<3>() = linear.template tail<3>() - inertia_inverse_ * gyroscopic_moment(inertia_, omega);
        return x_dot;
    }

private:
    typename D::MatXX A_c_ = D::MatXX::Zero();
    typename D::MatXU B_c_ = D::MatXU::Zero();
    Mat3<Scalar> inertia_ = Mat3<Scalar>::Identity();
    Mat3<Scalar> inertia_inverse_ = Mat3<Scalar>::Identity();
};

template <typename Scalar, int MaxDelay>
class NonlinearPlant {
public:
    using D = HeliDims<Scalar>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;
    static constexpr int kSubsteps = Rk4Plant<Scalar, MaxDelay, RigidBodyAttitudeDynamics<Scalar>>::kSubsteps;

    /// The linear model's A_c, B_c (continuous_heli_model) and I_H (inertia_tensor_kg_m2)
    /// of the same helicopter. Starts at x0 with the trim command in the delay line and
    /// the servo. False if the model is not of that shape (see RigidBodyAttitudeDynamics),
    /// T <= 0, the delay does not fit (0 <= h_c <= MaxDelay T) or tau is negative.
    bool configure(const typename D::MatXX &A_c, const typename D::MatXU &B_c, const Mat3<Scalar> &inertia_kg_m2,
                   const VecU &trim_input, Scalar sample_period_s, const PlantDelay<Scalar> &delay, const VecX &x0,
                   Scalar servo_tau_s = Scalar(0)) {
        RigidBodyAttitudeDynamics<Scalar> dynamics;
        return dynamics.configure(A_c, B_c, inertia_kg_m2) &&
               engine_.configure(dynamics, trim_input, sample_period_s, delay, servo_tau_s, x0);
    }

    const VecX &state() const { return engine_.state(); }
    long sample() const { return engine_.sample(); }
    const VecU &actuator_position() const { return engine_.actuator_position(); }

    /// Apply u(k) and integrate over [kT, (k+1)T]; `disturbance.at_time(t)` gives d(t).
    template <typename Disturbance>
    void advance(const VecU &u_now, const Disturbance &disturbance) {
        engine_.advance(u_now, disturbance);
    }

private:
    Rk4Plant<Scalar, MaxDelay, RigidBodyAttitudeDynamics<Scalar>> engine_;
};

}  // namespace dpc::sim
