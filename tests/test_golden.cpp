// MODEL.md section 6 golden values of the paper scenario: the double-precision core within
// the 10 printed digits, the float C API within 1e-6, and the trim invariance of section 5.
#include <doctest/doctest.h>

#include "sim/paper_study.hpp"
#include "simulation.hpp"
#include "support/paper_fixture.hpp"

using namespace dpc;
using namespace dpc::test;

namespace {

struct Golden {
    Mode mode;
    long k;
    double x[6];
};

const Golden kGolden[] = {
    {Mode::Proposed, 100, {0.01176691248, 0.04110843663, 0.009212096343, 0.01021223761, 0.05860601082, 0.02406025924}},
    {Mode::Proposed, 1000, {0.08718336856, 0.005520666812, 0.1896388272, 0.00124985744, -0.05459562181, -0.006010890125}},
    {Mode::Proposed, 9999, {0.002789123312, -0.006181072067, 0.1749710675, -0.01400614229, 0.05460227938, 5.128736299e-05}},
    {Mode::Classic, 100, {0.02198717497, 0.0447440383, 0.009639714936, 0.04179001722, 0.07106161008, 0.02552041525}},
    {Mode::Classic, 1000, {0.2371778692, 0.03125474093, 0.2160304125, -0.05880053005, -0.07361434744, -0.01282128625}},
    {Mode::Classic, 9999, {-0.1456130769, -0.03206052121, 0.1478752792, 0.04497526903, 0.07357163227, 0.007616556533}},
};

/// a rounds to the printed 10-significant-digit value b: |a - b| <= half a unit of b's 10th
/// digit (plus 1e-14 relative for the golden run's own double rounding).
bool within_printed_digits(double a, double b) {
    const double unit = std::pow(10.0, std::floor(std::log10(std::fabs(b))) - 9);
    return std::fabs(a - b) <= 0.5 * unit + 1e-14 * std::fabs(b);
}

sim::SimResult run(Mode mode, sim::Precision precision, double counter_torque = 3.8) {
    sim::Study<double> s = sim::paper_study<double>();
    s.controller.mode = mode;
    s.model.C_mr = s.plant.heli.C_mr = counter_torque;
    return sim::run_simulation(s, precision);
}

}  // namespace

TEST_CASE("double-precision core reproduces the golden states to the printed 10 digits") {
    for (Mode mode : {Mode::Proposed, Mode::Classic}) {
        const sim::SimResult r = run(mode, sim::Precision::Double);
        REQUIRE(r.samples.size() == 10000);
        for (const Golden &g : kGolden) {
            if (g.mode != mode) continue;
            CAPTURE(g.k);
            for (size_t i = 0; i < 6; ++i) CHECK(within_printed_digits(r.samples[static_cast<size_t>(g.k)].x[i], g.x[i]));
        }
    }
}

TEST_CASE("double-precision core reproduces the golden u, dhat and Dhat of proposed at k = 1000") {
    const sim::SimResult r = run(Mode::Proposed, sim::Precision::Double);
    const sim::Sample &s = r.samples[1000];
    const double u[3] = {0.000716182514, -0.002729347243, -4.76217775};
    const double dhat[3] = {4.267730042e-05, 4.839960837e-05, 0.000400316274};
    const double Dhat[3] = {-0.001140923977, -0.00113509048, -0.0007740125624};
    for (size_t i = 0; i < 3; ++i) {
        CHECK(within_printed_digits(s.u[i], u[i]));
        CHECK(within_printed_digits(s.dhat[i], dhat[i]));
        CHECK(within_printed_digits(s.dpred[i], Dhat[i]));
    }
}

TEST_CASE("the float C API stays within 1e-6 rad of the golden states over the whole run") {
    for (Mode mode : {Mode::Proposed, Mode::Classic}) {
        const sim::SimResult r = run(mode, sim::Precision::Float);
        REQUIRE(r.samples.size() == 10000);
        for (const Golden &g : kGolden) {
            if (g.mode != mode) continue;
            for (size_t i = 0; i < 6; ++i) CHECK(std::fabs(r.samples[static_cast<size_t>(g.k)].x[i] - g.x[i]) <= 1e-6);
        }
    }
}

TEST_CASE("float and double runs agree within 1e-6 at every sample in every converging mode") {
    for (Mode mode : {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic}) {
        CAPTURE(mode_name(mode));
        const sim::SimResult f = run(mode, sim::Precision::Float), d = run(mode, sim::Precision::Double);
        REQUIRE(f.samples.size() == d.samples.size());
        double worst = 0;
        for (size_t k = 0; k < f.samples.size(); ++k)
            for (size_t i = 0; i < 6; ++i) worst = std::max(worst, std::fabs(f.samples[k].x[i] - d.samples[k].x[i]));
        CHECK(worst <= 1e-6);
    }
}

TEST_CASE("the known 3.8 N m trim changes nothing: the run equals the zero-trim run to rounding") {
    // Linear plant, trim known to the controller: every state should be identical up to
    // the rounding of u = v - M_d and v = u + M_d (|u3| ~ 4.76, one ulp ~ 1e-15).
    for (Mode mode : {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic}) {
        CAPTURE(mode_name(mode));
        const sim::SimResult with = run(mode, sim::Precision::Double, 3.8), without = run(mode, sim::Precision::Double, 0.0);
        double worst_x = 0, worst_net_u3 = 0;
        const double Md3 = 3.8 / 0.7978;
        for (size_t k = 0; k < with.samples.size(); ++k) {
            for (size_t i = 0; i < 6; ++i) worst_x = std::max(worst_x, std::fabs(with.samples[k].x[i] - without.samples[k].x[i]));
            worst_net_u3 = std::max(worst_net_u3, std::fabs((with.samples[k].u[2] + Md3) - without.samples[k].u[2]));
        }
        CHECK(worst_x <= 1e-12);
        CHECK(worst_net_u3 <= 1e-12);
    }
}
