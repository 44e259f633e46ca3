// The recommended design (sim_host/design/designs/recommended.json, the robust search's result
// rounded to 5 digits) against its targets, by analysis and by simulation of the real
// controller: stable and damped (rho <= 0.998) over true delays h-2 .. h+2, 8 .. 15 kg and an
// input gain of 0.5 .. 1.7; a multi-loop disk margin of at least 0.5 at the input; better
// than corrected on every axis of the paper scenario, and no worse with feedforward than
// without. Its tracking, 1.57x the paper design's (the 1.5x target is not met), is pinned.
#include <doctest/doctest.h>

#include <string>

#include "design_build.hpp"
#include "design_file.hpp"
#include "flying_qualities.hpp"
#include "input_margins.hpp"
#include "margins.hpp"
#include "support/design_fixture.hpp"
#include "support/shipped_files.hpp"
#include "tracking.hpp"

using namespace dpc;
using namespace dpc::test;
namespace dd = dpc::design;

namespace {

const dd::DesignFile &recommended_file() {
    static const dd::DesignFile f = [] {
        dd::DesignFile file;
        REQUIRE(dd::read_design_file(dpc::test::design_file("recommended.json"), file) == "");
        return file;
    }();
    return f;
}

ParamsD recommended() {
    dd::DesignFile f = recommended_file();
    dd::BuiltDesign built;
    REQUIRE(dd::build_design(f, built) == "");
    return built.design;
}

}  // namespace

TEST_CASE("the recommended design's file states the requirements it was found for") {
    const dd::Requirements &r = recommended_file().required;
    CHECK(r.delay_lo == -2);
    CHECK(r.delay_hi == 2);
    CHECK(r.mass_lo_kg == 8);
    CHECK(r.mass_hi_kg == 15);
    CHECK(r.gain_lo == 0.5);
    CHECK(r.gain_hi == 1.7);
    CHECK(r.slowest_spectral_radius == 0.998);
    CHECK(r.disk_margin == 0.5);
    CHECK(r.feedforward_not_worse);
}

TEST_CASE("the recommended design meets its margins and its damping at every required check point") {
    const ParamsD d = recommended();
    const dd::Requirements &r = recommended_file().required;
    dd::MarginSearch search;
    search.delay_span_samples = 3;
    const dd::ModeMargins m = dd::mode_margins(d, dd::PlantFamily{}, search);
    CHECK(m.delay_fraction.lo <= r.delay_lo);
    CHECK(m.delay_fraction.hi >= r.delay_hi);
    CHECK(m.plant_mass_kg.lo <= r.mass_lo_kg);
    CHECK(m.plant_mass_kg.hi >= r.mass_hi_kg);
    CHECK(m.input_gain.lo <= r.gain_lo);
    CHECK(m.input_gain.hi >= r.gain_hi);
    // Damping on the delay grid of the search (every 0.25 sample here, finer than its 0.5), at
    // the masses and gains between the ends too.
    auto damped = [&](const dd::TruePlant &p) {
        const double rho = dd::closed_loop_spectral_radius(d, p);
        CAPTURE(rho);
        CHECK(rho <= r.slowest_spectral_radius);
    };
    for (double t = r.delay_lo; t <= r.delay_hi + 1e-9; t += 0.25) damped(dd::plant_with_delay(d, d.delay_steps + t));
    for (double kg = r.mass_lo_kg; kg <= r.mass_hi_kg + 1e-9; kg += 1) damped(dd::plant_with_mass(d, dd::PlantFamily{}, kg));
    for (double g = r.gain_lo; g <= r.gain_hi + 1e-9; g += 0.1) damped(dd::plant_with_gain(d, g));
}

TEST_CASE("the recommended design's disk margin at the input is at least 0.5") {
    const ParamsD d = recommended();
    dd::InputLoopResponse response;
    REQUIRE(response.build(d, dd::nominal_plant(d)) == "");
    const dd::InputMargins m = dd::input_margins(response, dd::grid_response(response, d.delay_steps, 2));
    CHECK(m.disk.alpha >= 0.5);
    CHECK(m.disk.gain_lo <= 0.6);
    CHECK(m.disk.gain_hi >= 1.667);
    CHECK(m.disk.phase_deg >= 28.07);
    for (const dd::LoopAtATime &c : m.channels) CHECK(c.gain.up >= 1.7);
}

TEST_CASE("the recommended design stays bounded in simulation at the edge of every requirement") {
    const ParamsD d = recommended();
    const dd::Requirements &r = recommended_file().required;
    const double h = d.delay_steps;
    for (const dd::TruePlant &plant :
         {dd::plant_with_delay(d, h + r.delay_lo), dd::plant_with_delay(d, h + r.delay_hi),
          dd::plant_with_delay(d, h - 1.5), dd::plant_with_delay(d, h + 1.37),
          dd::plant_with_mass(d, dd::PlantFamily{}, r.mass_lo_kg), dd::plant_with_mass(d, dd::PlantFamily{}, r.mass_hi_kg),
          dd::plant_with_gain(d, r.gain_lo), dd::plant_with_gain(d, r.gain_hi)}) {
        CAPTURE(plant.delay_steps);
        CAPTURE(plant.input_gain(0));
        const double rho = dd::closed_loop_spectral_radius(d, plant);
        REQUIRE(rho < 1);
        const auto run = envelopes(d, plant, steps_to_show(rho));
        CHECK(run.second < run.first);
    }
}

TEST_CASE("the recommended design beats corrected on every axis and is no worse with feedforward") {
    const ParamsD d = recommended();
    const dd::Tracking plain = dd::paper_scenario_tracking(d, false), ff = dd::paper_scenario_tracking(d, true);
    const dd::Tracking corrected = dd::paper_scenario_tracking(paper_params(Mode::Corrected), false);
    const dd::Tracking paper = dd::paper_scenario_tracking(paper_params(), false);
    REQUIRE_FALSE(plain.diverged);
    REQUIRE_FALSE(ff.diverged);
    double worst = 0;
    for (size_t a = 0; a < 3; ++a) {
        CAPTURE(a);
        CHECK(plain.rms_deg[a] < corrected.rms_deg[a]);
        CHECK(ff.rms_deg[a] <= plain.rms_deg[a]);
        worst = std::max(worst, plain.rms_deg[a] / paper.rms_deg[a]);
    }
    CHECK(worst == doctest::Approx(1.574).epsilon(0.002));  // pitch; the target of 1.5x is missed
}
