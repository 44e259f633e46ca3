// The RK4 plant engine (sim_host/plant/rk4_plant.hpp) and the fractional delay line: the
// linear instance is the existing continuous plant bit for bit; a fractional delay acts at
// exactly t = kT + h_c; the delay line's bookkeeping against a plain history; delays from
// seconds.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/plant/fractional_delay_line.hpp"
#include "sim/plant/rk4_plant.hpp"
#include "support/paper_fixture.hpp"
#include "support/same_bits.hpp"

using namespace dpc;
using namespace dpc::sim;
using dpc::test::MatXU;
using dpc::test::MatXX;
using dpc::test::VecU;
using dpc::test::VecX;

namespace {

constexpr double kT = 0.01;  // [s]
using LinearRk4 = Rk4Plant<double, 64, LinearAttitudeDynamics<double>>;

LinearAttitudeDynamics<double> paper_dynamics() {
    LinearAttitudeDynamics<double> d;
    REQUIRE(continuous_heli_model(paper_heli_params<double>(), d.A_c, d.B_c) == Status::Ok);
    return d;
}

/// phi'' = v1, theta'' = v2, psi'' = v3: under a unit step in v1 at t = h_c, p(t) = s and
/// phi(t) = s^2 / 2 with s = max(0, t - h_c), polynomials RK4 integrates without error.
LinearAttitudeDynamics<double> double_integrator() {
    LinearAttitudeDynamics<double> d;
    d.A_c.setZero();
    d.A_c.topRightCorner<3, 3>().setIdentity();
    d.B_c.setZero();
    d.B_c.bottomRows<3>().setIdentity();
    return d;
}

/// Largest error of (phi, p) against a closed form of s = t - h_c over 100 samples of a
/// unit step in u1 commanded from k = 0 (the paper trim in the history, exactly cancelled).
template <typename Response>
double step_response_error(const PlantDelay<double> &delay, double servo_tau_s, Response closed_form) {
    const VecU trim = trim_disturbance_input(paper_heli_params<double>());
    LinearRk4 plant;
    REQUIRE(plant.configure(double_integrator(), trim, kT, delay, servo_tau_s, VecX::Zero()));
    const double h_c = (delay.whole_samples + delay.fraction) * kT;
    const Disturbance<double> none;  // d = 0
    double worst = 0;
    for (int k = 0; k < 100; ++k) {
        plant.advance(-trim + VecU(1, 0, 0), none);
        const double s = std::max(0.0, kT * (k + 1) - h_c);
        double phi = 0, p = 0;
        closed_form(s, phi, p);
        worst = std::max({worst, std::fabs(plant.state()(0) - phi), std::fabs(plant.state()(3) - p)});
        CHECK(plant.state()(2) == 0.0);  // the trim cancels exactly in yaw
    }
    return worst;
}

}  // namespace

TEST_CASE("with a whole delay and no servo lag the linear RK4 plant is plain RK4 at T/10, bit for bit") {
    const LinearAttitudeDynamics<double> d = paper_dynamics();
    const VecU trim = trim_disturbance_input(paper_heli_params<double>());
    VecX x0;
    x0 << 0.1, -0.05, 0.2, 0.3, -0.1, 0.05;
    LinearRk4 plant;
    REQUIRE(plant.configure(d, trim, kT, PlantDelay<double>::whole(30), 0.0, x0));
    const Disturbance<double> disturbance = dpc::test::paper_disturbance();
    // the recomputation: commands held over each sample, delayed by 30, RK4 in 10 steps
    std::vector<VecU> issued;
    VecX x = x0;
    for (long k = 0; k < 600; ++k) {
        const VecU u = -trim + VecU(0.01 * dpc::test::wobble(k, 0), 0.01 * dpc::test::wobble(k, 1), dpc::test::wobble(k, 2));
        issued.push_back(u);
        const VecU held = (k >= 30 ? issued[static_cast<size_t>(k - 30)] : VecU(-trim)) + trim;
        const double dt = kT / 10, t0 = kT * static_cast<double>(k);
        auto rate = [&](const VecX &z, const VecU &v) -> VecX { return d.A_c * z + d.B_c * v; };
        for (int s = 0; s < 10; ++s) {
            const double t = t0 + dt * s;
            const VecU d0 = disturbance.at_time(t), dm = disturbance.at_time(t + dt / 2), d1 = disturbance.at_time(t + dt);
            const VecX k1 = rate(x, held + d0), k2 = rate(x + (dt / 2) * k1, held + dm),
                       k3 = rate(x + (dt / 2) * k2, held + dm), k4 = rate(x + dt * k3, held + d1);
            x += (dt / 6) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        plant.advance(u, disturbance);
        REQUIRE(dpc::test::same_bits(x, plant.state()));
    }
}

TEST_CASE("a fractional delay switches the held command at exactly t = kT + h_c") {
    // Whole, inside the first and the last substep, on a substep node, mid-substep, and
    // below one sample. Rounding the switch to the RK4 grid would be off by up to
    // dt/2 = 5e-4 s in p.
    const PlantDelay<double> delays[] = {{30, 0.0}, {30, 0.05}, {30, 0.999}, {30, 0.5}, {30, 0.37}, {0, 0.37}};
    for (const PlantDelay<double> &delay : delays) {
        CAPTURE(delay.whole_samples);
        CAPTURE(delay.fraction);
        const double error = step_response_error(delay, 0.0, [](double s, double &phi, double &p) {
            phi = s * s / 2;
            p = s;
        });
        CHECK(error < 1e-13);
    }
}

TEST_CASE("fractional delay and servo lag together: the lagged step arrives at t = kT + h_c") {
    // y = 1 - e^(-s/tau) for s = t - h_c > 0, so p = s - tau (1 - e^(-s/tau)) and
    // phi = s^2/2 - tau s + tau^2 (1 - e^(-s/tau)). RK4 meets the exponential with an
    // O(dt^4) error, about 1e-11 here; a switch off by a fraction of a substep would cost 1e-4.
    const double tau = 0.02;
    auto lagged = [tau](double s, double &phi, double &p) {
        const double decayed = -std::expm1(-s / tau);
        p = s - tau * decayed;
        phi = s * s / 2 - tau * s + tau * tau * decayed;
    };
    const PlantDelay<double> delays[] = {{30, 0.0}, {30, 0.37}, {2, 0.999}, {0, 0.05}};
    for (const PlantDelay<double> &delay : delays) {
        CAPTURE(delay.fraction);
        CHECK(step_response_error(delay, tau, lagged) < 1e-10);
    }
}

TEST_CASE("the fractional delay line delivers u(k - n - 1) then u(k - n), and u(k - h) when whole") {
    const VecU trim(0, 0, 4.5);
    for (int n : {0, 1, 7, 64}) {
        for (double f : {0.0, 0.25}) {
            if (n == 64 && f > 0) continue;
            if (n == 0 && f == 0) continue;
            CAPTURE(n);
            CAPTURE(f);
            FractionalDelayLine<double, 64> line;
            REQUIRE(line.configure(trim, PlantDelay<double>{n, f}));
            std::vector<VecU> history;
            auto issued = [&](long j) { return j < 0 ? VecU(-trim) : history[static_cast<size_t>(j)]; };
            for (long k = 0; k < 200; ++k) {
                history.push_back(VecU(dpc::test::wobble(k, 0), dpc::test::wobble(k, 1), dpc::test::wobble(k, 2)));
                const auto acting = line.exchange(k, history.back());
                CHECK(acting.before == issued(k - n - 1));
                CHECK(acting.after == issued(k - n));
                CHECK(acting.switch_fraction == f);
            }
        }
    }
    FractionalDelayLine<double, 64> line;
    CHECK(line.configure(trim, PlantDelay<double>{0, 0.0}));  // no delay at all is a valid plant
    CHECK_FALSE(line.configure(trim, PlantDelay<double>{-1, 0.5}));
    CHECK_FALSE(line.configure(trim, PlantDelay<double>{3, 1.0}));
    CHECK_FALSE(line.configure(trim, PlantDelay<double>{3, -0.1}));
    CHECK_FALSE(line.configure(trim, PlantDelay<double>{3, std::nan("")}));
    CHECK_FALSE(line.configure(trim, PlantDelay<double>{64, 0.01}));
    CHECK_FALSE(line.configure(trim, PlantDelay<double>{65, 0.0}));
}

TEST_CASE("plant delays from seconds: whole by the controller's rule, otherwise n + f") {
    PlantDelay<double> d;
    REQUIRE(plant_delay_from_seconds(0.3, 0.01, d));  // 29.999999999999996 in double
    CHECK(d.whole_samples == 30);
    CHECK(d.fraction == 0.0);
    REQUIRE(plant_delay_from_seconds(0.305, 0.01, d));
    CHECK(d.whole_samples == 30);
    CHECK(d.fraction == doctest::Approx(0.5).epsilon(1e-12));
    REQUIRE(plant_delay_from_seconds(0.0037, 0.01, d));
    CHECK(d.whole_samples == 0);
    CHECK(d.fraction == doctest::Approx(0.37).epsilon(1e-12));
    REQUIRE(plant_delay_from_seconds(0.0, 0.01, d));
    CHECK(d.whole_samples == 0);
    CHECK(d.fraction == 0.0);
    PlantDelay<float> df;
    REQUIRE(plant_delay_from_seconds(0.3f, 0.01f, df));  // 30.0000019 in float
    CHECK(df.whole_samples == 30);
    CHECK(df.fraction == 0.0f);

    const PlantDelay<double> before{7, 0.125};
    d = before;
    CHECK_FALSE(plant_delay_from_seconds(-0.01, 0.01, d));
    CHECK_FALSE(plant_delay_from_seconds(std::nan(""), 0.01, d));
    CHECK_FALSE(plant_delay_from_seconds(HUGE_VAL, 0.01, d));
    CHECK_FALSE(plant_delay_from_seconds(0.3, 0.0, d));
    CHECK_FALSE(plant_delay_from_seconds(1e300, 1e-300, d));
    CHECK(d.whole_samples == 7);  // unchanged on every rejection
    CHECK(d.fraction == 0.125);
}
