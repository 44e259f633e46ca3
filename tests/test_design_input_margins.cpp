// The margins at the plant input (input_margins.hpp) against independent numbers:
//  - mu of closed-form cases (diagonal, rank one) and of a brute-force maximization of
//    rho(Q M) over a grid of diagonal unitary Q;
//  - the uniform gain edges from the frequency response against the spectral-radius
//    input_gain edges, and each channel's loop-at-a-time gain margins against the spectral
//    radius with only that channel's input column scaled (to 0.005, the spectral radius
//    search's resolution, and exactly: rho < 1 just inside each edge, > 1 just outside);
//  - the disk margin: its gain range inside every one-channel range, and the loop with the
//    worst disk perturbation, realized as a real first-order system per channel whose
//    response stays on the disk's boundary at every frequency, marginally stable;
//  - one delay added to all three channels (the frequency response's exact delay) against
//    whole-sample delays of the spectral radius, where the two models coincide.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <functional>
#include <string>

#include "input_margins.hpp"
#include "margins.hpp"
#include "spectral_radius.hpp"
#include "structured_singular_value.hpp"
#include "support/design_fixture.hpp"

using namespace dpc;
using namespace dpc::test;
namespace dd = dpc::design;

namespace {

using Complex = std::complex<double>;

struct Analysed {
    std::string label;
    ParamsD design;
    dd::InputLoopResponse response;
    dd::GridResponse grid;
    dd::InputMargins margins;
};

Analysed analyse(Mode mode, double filter_pole = 0) {
    Analysed a;
    a.label = std::string(mode_name(mode)) + ", filter pole " + std::to_string(filter_pole);
    a.design = paper_params(mode);
    a.design.filter_pole = filter_pole;
    REQUIRE(a.response.build(a.design, dd::nominal_plant(a.design)) == "");
    a.grid = dd::grid_response(a.response, a.design.delay_steps, 2);
    a.margins = dd::input_margins(a.response, a.grid);
    return a;
}

/// The stable modes of the paper design, and corrected with the robustness filter.
const Analysed &analysed(int i) {
    static const Analysed cases[] = {analyse(Mode::Proposed), analyse(Mode::DobHold), analyse(Mode::Corrected),
                                     analyse(Mode::Classic), analyse(Mode::Corrected, 0.9)};
    return cases[i];
}
constexpr int kCases = 5;

double rho(const ParamsD &d, const dd::TruePlant &p) { return dd::closed_loop_spectral_radius(d, p); }

/// A critical gain edge found by the frequency response: rho crosses 1 there.
void check_gain_edge(const ParamsD &d, double edge, const std::function<dd::TruePlant(double)> &plant_at,
                     bool upper) {
    CAPTURE(edge);
    const double inside = upper ? edge * (1 - 1e-4) : edge * (1 + 1e-4);
    const double outside = upper ? edge * (1 + 1e-4) : edge * (1 - 1e-4);
    CHECK(rho(d, plant_at(inside)) < 1);
    CHECK(rho(d, plant_at(outside)) > 1);
}

/// The first-order all-pass (z^-1 - beta) / (1 - beta z^-1) whose phase at wT is `phase`
/// in (-pi, 0): beta from -1 (phase 0) to 1 (phase -pi), by bisection.
double all_pass_pole(double wT, double phase) {
    double lo = -1, hi = 1;
    for (int i = 0; i < 200; ++i) {
        const double beta = 0.5 * (lo + hi);
        const double at = -wT - 2 * std::atan2(beta * std::sin(wT), 1 - beta * std::cos(wT));
        (at > phase ? lo : hi) = beta;
    }
    return 0.5 * (lo + hi);
}

/// Channel i's perturbation f(z) = (2 + d(z)) / (2 - d(z)), d(z) = c (1 - beta z) / (z - beta):
/// |d| = |c| at every frequency, d(e^{jw0 T}) = delta. As x(k+1) = p x + v, w = D v + r x.
struct FirstOrder {
    double p, D, r;
};

FirstOrder disk_perturbation(Complex delta, double w0T) {
    double phase = std::arg(delta), sign = 1;
    if (phase > 0) phase -= M_PI, sign = -1;  // -a(z) covers phases (0, pi)
    const double beta = all_pass_pole(w0T, phase);
    const double c = sign * std::abs(delta);
    const double a1 = 2 + c * beta, a0 = -(2 * beta + c), b1 = 2 - c * beta, b0 = c - 2 * beta;
    FirstOrder f;
    f.p = -a0 / a1;
    f.D = b1 / a1;
    f.r = (b0 - f.D * a0) / a1;
    const Complex z = std::polar(1.0, w0T);
    const Complex at_w0 = f.D + f.r / (z - f.p), wanted = (1.0 + delta / 2.0) / (1.0 - delta / 2.0);
    REQUIRE(std::abs(at_w0 - wanted) < 1e-12 * std::abs(wanted));
    return f;
}

}  // namespace

TEST_CASE("mu of three complex scalar blocks: closed forms and a brute-force maximization") {
    // Diagonal: the largest entry. Rank one, a b^T: sum |a_i b_i|.
    dd::Mat3c diagonal = dd::Mat3c::Zero();
    diagonal.diagonal() << Complex(0.3, 0.4), Complex(-2, 1), Complex(0, 0.7);
    const dd::MuBound d = dd::mu_diagonal(diagonal);
    CHECK(d.upper == doctest::Approx(std::sqrt(5.0)).epsilon(1e-12));
    const Eigen::Vector3cd a(Complex(1, 2), Complex(-0.5, 0.1), Complex(3, -1)), b(Complex(0.2, 0), Complex(2, 2), Complex(-1, 0.5));
    const dd::Mat3c rank_one = a * b.transpose();
    double sum = 0;
    for (int i = 0; i < 3; ++i) sum += std::abs(a(i) * b(i));
    const dd::MuBound r1 = dd::mu_diagonal(rank_one);
    CHECK(r1.upper == doctest::Approx(sum).epsilon(1e-9));
    CHECK(r1.lower == doctest::Approx(sum).epsilon(1e-9));

    // A general matrix: the D-scaled bound equals max over Q of rho(Q M) (exact for three
    // blocks), found here by brute force on a 1-degree grid of the two relative phases.
    dd::Mat3c M;
    M << Complex(0.4, -1.1), Complex(2.0, 0.3), Complex(-0.7, 0.2), Complex(0.1, 0.9), Complex(-0.3, -0.6),
        Complex(1.5, 1.0), Complex(-2.2, 0.4), Complex(0.6, -0.8), Complex(0.9, 0.1);
    double brute = 0;
    for (int i = 0; i < 360; ++i)
        for (int j = 0; j < 360; ++j) {
            const Eigen::Vector3cd q(std::polar(1.0, i * M_PI / 180), std::polar(1.0, j * M_PI / 180), 1.0);
            const Eigen::Vector3cd e = Eigen::ComplexEigenSolver<dd::Mat3c>(dd::Mat3c(q.asDiagonal() * M), false).eigenvalues();
            brute = std::max(brute, e.cwiseAbs().maxCoeff());
        }
    const dd::MuBound mu = dd::mu_diagonal(M);
    CHECK(mu.upper >= brute * (1 - 1e-12));
    CHECK(mu.upper == doctest::Approx(brute).epsilon(1e-4));  // the grid's resolution
    CHECK(mu.lower == doctest::Approx(mu.upper).epsilon(1e-9));
    // The worst perturbation makes I + Delta M singular with |d_i| = 1 / mu.
    Eigen::Vector3cd delta(mu.worst[0], mu.worst[1], mu.worst[2]);
    CHECK(std::abs((dd::Mat3c::Identity() + delta.asDiagonal() * M).determinant()) < 1e-12);
    for (int i = 0; i < 3; ++i) CHECK(std::abs(delta(i)) == doctest::Approx(1 / mu.upper).epsilon(1e-12));
}

TEST_CASE("uniform gain edges from the frequency response equal the spectral radius input_gain edges") {
    for (int c = 0; c < kCases; ++c) {
        const Analysed &a = analysed(c);
        CAPTURE(a.label);
        int radii = 0;
        auto uniform = [&](double g) { return dd::plant_with_gain(a.design, g); };
        const dd::StableRange by_radius = dd::gain_range(a.design, uniform, dd::MarginSearch{}, radii);
        const dd::UniformMargins &u = a.margins.uniform;
        CHECK(u.gain.up == doctest::Approx(by_radius.hi).epsilon(0.005));
        if (by_radius.lo_at_limit) {
            CHECK(u.gain.down < by_radius.lo);
        } else {
            CHECK(u.gain.down == doctest::Approx(by_radius.lo).epsilon(0.005));
            check_gain_edge(a.design, u.gain.down, uniform, false);
        }
        check_gain_edge(a.design, u.gain.up, uniform, true);
    }
}

TEST_CASE("each channel's gain margins are the spectral radius edges with only its input column scaled") {
    for (int c = 0; c < kCases; ++c) {
        const Analysed &a = analysed(c);
        for (int channel = 0; channel < 3; ++channel) {
            CAPTURE(a.label);
            CAPTURE(channel);
            const dd::LoopAtATime &m = a.margins.channels[static_cast<size_t>(channel)];
            auto alone = [&](double g) { return dd::plant_with_channel_gain(a.design, channel, g); };
            int radii = 0;
            const dd::StableRange by_radius = dd::gain_range(a.design, alone, dd::MarginSearch{}, radii);
            if (by_radius.hi_at_limit) {
                CHECK(m.gain.up > by_radius.hi);
            } else {
                CHECK(m.gain.up == doctest::Approx(by_radius.hi).epsilon(0.005));
                check_gain_edge(a.design, m.gain.up, alone, true);
            }
            if (by_radius.lo_at_limit) {
                CHECK(m.gain.down < by_radius.lo);
            } else {
                CHECK(m.gain.down == doctest::Approx(by_radius.lo).epsilon(0.005));
                check_gain_edge(a.design, m.gain.down, alone, false);
            }
        }
    }
}

TEST_CASE("the disk margin lies inside every one-channel range, and its worst perturbation is marginal") {
    for (int c = 0; c < kCases; ++c) {
        const Analysed &a = analysed(c);
        CAPTURE(a.label);
        const dd::DiskMargin &disk = a.margins.disk;
        CAPTURE(disk.alpha);
        REQUIRE(disk.alpha > 0);
        CHECK(disk.mu_lower == doctest::Approx(1 / disk.alpha).epsilon(1e-9));  // the bound is mu itself
        for (const dd::LoopAtATime &m : a.margins.channels) {
            CHECK(disk.gain_lo >= m.gain.down);
            CHECK(disk.gain_hi <= m.gain.up);
        }
        CHECK(disk.gain_lo >= a.margins.uniform.gain.down);
        CHECK(disk.gain_hi <= a.margins.uniform.gain.up);

        // w = F(z) v per channel, closed around the loop broken at the input.
        dd::LoopAtInput open;
        REQUIRE(dd::build_loop_at_input(a.design, dd::nominal_plant(a.design), open) == "");
        const double w0T = disk.frequency_rad_s * a.design.sample_period_s;
        Eigen::Matrix3d P = Eigen::Matrix3d::Zero(), D = P, R = P;
        for (int i = 0; i < 3; ++i) {
            CHECK(std::abs(disk.worst[static_cast<size_t>(i)]) <= disk.alpha * (1 + 1e-9));
            const FirstOrder f = disk_perturbation(disk.worst[static_cast<size_t>(i)], w0T);
            CHECK(std::fabs(f.p) < 1);
            P(i, i) = f.p, D(i, i) = f.D, R(i, i) = f.r;
        }
        const Eigen::Index n = open.A.rows();
        Eigen::MatrixXd closed(n + 3, n + 3);
        closed << open.A + open.B * D * open.C, open.B * R, open.C, P;
        CHECK(dd::spectral_radius(closed) == doctest::Approx(1).epsilon(1e-6));
        // A slightly smaller perturbation is stable: the disk margin is the edge.
        for (int i = 0; i < 3; ++i) {
            const FirstOrder f = disk_perturbation(0.97 * disk.worst[static_cast<size_t>(i)], w0T);
            P(i, i) = f.p, D(i, i) = f.D, R(i, i) = f.r;
        }
        closed << open.A + open.B * D * open.C, open.B * R, open.C, P;
        CHECK(dd::spectral_radius(closed) < 1);
    }
}

TEST_CASE("a delay on all three channels: the exact delay margin against whole-sample delays") {
    // The spectral radius blends two samples for a fractional delay ((1 - f) + f z^-1, a low-pass
    // whose gain falls to |1 - 2f| at Nyquist); the frequency response applies e^{-jwt} exactly.
    // They coincide at whole samples: every whole delay inside the exact interval is stable,
    // and the first one beyond each edge is not.
    for (int c = 0; c < kCases; ++c) {
        const Analysed &a = analysed(c);
        CAPTURE(a.label);
        const dd::UniformMargins &u = a.margins.uniform;
        CAPTURE(u.delay_less_samples);
        CAPTURE(u.delay_more_samples);
        const int h = a.design.delay_steps;
        for (int j = -static_cast<int>(std::floor(u.delay_less_samples)); j <= u.delay_more_samples; ++j) {
            CAPTURE(j);
            CHECK(rho(a.design, dd::plant_with_delay(a.design, h + j)) < 1);
        }
        const int beyond_hi = static_cast<int>(std::floor(u.delay_more_samples)) + 1;
        const int beyond_lo = -static_cast<int>(std::floor(u.delay_less_samples)) - 1;
        if (beyond_hi <= 10) CHECK(rho(a.design, dd::plant_with_delay(a.design, h + beyond_hi)) > 1);
        if (beyond_lo >= -10) CHECK(rho(a.design, dd::plant_with_delay(a.design, h + beyond_lo)) > 1);
    }
}

TEST_CASE("loop-at-a-time figures are consistent with their definitions") {
    const Analysed &a = analysed(0);
    for (int channel = 0; channel < 3; ++channel) {
        const dd::LoopAtATime &m = a.margins.channels[static_cast<size_t>(channel)];
        CAPTURE(channel);
        REQUIRE_FALSE(m.gain_crossovers_rad_s.empty());
        // At the phase margin's crossover |l| = 1 and the phase is the margin away from -180 deg.
        const Complex l = dd::loop_at_a_time(a.response.at(m.phase_margin_rad_s), channel);
        CHECK(std::abs(l) == doctest::Approx(1).epsilon(1e-9));
        CHECK(180 - std::fabs(std::arg(l)) * 180 / M_PI == doctest::Approx(m.phase_margin_deg).epsilon(1e-9));
        // At the upper gain margin's frequency l is real, -1 / gain_up.
        const Complex at_up = dd::loop_at_a_time(a.response.at(m.gain.up_rad_s), channel);
        CHECK(at_up.real() == doctest::Approx(-1 / m.gain.up).epsilon(1e-9));
        CHECK(std::fabs(at_up.imag()) < 1e-9 * std::abs(at_up));
        // The delay margin rotates l at its crossover onto -1.
        const Complex rotated = dd::loop_at_a_time(a.response.at(m.delay_margin_rad_s), channel) *
                                std::polar(1.0, -m.delay_margin_rad_s * m.delay_margin_ms * 1e-3);
        CHECK(std::abs(rotated + 1.0) < 1e-8);
    }
}
