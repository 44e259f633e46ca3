// The robustness filter on the eq. (29) correction (our extension, not the paper's):
//   chi(k) = xp(k) + e_f(k),  e(k) = x(k) - xp(k-h) for k >= h (0 before),
//   e_f(k) = p e_f(k-1) + (1 - p) e(k),  e_f = 0 before the first sample.
// Properties: p = 0 is the unfiltered correction bit for bit; the filter's response to a
// step in e is (1 - p^(n+1)) of the step, n samples after it, starting at k = h at the
// earliest; invalid poles are rejected with their own status.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "sim/plant/discrete_plant.hpp"
#include "support/paper_fixture.hpp"

using namespace dpc;
using namespace dpc::test;

namespace {

struct NoDisturbance {
    VecU at_sample(long) const { return VecU::Zero(); }
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The closed loop on the exact model, reference 0 and no disturbance, so that everything
/// stays exactly 0 until a constant bias `bias` is added to the measured state from sample
/// `bias_from` on. Then the plant moves only h samples later, and xp(k-h) is still 0 for
/// k < bias_from + h: the prediction error is an exact step of height `bias`.
/// Returns chi(k) - xp(k) for k = 0 .. steps-1.
std::vector<VecX> filtered_error_after_bias(Mode mode, double pole, long bias_from, const VecX &bias, long steps) {
    ParamsD p = paper_params(mode);
    p.filter_pole = pole;
    ControllerD<> ctl;
    REQUIRE(ctl.init(p) == Status::Ok);
    sim::DiscretePlant<double, 64> plant;
    REQUIRE(plant.configure(p.A, p.B, p.trim_input, p.delay_steps, VecX::Zero()));
    std::vector<VecX> out;
    for (long k = 0; k < steps; ++k) {
        const VecX measured = k >= bias_from ? VecX(plant.state() + bias) : plant.state();
        VecU u = VecU::Zero();
        REQUIRE(ctl.step(measured, VecX::Zero(), nullptr, u) == Status::Ok);
        out.push_back(ctl.telemetry().chi - ctl.telemetry().xp);
        plant.advance(u, NoDisturbance{});
    }
    return out;
}

}  // namespace

TEST_CASE("with filter pole 0 the correction is x(k) - xp(k-h) itself, bit for bit") {
    for (Mode mode : {Mode::Corrected, Mode::Proposed}) {
        CAPTURE(mode_name(mode));
        const ParamsD p = paper_params(mode);
        REQUIRE(p.filter_pole == 0.0);
        ControllerD<> ctl;
        REQUIRE(ctl.init(p) == Status::Ok);
        sim::DiscretePlant<double, 64> plant;
        REQUIRE(plant.configure(p.A, p.B, p.trim_input, p.delay_steps, VecX::Zero()));
        const sim::Reference<double> ref = test::paper_reference();
        const sim::Disturbance<double> dist = test::paper_disturbance();
        const int h = p.delay_steps;
        std::vector<VecX> xp;
        long mismatches = 0;
        for (long k = 0; k < 300; ++k) {
            const VecX x = plant.state();
            VecU u = VecU::Zero();
            REQUIRE(ctl.step(x, ref.at_sample(k + reference_lead(p.mode, h)), nullptr, u) == Status::Ok);
            const auto t = ctl.telemetry();
            xp.push_back(t.xp);
            for (int r = 0; r < 6; ++r) {
                const double weight = k >= h ? 1.0 : 0.0;
                const double past = k >= h ? xp[static_cast<size_t>(k - h)](r) : 0.0;
                mismatches += !same_bits(t.chi(r), t.xp(r) + weight * (x(r) - past));
            }
            plant.advance(u, dist);
        }
        CHECK(mismatches == 0);
    }
}

TEST_CASE("the filter's step response is 1 - p^(n+1), n samples after a step in the prediction error") {
    const int h = 30;
    const VecX bias = (VecX() << 0.01, -0.02, 0.03, 0.004, -0.005, 0.006).finished();
    for (Mode mode : {Mode::Corrected, Mode::Proposed}) {
        for (double pole : {0.0, 0.5, 0.98}) {
            CAPTURE(mode_name(mode));
            CAPTURE(pole);
            const long step_at = 35;  // after k = h: the step itself
            const std::vector<VecX> ef = filtered_error_after_bias(mode, pole, step_at, bias, step_at + h);
            double worst = 0;
            for (long k = 0; k < step_at + h; ++k) {
                const double fraction = k < step_at ? 0.0 : 1.0 - std::pow(pole, static_cast<double>(k - step_at + 1));
                worst = std::max(worst, max_abs_diff(ef[static_cast<size_t>(k)], fraction * bias));
            }
            CHECK(worst <= 1e-15);
        }
    }
}

TEST_CASE("the filter starts at k = h from zero: a bias before then enters as a step at k = h") {
    const int h = 30;
    const VecX bias = VecX::Constant(0.01);
    const double pole = 0.9;
    const std::vector<VecX> ef = filtered_error_after_bias(Mode::Corrected, pole, 10, bias, 2 * h);
    for (long k = 0; k < h; ++k) CHECK(ef[static_cast<size_t>(k)].cwiseAbs().maxCoeff() == 0.0);
    double worst = 0;
    for (long k = h; k < 10 + h; ++k)
        worst = std::max(worst, max_abs_diff(ef[static_cast<size_t>(k)],
                                             (1.0 - std::pow(pole, static_cast<double>(k - h + 1))) * bias));
    CHECK(worst <= 1e-15);
}

TEST_CASE("a filter pole outside [0, 1) or not finite is rejected and leaves the controller as it was") {
    ControllerD<> ctl;
    ParamsD p = paper_params(Mode::Corrected);
    p.filter_pole = 0.5;
    REQUIRE(ctl.init(p) == Status::Ok);
    for (double bad : {1.0, 1.5, -1e-300, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        CAPTURE(bad);
        ParamsD q = p;
        q.filter_pole = bad;
        CHECK(ctl.init(q) == Status::BadFilterPole);
        CHECK(ctl.initialized());
    }
    CHECK(std::string(status_string(Status::BadFilterPole)).find("filter pole p") != std::string::npos);
}
