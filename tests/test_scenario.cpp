// The scenario's portable float trigonometry: within 2 float ulp of the true values over
// the arguments the paper scenario and long runs reach.
#include <doctest/doctest.h>

#include <cmath>

#include "sim/portable_trig.hpp"

using dpc::sim::scenario_cos;
using dpc::sim::scenario_sin;

TEST_CASE("portable float sin and cos are within 2 ulp (of 1) of double sin and cos") {
    const double ulp = std::ldexp(1.0, -23);  // float epsilon: one ulp at 1
    double worst = 0;
    for (long i = -2000000; i <= 2000000; ++i) {
        const float x = static_cast<float>(i) * 0.0025f;  // |x| <= 5000 rad
        const double xs = static_cast<double>(x);
        worst = std::max(worst, std::fabs(static_cast<double>(scenario_sin(x)) - std::sin(xs)));
        worst = std::max(worst, std::fabs(static_cast<double>(scenario_cos(x)) - std::cos(xs)));
    }
    CHECK(worst <= 2 * ulp);
    CHECK(scenario_sin(0.0f) == 0.0f);
    CHECK(scenario_cos(0.0f) == 1.0f);
}
