// The first-order actuator lag (sim_host/plant/servo_lag.hpp): step responses against
// 1 - exp(-t/tau), the sampled form's mean against its integral, the discrete plant fed
// the mean against the continuous lag, and tau = 0 as the identity bit for bit.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/plant/discrete_plant.hpp"
#include "sim/plant/servo_lag.hpp"
#include "support/paper_fixture.hpp"
#include "support/same_bits.hpp"

using namespace dpc;
using namespace dpc::sim;
using dpc::test::MatXU;
using dpc::test::MatXX;
using dpc::test::VecU;
using dpc::test::VecX;

using dpc::test::same_bits;

TEST_CASE("the continuous lag settled over uneven intervals follows 1 - exp(-t/tau)") {
    const double tau = 0.05;
    ServoLag<double> lag;
    REQUIRE(lag.configure(tau, VecU::Zero()));
    const VecU step(1.0, -2.0, 0.5);
    const double intervals[] = {1e-3, 1e-3, 3.7e-3, 1e-2, 2.5e-2, 1e-3, 0.1, 0.2};
    double t = 0;
    for (double dt : intervals) {
        const LagDecay<double> decay = lag.decay(dt);
        const VecU expected_end = step * -std::expm1(-(t + dt) / tau);
        CHECK(dpc::test::max_abs_diff(lag.output_after(decay, step), expected_end) < 1e-15);
        // The mean over the interval: (1/dt) * integral of 1 - e^(-s/tau) from t to t + dt.
        const double mean = 1.0 - tau / dt * (std::exp(-t / tau) - std::exp(-(t + dt) / tau));
        CHECK(dpc::test::max_abs_diff(lag.mean_over(decay, step), step * mean) < 1e-14);
        lag.settle(decay, step);
        t += dt;
        CHECK(dpc::test::max_abs_diff(lag.position(), expected_end) < 1e-15);
    }
    CHECK(lag.position()(0) > 0.99);  // the fixture reaches the settled end
}

TEST_CASE("the sampled lag gives the plant the mean of the step response over each sample") {
    const double tau = 0.03, T = 0.01;
    SampledServoLag<double> lag;
    REQUIRE(lag.configure(tau, T, VecU::Zero()));
    for (int k = 0; k < 50; ++k) {
        const double start = std::exp(-k * T / tau), end = std::exp(-(k + 1) * T / tau);
        // cppcheck-suppress redundantAssignment ; cppcheck 2.10 reads the call as a variable assigned twice
        const VecU mean = lag.filter(VecU::Constant(1.0));
        CHECK(mean(0) == doctest::Approx(1.0 - tau / T * (start - end)).epsilon(1e-14));
        CHECK(lag.position()(0) == doctest::Approx(1.0 - end).epsilon(1e-14));
        CHECK(mean(0) < lag.position()(0));  // the mean trails the end of the sample
    }
}

TEST_CASE("an integrating discrete plant fed the sampled lag receives exactly the lagged impulse") {
    // x(k+1) = x(k) + T v(k) on the rates: p(k) = integral of y up to (k - h) T. The mean
    // is the input that makes this exact (the end-of-sample value would lead by a sample's
    // share of the response, the start value would lag).
    const double tau = 0.04, T = 0.01;
    const int h = 3;
    MatXX A = MatXX::Identity();
    MatXU B = MatXU::Zero();
    B.bottomRows<3>() = T * Eigen::Matrix3d::Identity();
    DiscretePlant<double, 64> plant;
    REQUIRE(plant.configure(A, B, VecU::Zero(), h, VecX::Zero()));
    SampledServoLag<double> lag;
    REQUIRE(lag.configure(tau, T, VecU::Zero()));
    const Disturbance<double> none;  // d = 0
    for (int k = 0; k < 80; ++k) {
        plant.advance(lag.filter(VecU(1.0, 0.0, 0.0)), none);
        const double s = std::max(0.0, (k + 1 - h) * T);
        CHECK(plant.state()(3) == doctest::Approx(s - tau * -std::expm1(-s / tau)).epsilon(1e-12));
    }
}

TEST_CASE("tau = 0 passes every command through bit for bit") {
    const double tiny = std::numeric_limits<double>::denorm_min();
    const VecU commands[] = {VecU(-0.0, 0.0, 1e308), VecU(tiny, -tiny, -4.763), VecU(0.1, -1e-300, 3.0),
                             VecU(HUGE_VAL, -HUGE_VAL, 0.0)};
    SampledServoLag<double> sampled;
    REQUIRE(sampled.configure(0.0, 0.01, VecU(7.0, 7.0, 7.0)));
    ServoLag<double> lag;
    REQUIRE(lag.configure(0.0, VecU(7.0, 7.0, 7.0)));
    const LagDecay<double> decay = lag.decay(1e-3);
    for (const VecU &u : commands) {
        CHECK(same_bits(sampled.filter(u), u));
        CHECK(same_bits(lag.output_at_start(u), u));
        CHECK(same_bits(lag.output_after(decay, u), u));
        CHECK(same_bits(lag.mean_over(decay, u), u));
        lag.settle(decay, u);
        CHECK(same_bits(lag.position(), u));
    }
    SampledServoLag<float> sampled_f;
    REQUIRE(sampled_f.configure(0.0f, 0.01f, Eigen::Vector3f::Zero()));
    const Eigen::Vector3f uf(-0.0f, std::numeric_limits<float>::denorm_min(), 3.25f);
    CHECK(same_bits(sampled_f.filter(uf), uf));
}

TEST_CASE("the lag refuses a negative, NaN or infinite time constant and a bad sample period") {
    ServoLag<double> lag;
    REQUIRE(lag.configure(0.02, VecU(1, 2, 3)));
    CHECK_FALSE(lag.configure(-1e-3, VecU::Zero()));
    CHECK_FALSE(lag.configure(std::nan(""), VecU::Zero()));
    CHECK_FALSE(lag.configure(HUGE_VAL, VecU::Zero()));
    CHECK(lag.time_constant_s() == 0.02);  // unchanged
    CHECK(lag.position() == VecU(1, 2, 3));
    SampledServoLag<double> sampled;
    CHECK_FALSE(sampled.configure(0.02, 0.0, VecU::Zero()));
    CHECK_FALSE(sampled.configure(0.02, std::nan(""), VecU::Zero()));
    CHECK_FALSE(sampled.configure(-0.02, 0.01, VecU::Zero()));
}
