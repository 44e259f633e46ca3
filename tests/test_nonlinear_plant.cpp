// The nonlinear airframe (sim_host/plant/nonlinear_plant.hpp): agreement with the linear
// plant at small amplitude, with the gap of exactly second order; torque-free motion
// conserving what it must; kinematics and gyroscopic coupling against closed forms; and
// the model shapes it refuses.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/plant/nonlinear_plant.hpp"
#include "sim/plant/rk4_plant.hpp"
#include "support/paper_fixture.hpp"

using namespace dpc;
using namespace dpc::sim;
using dpc::test::MatXU;
using dpc::test::MatXX;
using dpc::test::VecU;
using dpc::test::VecX;
using M3 = Mat3<double>;
using V3 = Vec3<double>;

namespace {

constexpr double kT = 0.01;  // [s]
constexpr int kDelay = 30;   // [samples]
const Disturbance<double> kNoDisturbance;  // d = 0

struct PaperModel {
    MatXX A_c;
    MatXU B_c;
    M3 inertia;
    VecU trim;
};

PaperModel paper_model() {
    PaperModel m;
    const HeliParams<double> heli = paper_heli_params<double>();
    REQUIRE(continuous_heli_model(heli, m.A_c, m.B_c) == Status::Ok);
    m.inertia = inertia_tensor_kg_m2(heli);
    m.trim = trim_disturbance_input(heli);
    return m;
}

/// A model with no moment at all: the rigid body coasts.
PaperModel torque_free(const M3 &inertia) {
    PaperModel m;
    m.A_c.setZero();
    m.A_c.topRightCorner<3, 3>().setIdentity();
    m.B_c.setZero();
    m.inertia = inertia;
    m.trim.setZero();
    return m;
}

// ---- the small-amplitude fixture -------------------------------------------------------
// x(0) = a xi and u(k) = -M_d + a w(k): every angle and rate is excited, the rates from the
// start (so the gyroscopic term acts at once) and the input after the 0.3 s delay.

constexpr int kSamples = 200;  // 2 s

VecX xi() {
    VecX x;
    x << 0.6, -0.5, 0.4, 1.0, -0.8, 0.7;  // [rad, rad/s] at a = 1
    return x;
}

VecU w(long k) {  // [input units] at a = 1
    return VecU(0.02 * dpc::test::wobble(k, 0), 0.02 * dpc::test::wobble(k, 1), 0.5 * dpc::test::wobble(k, 2));
}

/// The second-order terms of the nonlinear plant, written out independently of it: for
/// x = a x1 + a^2 x2 + O(a^3), x2' = A_c x2 + N(x1), where N collects
///   ZYX kinematics to second order: phi' = p + r theta, theta' = q - r phi, psi' = r + q phi;
///   Euler's equations: -I_H^-1 (omega x I_H omega).
struct SecondOrderTerms {
    bool kinematics = true;
    bool gyroscopic = true;
};

VecX quadratic_part(const VecX &x1, const M3 &inertia, SecondOrderTerms terms) {
    VecX n = VecX::Zero();
    const double phi = x1(0), theta = x1(1), q = x1(4), r = x1(5);
    if (terms.kinematics) n.head<3>() << r * theta, -r * phi, q * phi;
    if (terms.gyroscopic) {
        const V3 omega = x1.tail<3>();
        n.tail<3>() = -inertia.inverse() * omega.cross(inertia * omega);
    }
    return n;
}

/// x2(kT) for k = 0..kSamples by RK4 on the joint system (x1, x2), on the plants' grid.
std::vector<VecX> second_order_response(const PaperModel &m, SecondOrderTerms terms) {
    using Joint = Eigen::Matrix<double, 12, 1>;
    auto rate = [&](const Joint &z, const VecU &v) {
        Joint dz;
        dz.head<6>() = m.A_c * z.head<6>() + m.B_c * v;
        dz.tail<6>() = m.A_c * z.tail<6>() + quadratic_part(z.head<6>(), m.inertia, terms);
        return dz;
    };
    Joint z = Joint::Zero();
    z.head<6>() = xi();
    std::vector<VecX> x2{z.tail<6>()};
    const double dt = kT / 10;
    for (long k = 0; k < kSamples; ++k) {
        const VecU v = k >= kDelay ? w(k - kDelay) : VecU::Zero();
        for (int s = 0; s < 10; ++s) {
            const Joint k1 = rate(z, v), k2 = rate(z + dt / 2 * k1, v), k3 = rate(z + dt / 2 * k2, v),
                        k4 = rate(z + dt * k3, v);
            z += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        x2.push_back(z.tail<6>());
    }
    return x2;
}

/// (x_nonlinear(kT) - x_linear(kT)) / a^2 for k = 0..kSamples, both plants driven alike.
std::vector<VecX> scaled_gap(const PaperModel &m, double a) {
    NonlinearPlant<double, 64> nonlinear;
    ContinuousPlant<double, 64> linear;
    REQUIRE(nonlinear.configure(m.A_c, m.B_c, m.inertia, m.trim, kT, PlantDelay<double>::whole(kDelay), a * xi()));
    REQUIRE(linear.configure(LinearAttitudeDynamics<double>{m.A_c, m.B_c}, m.trim, kT, PlantDelay<double>::whole(kDelay), 0.0, a * xi()));
    std::vector<VecX> gap{VecX::Zero()};
    for (long k = 0; k < kSamples; ++k) {
        const VecU u = -m.trim + a * w(k);
        nonlinear.advance(u, kNoDisturbance);
        linear.advance(u, kNoDisturbance);
        gap.push_back((nonlinear.state() - linear.state()) / (a * a));
    }
    return gap;
}

double max_norm(const std::vector<VecX> &v) {
    double worst = 0;
    for (const VecX &x : v) worst = std::max(worst, x.cwiseAbs().maxCoeff());
    return worst;
}

double max_distance(const std::vector<VecX> &a, const std::vector<VecX> &b) {
    double worst = 0;
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, dpc::test::max_abs_diff(a[i], b[i]));
    return worst;
}

}  // namespace

TEST_CASE("at small amplitude the nonlinear plant's gap to the linear one is a^2 x2 + O(a^3)") {
    // The gap divided by a^2 must converge to the independently written second-order
    // response x2, with an error that halves when a halves; so the gap itself shrinks 4x.
    const PaperModel m = paper_model();
    const std::vector<VecX> x2 = second_order_response(m, {});
    const double x2_size = max_norm(x2);
    const double amplitudes[] = {0.04, 0.02, 0.01, 0.005};
    double relative_error[4], gap[4];
    for (int i = 0; i < 4; ++i) {
        const std::vector<VecX> scaled = scaled_gap(m, amplitudes[i]);
        relative_error[i] = max_distance(scaled, x2) / x2_size;
        gap[i] = max_norm(scaled) * amplitudes[i] * amplitudes[i];
        MESSAGE("a = " << amplitudes[i] << ": max gap " << gap[i] << " (" << gap[i] / (amplitudes[i] * amplitudes[i])
                       << " a^2), |gap / a^2 - x2| / |x2| = " << relative_error[i]);
    }
    for (int i = 1; i < 4; ++i) {
        CHECK(gap[i - 1] / gap[i] == doctest::Approx(4.0).epsilon(0.05));                   // second order
        CHECK(relative_error[i] / relative_error[i - 1] == doctest::Approx(0.5).epsilon(0.1));  // remainder O(a^3)
    }
    const double agreement = 0.01;  // at a = 0.005
    CHECK(relative_error[3] < agreement);

    // The fixture discriminates: dropping either group of second-order terms moves x2 by
    // far more than the agreement above allows (a plant missing the gyroscopic term or
    // keeping the small-angle kinematics would fail it at every amplitude).
    const double without_gyroscopic = max_distance(x2, second_order_response(m, {true, false})) / x2_size;
    const double without_kinematics = max_distance(x2, second_order_response(m, {false, true})) / x2_size;
    MESSAGE("x2 without the gyroscopic term moves by " << without_gyroscopic << ", without the kinematics by "
                                                      << without_kinematics << " (relative)");
    CHECK(without_gyroscopic > 10 * agreement);
    CHECK(without_kinematics > 10 * agreement);
}

TEST_CASE("torque-free tumbling conserves inertial angular momentum and rotational energy") {
    // Paper inertia (Ixz != 0: no principal axis is a body axis), spinning mostly about z
    // with a wobble: the body rates and all three angles change, yet R I_H omega and
    // omega^T I_H omega / 2 must stay. A wrong kinematics rotates R wrongly; a missing
    // gyroscopic term keeps omega fixed in the body, so R I_H omega turns with psi.
    const PaperModel m = torque_free(inertia_tensor_kg_m2(paper_heli_params<double>()));
    NonlinearPlant<double, 64> plant;
    VecX x0;
    x0 << 0.1, -0.05, 0.3, 0.3, 0.2, 2.0;
    REQUIRE(plant.configure(m.A_c, m.B_c, m.inertia, m.trim, kT, PlantDelay<double>::whole(1), x0));
    auto momentum = [&](const VecX &x) -> V3 { return body_to_inertial(x(0), x(1), x(2)) * m.inertia * V3(x.tail<3>()); };
    auto energy = [&](const VecX &x) -> double { return 0.5 * V3(x.tail<3>()).dot(m.inertia * V3(x.tail<3>())); };
    const V3 H0 = momentum(x0);
    const double E0 = energy(x0);
    double momentum_drift = 0, energy_drift = 0, rate_change = 0, pitch_change = 0;
    for (int k = 0; k < 1000; ++k) {  // 10 s
        plant.advance(VecU::Zero(), kNoDisturbance);
        const VecX &x = plant.state();
        momentum_drift = std::max(momentum_drift, (momentum(x) - H0).norm() / H0.norm());
        energy_drift = std::max(energy_drift, std::fabs(energy(x) - E0) / E0);
        rate_change = std::max(rate_change, (x.tail<3>() - x0.tail<3>()).norm());
        pitch_change = std::max(pitch_change, std::fabs(x(1) - x0(1)));
        REQUIRE(std::fabs(x(1)) < 1.0);  // far from gimbal lock
    }
    MESSAGE("relative drift over 10 s: momentum " << momentum_drift << ", energy " << energy_drift);
    CHECK(rate_change > 0.1);    // the motion is not trivial
    CHECK(pitch_change > 0.05);
    CHECK(momentum_drift < 1e-9);
    CHECK(energy_drift < 1e-9);
}

TEST_CASE("Euler angles under constant body rates follow R(t) = R(0) exp(t [omega]x)") {
    // A spherical inertia makes omega x I omega vanish, so the body rates stay constant and
    // the attitude is a closed-form rotation; its ZYX angles are read from R(t).
    const PaperModel m = torque_free(0.5 * M3::Identity());
    NonlinearPlant<double, 64> plant;
    VecX x0;
    x0 << 0.2, -0.1, 0.3, 0.3, -0.2, 0.5;
    REQUIRE(plant.configure(m.A_c, m.B_c, m.inertia, m.trim, kT, PlantDelay<double>::whole(1), x0));
    const V3 omega = x0.tail<3>();
    const M3 R0 = body_to_inertial(x0(0), x0(1), x0(2));
    double worst = 0, small_angle_gap = 0;
    for (int k = 1; k <= 300; ++k) {  // 3 s: psi stays inside (-pi, pi) for atan2
        plant.advance(VecU::Zero(), kNoDisturbance);
        const double t = kT * k;
        const M3 R = R0 * Eigen::AngleAxis<double>(omega.norm() * t, omega.normalized()).toRotationMatrix();
        const V3 expected(std::atan2(R(2, 1), R(2, 2)), -std::asin(R(2, 0)), std::atan2(R(1, 0), R(0, 0)));
        worst = std::max(worst, (plant.state().head<3>() - expected).cwiseAbs().maxCoeff());
        const V3 small_angle = x0.head<3>() + omega * t;  // what the identity kinematics would give
        small_angle_gap = std::max(small_angle_gap, (expected - small_angle).cwiseAbs().maxCoeff());
        CHECK(dpc::test::max_abs_diff(plant.state().tail<3>(), omega) < 1e-15);
    }
    MESSAGE("largest angle error against the closed form: " << worst << " rad");
    MESSAGE("the identity kinematics would be off by " << small_angle_gap << " rad");
    CHECK(small_angle_gap > 0.05);  // the fixture tells the kinematics apart
    CHECK(worst < 1e-10);
}

TEST_CASE("a torque-free symmetric top precesses at lambda = (Izz - Ixx) / Ixx r") {
    // Euler's equations in closed form: p + i q rotates at lambda, r is constant. Without
    // the gyroscopic term p and q would not move at all.
    M3 inertia = M3::Zero();
    inertia.diagonal() << 0.8, 0.8, 1.5;
    const PaperModel m = torque_free(inertia);
    NonlinearPlant<double, 64> plant;
    VecX x0;
    x0 << 0, 0, 0, 0.4, 0.1, 1.2;
    REQUIRE(plant.configure(m.A_c, m.B_c, m.inertia, m.trim, kT, PlantDelay<double>::whole(1), x0));
    const double lambda = (1.5 - 0.8) / 0.8 * 1.2;  // [rad/s]
    double worst = 0;
    for (int k = 1; k <= 500; ++k) {
        plant.advance(VecU::Zero(), kNoDisturbance);
        const double t = kT * k;
        const V3 expected(0.4 * std::cos(lambda * t) - 0.1 * std::sin(lambda * t),
                          0.4 * std::sin(lambda * t) + 0.1 * std::cos(lambda * t), 1.2);
        worst = std::max(worst, (plant.state().tail<3>() - expected).cwiseAbs().maxCoeff());
    }
    CHECK(lambda * 5.0 > 3.0);  // more than half a turn of precession
    CHECK(worst < 1e-11);
}

TEST_CASE("the nonlinear plant refuses models it cannot read as rotor moments on a rigid body") {
    const PaperModel m = paper_model();
    NonlinearPlant<double, 64> plant;
    const VecX x0 = VecX::Zero();
    const PlantDelay<double> delay = PlantDelay<double>::whole(kDelay);
    CHECK(plant.configure(m.A_c, m.B_c, m.inertia, m.trim, kT, delay, x0));

    MatXX A_bad = m.A_c;
    A_bad(0, 3) = 0.9;  // kinematics other than the small-angle identity it replaces
    CHECK_FALSE(plant.configure(A_bad, m.B_c, m.inertia, m.trim, kT, delay, x0));
    A_bad = m.A_c;
    A_bad(1, 0) = 1e-3;
    CHECK_FALSE(plant.configure(A_bad, m.B_c, m.inertia, m.trim, kT, delay, x0));
    MatXU B_bad = m.B_c;
    B_bad(2, 2) = 1e-3;  // an input acting on an angle directly
    CHECK_FALSE(plant.configure(m.A_c, B_bad, m.inertia, m.trim, kT, delay, x0));
    B_bad = m.B_c;
    B_bad(4, 1) = std::nan("");
    CHECK_FALSE(plant.configure(m.A_c, B_bad, m.inertia, m.trim, kT, delay, x0));

    M3 I_bad = m.inertia;
    I_bad(0, 2) = I_bad(2, 0) = 0.8;  // Ixz^2 > Ixx Izz: not positive definite
    CHECK_FALSE(plant.configure(m.A_c, m.B_c, I_bad, m.trim, kT, delay, x0));
    I_bad = m.inertia;
    I_bad(0, 2) = 0.01;  // not symmetric
    CHECK_FALSE(plant.configure(m.A_c, m.B_c, I_bad, m.trim, kT, delay, x0));

    CHECK_FALSE(plant.configure(m.A_c, m.B_c, m.inertia, m.trim, 0.0, delay, x0));
    CHECK_FALSE(plant.configure(m.A_c, m.B_c, m.inertia, m.trim, kT, PlantDelay<double>::whole(65), x0));
    CHECK_FALSE(plant.configure(m.A_c, m.B_c, m.inertia, m.trim, kT, PlantDelay<double>{64, 0.5}, x0));
    CHECK_FALSE(plant.configure(m.A_c, m.B_c, m.inertia, m.trim, kT, delay, x0, -0.01));
}

TEST_CASE("float and double nonlinear plants agree over the small-amplitude run") {
    // The float instantiation (what a target airframe would run) uses the portable sines.
    const PaperModel m = paper_model();
    NonlinearPlant<double, 64> plant_d;
    NonlinearPlant<float, 64> plant_f;
    const double a = 0.04;
    REQUIRE(plant_d.configure(m.A_c, m.B_c, m.inertia, m.trim, kT, PlantDelay<double>::whole(kDelay), a * xi()));
    REQUIRE(plant_f.configure(m.A_c.cast<float>(), m.B_c.cast<float>(), M3(m.inertia).cast<float>(),
                              m.trim.cast<float>(), 0.01f, PlantDelay<float>::whole(kDelay), (a * xi()).cast<float>()));
    const Disturbance<float> none_f;  // d = 0
    double worst = 0;
    for (long k = 0; k < kSamples; ++k) {
        const VecU u = -m.trim + a * w(k);
        plant_d.advance(u, kNoDisturbance);
        plant_f.advance(u.cast<float>(), none_f);
        worst = std::max(worst, dpc::test::max_abs_diff(plant_d.state(), plant_f.state().cast<double>()));
    }
    CHECK(worst < 1e-5);
}
