// Rigid-body attitude: ZYX Euler angles (yaw psi, then pitch theta, then roll phi) and
// body rates omega = [p q r], in the state order of MODEL.md section 1.
//   body to inertial rotation:   R = Rz(psi) Ry(theta) Rx(phi)
//   kinematics:                  phi'   = p + (q sin phi + r cos phi) tan theta
//                                theta' = q cos phi - r sin phi
//                                psi'   = (q sin phi + r cos phi) / cos theta
//   Euler's equations:           I_H omega' = M - omega x (I_H omega)
// The kinematics are singular at theta = +-90 deg (gimbal lock). In float the sines and
// cosines are the scenario's portable ones, so host and target compute the same bits.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dpc/heli_model.hpp"
#include "sim/portable_trig.hpp"

namespace dpc::sim {

template <typename Scalar>
using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar>
using Mat3 = Eigen::Matrix<Scalar, 3, 3>;

/// [kg m^2] I_H = [[Ixx, 0, Ixz], [0, Iyy, 0], [Ixz, 0, Izz]] (MODEL.md section 1).
template <typename Scalar>
Mat3<Scalar> inertia_tensor_kg_m2(const HeliParams<Scalar> &p) {
    Mat3<Scalar> I_H;
    I_H << p.Ixx, 0, p.Ixz,  //
        0, p.Iyy, 0,         //
        p.Ixz, 0, p.Izz;
    return I_H;
}

/// [rad/s] Euler-angle rates [phi' theta' psi'] from the body rates omega at (phi, theta).
template <typename Scalar>
Vec3<Scalar> euler_zyx_rates(Scalar phi_rad, Scalar theta_rad, const Vec3<Scalar> &omega_rad_s) {
    const Scalar s_phi = scenario_sin(phi_rad), c_phi = scenario_cos(phi_rad);
    const Scalar s_theta = scenario_sin(theta_rad), c_theta = scenario_cos(theta_rad);
    const Scalar p = omega_rad_s(0), q = omega_rad_s(1), r = omega_rad_s(2);
    // omega in the yawed and pitched frame (before the roll) is [p, theta', w].
    const Scalar w = q * s_phi + r * c_phi;
    return Vec3<Scalar>(p + w * s_theta / c_theta, q * c_phi - r * s_phi, w / c_theta);
}

/// R = Rz(psi) Ry(theta) Rx(phi): body-frame vectors into the inertial frame (for checks
/// such as the inertial angular momentum R I_H omega; std::sin and std::cos).
template <typename Scalar>
Mat3<Scalar> body_to_inertial(Scalar phi_rad, Scalar theta_rad, Scalar psi_rad) {
    using Axis = Eigen::AngleAxis<Scalar>;
    return (Axis(psi_rad, Vec3<Scalar>::UnitZ()) * Axis(theta_rad, Vec3<Scalar>::UnitY()) *
            Axis(phi_rad, Vec3<Scalar>::UnitX()))
        .toRotationMatrix();
}

/// [kg m^2/s^2] omega x (I_H omega): the gyroscopic term of Euler's equations.
template <typename Scalar>
Vec3<Scalar> gyroscopic_moment(const Mat3<Scalar> &inertia_kg_m2, const Vec3<Scalar> &omega_rad_s) {
    return omega_rad_s.cross(inertia_kg_m2 * omega_rad_s);
}

}  // namespace dpc::sim
