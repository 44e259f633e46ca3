// Linearized attitude dynamics of the unmanned helicopter, eqs. (1)-(3) of the paper as
// read in MODEL.md section 1 (kappa with + T_mr h_R, correction 1). Init-time code only.
#pragma once

#include <cmath>

#include <Eigen/LU>

#include "dpc/dims.hpp"
#include "dpc/finite.hpp"
#include "dpc/status.hpp"

namespace dpc {

/// Physical parameters: Table I of the paper plus the mass and counter torque MODEL.md adds.
template <typename Scalar>
struct HeliParams {
    Scalar Ixx;            ///< [kg m^2] roll inertia
    Scalar Iyy;            ///< [kg m^2] pitch inertia
    Scalar Izz;            ///< [kg m^2] yaw inertia
    Scalar Ixz;            ///< [kg m^2] roll-yaw product of inertia
    Scalar K_beta;         ///< [N m/rad] hub stiffness
    Scalar I_beta;         ///< [kg m^2] blade flap inertia
    Scalar gamma_beta;     ///< [-] Lock number
    Scalar S_beta;         ///< [-] stiffness number
    Scalar h_R;            ///< [m] hub height above the centre of gravity
    Scalar l_T;            ///< [m] tail-rotor arm
    Scalar n_blades;       ///< [-] number of main-rotor blades (N_b / 2 multiplies K_beta)
    Scalar mass;           ///< [kg] helicopter mass, so that hover thrust T_mr = m g
    Scalar gravity;        ///< [m/s^2]
    Scalar C_mr;           ///< [N m] main-rotor counter torque, a known trim
};

/// The paper's helicopter (Table I) with MODEL.md's m = 10 kg and C_mr = 3.8 N m.
template <typename Scalar>
constexpr HeliParams<Scalar> paper_heli_params() {
    return HeliParams<Scalar>{Scalar(0.3173), Scalar(1.483),  Scalar(1.539), Scalar(-0.0519),
                              Scalar(3),      Scalar(0.01931), Scalar(1.0028), Scalar(0.0229),
                              Scalar(0.21),   Scalar(0.7978), Scalar(2),      Scalar(10),
                              Scalar(9.81),   Scalar(3.8)};
}

/// [rad/s] main-rotor speed implied by the stiffness number: sqrt(8 K_beta / (gamma I_beta S)).
template <typename Scalar>
Scalar rotor_speed_rad_s(const HeliParams<Scalar> &p) {
    return std::sqrt(Scalar(8) * p.K_beta / (p.gamma_beta * p.I_beta * p.S_beta));
}

/// [N m/rad] effective flapping stiffness kappa = ((N_b/2) K_beta + m g h_R) / (1 + S^2).
template <typename Scalar>
Scalar flap_stiffness_N_m_rad(const HeliParams<Scalar> &p) {
    const Scalar rotor_thrust_N = p.mass * p.gravity;
    return ((p.n_blades / Scalar(2)) * p.K_beta + rotor_thrust_N * p.h_R) / (Scalar(1) + p.S_beta * p.S_beta);
}

/// Ok, or BadModelParams with `culprit` (if not null) naming the first offending field as
/// HeliParams spells it ("Ixz" for an inertia that is not positive definite, "K_beta" for a
/// net negative hub spring).
template <typename Scalar>
Status validate_heli_params(const HeliParams<Scalar> &p, const char **culprit = nullptr) {
    struct Field {
        const char *name;
        Scalar value;
        bool valid;
    };
    const Field fields[] = {
        {"Ixx", p.Ixx, p.Ixx > 0},
        {"Iyy", p.Iyy, p.Iyy > 0},
        {"Izz", p.Izz, p.Izz > 0},
        {"Ixz", p.Ixz, p.Ixx * p.Izz > p.Ixz * p.Ixz},  // the inertia tensor is positive definite
        {"K_beta", p.K_beta, p.K_beta > 0},
        {"I_beta", p.I_beta, p.I_beta > 0},
        {"gamma_beta", p.gamma_beta, p.gamma_beta > 0},
        {"S_beta", p.S_beta, p.S_beta > 0},
        {"h_R", p.h_R, true},
        {"l_T", p.l_T, p.l_T > 0},
        {"n_blades", p.n_blades, p.n_blades >= 1 && p.n_blades == std::floor(p.n_blades)},  // a whole number
        {"mass", p.mass, p.mass > 0},
        {"gravity", p.gravity, p.gravity >= 0},
        {"C_mr", p.C_mr, true},
    };
    for (const Field &f : fields) {
        if (!std::isfinite(f.value) || !f.valid) {
            if (culprit != nullptr) *culprit = f.name;
            return Status::BadModelParams;
        }
    }
    if (!(flap_stiffness_N_m_rad(p) > 0)) {  // a net negative hub spring
        if (culprit != nullptr) *culprit = "K_beta";
        return Status::BadModelParams;
    }
    return Status::Ok;
}

/// [input units] the known counter torque as an equivalent tail thrust: M_d = [0, 0, C_mr / l_T].
template <typename Scalar>
typename HeliDims<Scalar>::VecU trim_disturbance_input(const HeliParams<Scalar> &p) {
    return typename HeliDims<Scalar>::VecU(Scalar(0), Scalar(0), p.C_mr / p.l_T);
}

/// Continuous model x' = A_c x + B_c [u(t - h_c) + M_d + d(t)] (MODEL.md section 1).
/// BadModelParams (outputs unspecified) for parameters validate_heli_params rejects, or
/// whose model does not fit the Scalar type (e.g. a near-singular inertia in float).
template <typename Scalar>
Status continuous_heli_model(const HeliParams<Scalar> &p, typename HeliDims<Scalar>::MatXX &A_c,
                             typename HeliDims<Scalar>::MatXU &B_c) {
    const Status valid = validate_heli_params(p);
    if (!ok(valid)) return valid;
    using Mat3 = Eigen::Matrix<Scalar, 3, 3>;
    const Scalar Omega = rotor_speed_rad_s(p);
    const Scalar kappa = flap_stiffness_N_m_rad(p);
    const Scalar g = p.gamma_beta, S = p.S_beta;

    Mat3 I_H;
    I_H << p.Ixx, 0, p.Ixz,  //
        0, p.Iyy, 0,         //
        p.Ixz, 0, p.Izz;
    Mat3 D;  // rotor aerodynamic damping and cross-coupling
    D << g * S + 16, g - 16 * S, 0,  //
        16 * S - g, g * S + 16, 0,   //
        0, 0, 0;
    Mat3 G;  // cyclic-to-moment mixing; the tail thrust acts through the arm l_T
    G << 1, -S, 0,  //
        S, 1, 0,    //
        0, 0, p.l_T / kappa;
    const Mat3 I_H_inv = I_H.inverse();

    A_c.setZero();
    A_c.template block<3, 3>(0, 3).setIdentity();
    A_c.template block<3, 3>(3, 3) = -(kappa / (Omega * g)) * I_H_inv * D;
    B_c.setZero();
    B_c.template block<3, 3>(3, 0) = kappa * I_H_inv * G;
    return all_finite(A_c) && all_finite(B_c) && all_finite(trim_disturbance_input(p)) ? Status::Ok
                                                                                         : Status::BadModelParams;
}

}  // namespace dpc
