// Damping and step responses (damping.hpp, step_response.hpp, flying_qualities.hpp) against
// closed forms and against the analysis:
//  - the damping of a matrix with known poles;
//  - the metrics of known curves (first order: rise tau ln 9, 2 % settling tau ln 50; second
//    order: overshoot e^(-zeta pi / sqrt(1 - zeta^2)));
//  - a simulated step's late decay is the modulus of a pole of the closed-loop matrix;
//  - which corners are stable agrees with the spectral-radius margins' intervals;
//  - the paper scenario's error is the sum of its parts from the reference and the disturbance.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "damping.hpp"
#include "flying_qualities.hpp"
#include "margins.hpp"
#include "robust_search.hpp"
#include "step_response.hpp"
#include "tracking.hpp"
#include "support/design_fixture.hpp"

using namespace dpc;
using namespace dpc::test;
namespace dd = dpc::design;

namespace {

constexpr double T = 0.01;

/// A real 2x2 block with eigenvalues r e^{+-j theta}.
Eigen::Matrix2d rotation(double r, double theta) {
    Eigen::Matrix2d m;
    m << r * std::cos(theta), -r * std::sin(theta), r * std::sin(theta), r * std::cos(theta);
    return m;
}

double zeta_of(std::complex<double> z) {
    const std::complex<double> s = std::log(z) / T;
    return -s.real() / std::abs(s);
}

}  // namespace

TEST_CASE("damping of known poles: the slowest mode, and the least damped oscillatory one above e^-1/2") {
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(9, 9);
    M(0, 0) = 0.9;
    M.block<2, 2>(1, 1) = rotation(0.95, 0.3);
    M(3, 3) = -0.7;                            // alternates: oscillatory at Nyquist
    M.block<2, 2>(4, 4) = rotation(0.1, 2.0);  // fast: below e^-1/2, not counted
    M.block<2, 2>(6, 6) = rotation(0.99, 0.01);
    M(8, 8) = 0.98;
    // Mix the coordinates, so that the poles are not read off the diagonal.
    Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(9, 9);
    for (int i = 0; i + 1 < 9; ++i) Q(i, i + 1) = 0.3;
    M = Q * M * Q.inverse();
    const dd::Damping d = dd::damping_of(M, T);
    CHECK(d.spectral_radius == doctest::Approx(0.99).epsilon(1e-12));
    CHECK(d.time_constant_s == doctest::Approx(-T / std::log(0.99)).epsilon(1e-10));
    const double candidates[] = {zeta_of(std::polar(0.95, 0.3)), zeta_of(-0.7), zeta_of(std::polar(0.99, 0.01))};
    const double least = *std::min_element(std::begin(candidates), std::end(candidates));
    CHECK(d.least_damping_ratio == doctest::Approx(least).epsilon(1e-9));
    CHECK(least == doctest::Approx(zeta_of(-0.7)).epsilon(1e-12));  // the negative real pole, 0.113
    CHECK(d.least_damped_frequency_rad_s == doctest::Approx(M_PI / T).epsilon(1e-9));
    CHECK(d.least_damped_pole.real() == doctest::Approx(-0.7).epsilon(1e-12));
    CHECK(dd::damping_ratio(std::polar(1.0, 0.5), T) == doctest::Approx(0).scale(1));  // on the circle
    CHECK(dd::damping_ratio(0.5, T) == doctest::Approx(1));                             // real positive
}

TEST_CASE("step metrics of known curves") {
    const double A = dd::kStepSize_deg, tau = 0.8, ts = dd::kStepTime_s;
    std::vector<double> t;
    std::vector<std::array<double, 3>> first, second;
    const double zeta = 0.3, wn = 4, wd = wn * std::sqrt(1 - zeta * zeta);
    for (int k = 0; k <= 400000; ++k) {
        const double time = k * 1e-4, after = std::max(0.0, time - ts);
        t.push_back(time);
        const double y1 = time < ts ? 0 : A * (1 - std::exp(-after / tau));
        const double y2 = time < ts ? 0
                                    : A * (1 - std::exp(-zeta * wn * after) *
                                                   (std::cos(wd * after) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * after)));
        first.push_back({0.01 * y1, y1, 0});  // roll coupled at 1 % into the pitch step
        second.push_back({0, 0, y2});
    }
    const dd::StepMetrics m1 = dd::step_metrics(t, first, 1);
    CHECK(m1.rise_time_s == doctest::Approx(tau * std::log(9.0)).epsilon(1e-3));
    CHECK(m1.settling_time_s == doctest::Approx(tau * std::log(50.0)).epsilon(1e-3));
    CHECK(m1.overshoot_pct == 0);
    CHECK(m1.coupling_deg == doctest::Approx(0.01 * A).epsilon(1e-3));
    const dd::StepMetrics m2 = dd::step_metrics(t, second, 2);
    CHECK(m2.overshoot_pct == doctest::Approx(100 * std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta))).epsilon(1e-4));
    // Not settled when the run ends outside the band.
    std::vector<std::array<double, 3>> drifting = first;
    drifting.back()[1] = 2 * A;
    CHECK(std::isinf(dd::step_metrics(t, drifting, 1).settling_time_s));
}

TEST_CASE("a simulated step decays late at the modulus of a closed-loop pole") {
    // The roll step of the paper design settles without oscillation: from 9 s after the step
    // on, its error shrinks by a constant factor per sample, which must be a pole of the loop.
    // (After some 20 s the slower yaw pair, 0.99742, coupled into roll by Ixz, takes over.)
    for (Mode mode : {Mode::Proposed, Mode::Corrected, Mode::Classic}) {
        CAPTURE(std::string(mode_name(mode)));
        const ParamsD p = paper_params(mode);
        const dd::StepTrace trace = dd::step_response(p, dd::nominal_plant(p), 0);
        REQUIRE_FALSE(trace.metrics.diverged);
        const size_t from = static_cast<size_t>(std::lround(10 / p.sample_period_s)), samples = 500;
        const double e0 = dd::kStepSize_deg - trace.angle_deg[from][0];
        const double e1 = dd::kStepSize_deg - trace.angle_deg[from + samples][0];
        REQUIRE(e0 > 0);
        const double decay = std::pow(e1 / e0, 1.0 / samples);
        dd::ClosedLoop loop;
        REQUIRE(dd::build_closed_loop(p, dd::nominal_plant(p), loop) == "");
        const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(loop.M, false).eigenvalues();
        double nearest = 1;
        for (Eigen::Index i = 0; i < poles.size(); ++i) nearest = std::min(nearest, std::fabs(std::abs(poles(i)) - decay));
        CAPTURE(decay);
        CHECK(nearest < 1e-5);
        CHECK(decay < 0.999);  // a real decay, not a stalled run
    }
}

TEST_CASE("the corners' stability agrees with the spectral radius margins") {
    const dd::PlantFamily family{};
    for (Mode mode : {Mode::Proposed, Mode::Corrected, Mode::Classic}) {
        CAPTURE(std::string(mode_name(mode)));
        const ParamsD p = paper_params(mode);
        const dd::Requirements required;
        const dd::FlyingQualities q = dd::flying_qualities(p, family, required);
        const dd::ModeMargins m = dd::mode_margins(p, family);
        REQUIRE(q.corners.size() == 7);
        CHECK(q.corners[0].corner == "nominal");
        CHECK(q.nominal_stable == (m.rho_nominal < 1));
        auto inside = [](const dd::StableRange &r, double v) { return !r.empty && v >= r.lo && v <= r.hi; };
        const bool expected[] = {true,
                                 inside(m.delay_fraction, required.delay_lo),
                                 inside(m.delay_fraction, required.delay_hi),
                                 inside(m.plant_mass_kg, required.mass_lo_kg),
                                 inside(m.plant_mass_kg, required.mass_hi_kg),
                                 inside(m.input_gain, required.gain_lo),
                                 inside(m.input_gain, required.gain_hi)};
        for (size_t i = 0; i < 7; ++i) {
            CAPTURE(q.corners[i].corner);
            CHECK(q.corners[i].stable == expected[i]);
            if (q.corners[i].stable) CHECK_FALSE(q.corners[i].steps[0].metrics.diverged);
        }
    }
}

TEST_CASE("the paper scenario's error splits by superposition, and feedforward leaves the disturbance part alone") {
    // The robust design (robust.json's choice): its pitch errors from the reference and from
    // the disturbance share the frequency 0.001 pi per sample and nearly cancel, which is why
    // feedforward, removing the reference part, makes its pitch worse.
    const ParamsD robust = robust_json_design();
    for (const ParamsD &p : {paper_params(), robust}) {
        const dd::TrackingSplit s = dd::paper_scenario_split(p);
        REQUIRE_FALSE(s.diverged);
        for (size_t a = 0; a < 3; ++a) {
            CAPTURE(a);
            auto whole = [&](const dd::Tracking &r, double corr) {
                const double x = r.rms_deg[a], y = s.disturbance_alone.rms_deg[a];
                return std::sqrt(x * x + y * y + 2 * corr * x * y);
            };
            CHECK(s.both.rms_deg[a] == doctest::Approx(whole(s.reference_alone, s.correlation[a])).epsilon(1e-9));
            CHECK(s.both_feedforward.rms_deg[a] ==
                  doctest::Approx(whole(s.reference_alone_feedforward, s.correlation_feedforward[a])).epsilon(1e-9));
            CHECK(s.both.rms_deg[a] == doctest::Approx(dd::paper_scenario_tracking(p, false).rms_deg[a]).epsilon(1e-15));
            CHECK(s.reference_alone_feedforward.rms_deg[a] < 0.1 * s.reference_alone.rms_deg[a]);  // feedforward works
        }
    }
    const dd::TrackingSplit r = dd::paper_scenario_split(robust);
    CHECK(r.correlation[1] < -0.9);
    CHECK(r.both_feedforward.rms_deg[1] > r.both.rms_deg[1]);
    CHECK(r.both_feedforward.rms_deg[1] == doctest::Approx(r.disturbance_alone.rms_deg[1]).epsilon(0.01));
}
