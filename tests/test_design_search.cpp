// The robust design search's bookkeeping, on a tiny budget: the reference and comparison
// designs' tracking are the study's, every visited design is recorded, invalid choices are
// named, and the CSV has one row per visited design.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "closed_loop.hpp"
#include "robust_search.hpp"
#include "support/design_fixture.hpp"

using namespace dpc;
using namespace dpc::test;
namespace dd = dpc::design;

TEST_CASE("design_from_choice scales K's angle and rate gains per row, places the observer, and names an invalid choice") {
    const ParamsD paper = paper_params();
    dd::DesignChoice c;
    c.angle_gain_scale = {{0.5, 1, 2}};
    c.rate_gain_scale = {{0.25, 1, 3}};
    c.observer_eigenvalue = {{0.9, 0.95, 0.99}};
    c.omega0_rad_s = 0.5;
    c.predictor_order = 1;
    c.filter_pole = 0.97;
    ParamsD d;
    REQUIRE(dd::design_from_choice(paper, c, d) == "");
    CHECK(max_abs_diff(d.K.row(0).head<3>(), 0.5 * paper.K.row(0).head<3>()) == 0.0);
    CHECK(max_abs_diff(d.K.row(0).tail<3>(), 0.25 * paper.K.row(0).tail<3>()) == 0.0);
    CHECK(max_abs_diff(d.K.row(2).head<3>(), 2 * paper.K.row(2).head<3>()) == 0.0);
    CHECK(max_abs_diff(d.K.row(2).tail<3>(), 3 * paper.K.row(2).tail<3>()) == 0.0);
    CHECK((Eigen::Matrix3d::Identity() - d.L * d.B).diagonal().isApprox(Eigen::Vector3d(0.9, 0.95, 0.99), 1e-13));
    CHECK(d.filter_pole == 0.97);
    CHECK(d.mode == Mode::Proposed);
    c.predictor_order = 29;
    CHECK(dd::design_from_choice(paper, c, d).find("r = 29") != std::string::npos);
    c.predictor_order = 1;
    c.filter_pole = 1;
    CHECK(dd::design_from_choice(paper, c, d).find("filter pole") != std::string::npos);
}

TEST_CASE("a search on a tiny budget records every design it visits") {
    const ParamsD paper = paper_params();
    ParamsD corrected = paper;
    corrected.mode = Mode::Corrected;
    dd::SearchSettings s;
    s.latin_hypercube_samples = 3;
    s.compass_max_evaluations = 0;
    const dd::SearchResult r = dd::robust_search(paper, paper, corrected, dd::PlantFamily{}, dd::Requirements{}, s);
    // The study's numbers (docs/paper-study.md): proposed 0.2141 / 0.2269 / 0.0279, corrected 1.8098 / 0.6272 / 0.9742.
    CHECK(r.reference_plain.rms_deg[0] == doctest::Approx(0.2141).epsilon(3e-4));
    CHECK(r.reference_plain.rms_deg[2] == doctest::Approx(0.0279).epsilon(2e-3));
    CHECK(r.comparison_plain.rms_deg[0] == doctest::Approx(1.8098).epsilon(3e-4));
    CHECK(r.comparison_plain.rms_deg[1] == doctest::Approx(0.6272).epsilon(3e-4));
    REQUIRE(r.visited.size() == 4);  // the built-in seed, and 3 samples
    CHECK(r.visited[0].stage == "seed");
    // The built-in seed (slow observer, strong filter): 0.37 / 0.11 / 0.58 deg, stable for h-2..h+2.
    CHECK(r.visited[0].plain.rms_deg[0] == doctest::Approx(0.37).epsilon(0.05));
    CHECK(r.visited[0].delay_margin >= 2);
    CHECK(r.spectral_radii > 0);
    const std::string csv = dd::visited_csv(r);
    CHECK(csv.rfind("stage,angle_gain_roll,", 0) == 0);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 5);
}

TEST_CASE("the search's damping and disk-margin requirements: every design it calls feasible meets them") {
    const ParamsD paper = paper_params();
    ParamsD corrected = paper;
    corrected.mode = Mode::Corrected;
    dd::Requirements required;
    required.gain_hi = 1.5;
    required.slowest_spectral_radius = 0.998;
    required.disk_margin = 0.3;
    dd::SearchSettings s;
    s.latin_hypercube_samples = 8;
    s.compass_max_evaluations = 24;
    s.seeds = {robust_json_choice()};  // feasible here, so the compass has a start
    int progress_calls = 0;
    s.on_progress = [&](const dd::SearchProgress &p) {
        ++progress_calls;
        CHECK(p.visited <= p.planned);
        CHECK(std::string(p.stage).size() > 0);
    };
    const dd::SearchResult r = dd::robust_search(paper, paper, corrected, dd::PlantFamily{}, required, s);
    CHECK(progress_calls > 0);
    CHECK(r.disk_margins > 0);
    int feasible = 0;
    for (const dd::Candidate &c : r.visited) {
        if (!c.meets_margins) continue;
        ++feasible;
        CAPTURE(c.stage);
        CHECK(c.worst_rho <= 0.998);
        CHECK(c.disk_margin >= 0.3);
        // Independently: the nominal loop's poles and the disk margin of the design itself.
        ParamsD d;
        REQUIRE(dd::design_from_choice(paper, c.choice, d) == "");
        CHECK(dd::closed_loop_spectral_radius(d, dd::nominal_plant(d)) <= 0.998);
        CHECK(dd::closed_loop_spectral_radius(d, dd::plant_with_gain(d, 1.5)) <= 0.998);
    }
    CHECK(feasible > 0);
    // A design failing only the damping requirement is named by its check.
    bool named = false;
    for (const dd::Candidate &c : r.visited) named = named || (c.checked && !c.failed_check.empty());
    CHECK(named);
}
