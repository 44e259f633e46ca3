// Shared fixture of the design tests: a mismatched plant started from a pseudo-random
// state and past input history (deterministic: wobble, not <random>).
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#include <doctest/doctest.h>

#include "mismatched_plant.hpp"
#include "robust_search.hpp"
#include "support/paper_fixture.hpp"

namespace dpc::test {

/// robust.json's choice (the earlier robust search's, rounded to 5 digits): the one home of
/// these numbers in the tests.
inline design::DesignChoice robust_json_choice() {
    design::DesignChoice c;
    c.scale_rows({{1.0264, 1.1313, 3.4581}});
    c.observer_eigenvalue = {{0.98015, 0.99674, 0.98224}};
    c.omega0_rad_s = 0.3296;
    c.predictor_order = 0;
    c.filter_pole = 0.99062;
    return c;
}

/// robust.json's design, from its choice on the paper design.
inline ParamsD robust_json_design() {
    ParamsD d;
    REQUIRE(design::design_from_choice(paper_params(), robust_json_choice(), d) == "");
    return d;
}

/// x(0) and the plant's past commands u(-1) .. u(-h_p - 1) off the trim, from `seed`.
inline design::MismatchedPlant plant_from_random_start(const design::TruePlant &plant, const VecU &trim_input,
                                                       long seed) {
    VecX x0;
    for (int i = 0; i < 6; ++i) x0(i) = 0.05 * wobble(seed, i);
    design::MismatchedPlant sim(plant, trim_input, x0);
    for (int j = 1; j <= static_cast<int>(plant.delay_steps) + 1; ++j)
        sim.set_past_input(j, VecU(-trim_input + 0.01 * VecU(wobble(j, 0), wobble(j, 1), wobble(j, 2))));
    return sim;
}

/// max |x| over the second quarter and over the last quarter of an N-step run of the real
/// controller against `plant`, from a random start, reference 0, no disturbance.
inline std::pair<double, double> envelopes(const ParamsD &p, const design::TruePlant &plant, long steps) {
    ControllerD<64, 4> ctl;
    REQUIRE(ctl.init(p) == Status::Ok);
    design::MismatchedPlant sim = plant_from_random_start(plant, p.trim_input, 5);
    double early = 0, late = 0;
    long rejected = 0;  // one assertion for the run, not one per step
    for (long k = 0; k < steps; ++k) {
        VecU u = VecU::Zero();
        rejected += ctl.step(sim.state(), VecX::Zero(), nullptr, u) != Status::Ok;
        sim.advance(u);
        const double size = sim.state().cwiseAbs().maxCoeff();
        if (k >= steps / 4 && k < steps / 2) early = std::max(early, size);
        if (k >= 3 * steps / 4) late = std::max(late, size);
    }
    REQUIRE(rejected == 0);
    return {early, late};
}

/// Steps for a mode of spectral radius rho to change the envelope by a factor 1e6 over
/// half the run, N/2 |ln rho| = ln 1e6, within 4000 .. 600 000.
inline long steps_to_show(double rho) {
    return std::min(600000L, std::max(4000L, static_cast<long>(std::ceil(4 * std::log(1e3) / std::fabs(std::log(rho))))));
}

}  // namespace dpc::test
