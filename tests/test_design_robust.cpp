// The robust design the search found (dpc_design_bench robust, rounded to 5 digits): it
// meets robust.json's requirements (stable over true delay h-2..h+2, mass 8..15 kg, input
// gain 0.5..2), by analysis (the exact margins) and by simulation of the real controller
// at the edges of every requirement, and it tracks the paper scenario better
// than `corrected` on every axis.
#include <doctest/doctest.h>

#include "margins.hpp"
#include "robust_search.hpp"
#include "support/design_fixture.hpp"
#include "tracking.hpp"

using namespace dpc;
using namespace dpc::test;
namespace dd = dpc::design;

namespace {

ParamsD robust_design() { return robust_json_design(); }

const dd::Requirements kRequired{};  // h-2..h+2, 8..15 kg, 0.5..2

}  // namespace

TEST_CASE("the robust design meets its margins by analysis") {
    const ParamsD d = robust_design();
    dd::MarginSearch search;
    search.delay_span_samples = 3;  // the requirement is +-2; the full report shows +-10
    const dd::ModeMargins m = dd::mode_margins(d, dd::PlantFamily{}, search);
    CHECK(m.rho_nominal < 1);
    CHECK(m.delay_samples.lo <= -2);
    CHECK(m.delay_samples.hi >= 2);
    CHECK(m.delay_fraction.lo <= kRequired.delay_lo);
    CHECK(m.delay_fraction.hi >= kRequired.delay_hi);
    CHECK(m.plant_mass_kg.lo <= kRequired.mass_lo_kg);
    CHECK(m.plant_mass_kg.hi >= kRequired.mass_hi_kg);
    CHECK(m.input_gain.lo <= kRequired.gain_lo);
    CHECK(m.input_gain.hi >= kRequired.gain_hi);
}

TEST_CASE("the robust design stays bounded in simulation at the edge of every requirement") {
    const ParamsD d = robust_design();
    const double h = d.delay_steps;
    const dd::TruePlant edges[] = {
        dd::plant_with_delay(d, h + kRequired.delay_lo),         dd::plant_with_delay(d, h + kRequired.delay_hi),
        dd::plant_with_delay(d, h - 1.5),                        dd::plant_with_delay(d, h + 1.37),
        dd::plant_with_mass(d, dd::PlantFamily{}, kRequired.mass_lo_kg),
        dd::plant_with_mass(d, dd::PlantFamily{}, kRequired.mass_hi_kg),
        dd::plant_with_gain(d, kRequired.gain_lo),               dd::plant_with_gain(d, kRequired.gain_hi)};
    for (const dd::TruePlant &plant : edges) {
        CAPTURE(plant.delay_steps);
        CAPTURE(plant.input_gain(0));
        const double rho = dd::closed_loop_spectral_radius(d, plant);
        CAPTURE(rho);
        REQUIRE(rho < 1);
        const auto run = envelopes(d, plant, steps_to_show(rho));
        CHECK(run.second < run.first);
    }
}

TEST_CASE("the robust design tracks the paper scenario better than corrected on every axis") {
    ParamsD corrected = paper_params(Mode::Corrected);
    const dd::Tracking mine = dd::paper_scenario_tracking(robust_design(), false);
    const dd::Tracking theirs = dd::paper_scenario_tracking(corrected, false);
    REQUIRE_FALSE(mine.diverged);
    for (size_t a = 0; a < 3; ++a) CHECK(mine.rms_deg[a] < theirs.rms_deg[a]);
}
