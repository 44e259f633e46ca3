// The exact margins of the paper design (Table II's K and L, r = 2, omega0 = 0.35, h = 30,
// T = 0.01, Euler, 10 kg) against simulation: just inside every edge the real controller's
// closed loop with the mismatched plant stays bounded, just outside it grows. "Just" is one
// resolution step inside the reported edge and two beyond it (steps of 0.01 sample, 0.05 kg,
// 0.005 in gain; for whole delays the last stable offset and the next); the run is long
// enough for the spectral radius there to show (steps_to_show). Also the paper design's margins
// mode by mode.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "margins.hpp"
#include "support/design_fixture.hpp"

using namespace dpc;
using namespace dpc::test;
namespace dd = dpc::design;

namespace {

const dd::Margins &paper_margins() {
    static const dd::Margins m = dd::margins_all_modes(paper_params(), dd::PlantFamily{});
    return m;
}

/// The analysis says stable inside and unstable outside; the simulation must agree.
void check_edge(const ParamsD &p, const dd::TruePlant &inside, const dd::TruePlant &outside) {
    const double rho_in = dd::closed_loop_spectral_radius(p, inside);
    const double rho_out = dd::closed_loop_spectral_radius(p, outside);
    CAPTURE(rho_in);
    CAPTURE(rho_out);
    REQUIRE(rho_in < 1);
    REQUIRE(rho_out > 1);
    const auto in = envelopes(p, inside, steps_to_show(rho_in));
    CHECK(in.second < in.first);  // decaying
    const auto out = envelopes(p, outside, steps_to_show(rho_out));
    CHECK(out.second > 100 * out.first);  // growing
}

void check_range(const ParamsD &p, const dd::StableRange &r, double step,
                 dd::TruePlant (*at)(const ParamsD &, double)) {
    REQUIRE_FALSE(r.empty);
    if (!r.lo_at_limit) {
        CAPTURE(r.lo);
        check_edge(p, at(p, r.lo + step), at(p, r.lo - 2 * step));
    }
    if (!r.hi_at_limit) {
        CAPTURE(r.hi);
        check_edge(p, at(p, r.hi - step), at(p, r.hi + 2 * step));
    }
}

dd::TruePlant delay_offset(const ParamsD &p, double t) { return dd::plant_with_delay(p, p.delay_steps + t); }
dd::TruePlant mass(const ParamsD &p, double kg) { return dd::plant_with_mass(p, dd::PlantFamily{}, kg); }
dd::TruePlant gain(const ParamsD &p, double g) { return dd::plant_with_gain(p, g); }

}  // namespace

TEST_CASE("every margin edge of the paper design holds in simulation of the real controller") {
    const dd::Margins &m = paper_margins();
    REQUIRE(m.error == "");
    for (const dd::ModeMargins &mm : m.modes) {
        if (mm.mode == Mode::None) continue;  // nominally unstable: below
        CAPTURE(mode_name(mm.mode));
        const ParamsD p = paper_params(mm.mode);
        // Whole samples: the last stable offset and the next one.
        if (!mm.delay_samples.hi_at_limit)
            check_edge(p, delay_offset(p, mm.delay_samples.hi), delay_offset(p, mm.delay_samples.hi + 1));
        if (!mm.delay_samples.lo_at_limit)
            check_edge(p, delay_offset(p, mm.delay_samples.lo), delay_offset(p, mm.delay_samples.lo - 1));
        check_range(p, mm.delay_fraction, 0.01, delay_offset);
        check_range(p, mm.plant_mass_kg, 0.05, mass);
        check_range(p, mm.input_gain, 0.005, gain);
    }
}

TEST_CASE("the paper design's margins mode by mode, as the analysis finds them") {
    const dd::Margins &m = paper_margins();
    REQUIRE(m.error == "");
    const dd::ModeMargins &proposed = m.modes[0], &dob_hold = m.modes[1], &corrected = m.modes[2],
                          &classic = m.modes[3], &none = m.modes[4];
    // Proposed: nominally rho(A - B K); unstable for h - 1 and h + 1; unstable above ~11.7 kg.
    CHECK(proposed.rho_nominal == doctest::Approx(0.997417).epsilon(1e-6));
    CHECK(proposed.delay_samples.lo == 0);
    CHECK(proposed.delay_samples.hi == 0);
    CHECK(proposed.stable_delay_offsets == std::vector<int>{0});
    CHECK(proposed.plant_mass_kg.hi > 11);
    CHECK(proposed.plant_mass_kg.hi < 12);
    // dob-hold is more fragile in delay and input gain than proposed.
    CHECK(dob_hold.delay_fraction.hi - dob_hold.delay_fraction.lo <
          proposed.delay_fraction.hi - proposed.delay_fraction.lo);
    CHECK(dob_hold.input_gain.hi - dob_hold.input_gain.lo < proposed.input_gain.hi - proposed.input_gain.lo);
    // Corrected and classic tolerate a few whole samples.
    CHECK(corrected.delay_samples.lo <= -2);
    CHECK(corrected.delay_samples.hi >= 2);
    CHECK(classic.delay_samples.lo <= -2);
    CHECK(classic.delay_samples.hi >= 2);
    // None diverges at the nominal point, as MODEL.md says it must.
    CHECK(none.rho_nominal > 1);
    CHECK(none.delay_samples.empty);
    const ParamsD p = paper_params(Mode::None);
    const auto run = envelopes(p, dd::nominal_plant(p), 4000);
    CHECK(run.second > 100 * run.first);
}
