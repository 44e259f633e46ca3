// The Monte Carlo campaign's draws and runs: a run is a pure function of the seed and its
// index (whatever the threads or the order), the draws cover their stated ranges, the
// plant's trim equals the controller's, and a run's figures are those of the study it flies.
#include <doctest/doctest.h>

#include <cmath>
#include <map>

#include "campaign.hpp"
#include "report.hpp"
#include "sim/paper_study.hpp"

using namespace dpc;
using namespace dpc::sim;

namespace {

CampaignSpec short_spec(long runs, long steps) {
    CampaignSpec spec;
    spec.base = LoadedStudy{paper_study<double>(), {}, "", ""};
    spec.base.study.steps = steps;
    spec.runs = runs;
    spec.seed = 42;
    return spec;
}

bool same(const RunRecord &a, const RunRecord &b) {
    return a.draw.index == b.draw.index && a.mode == b.mode && a.draw.mass_kg == b.draw.mass_kg &&
           a.draw.delay_error == b.draw.delay_error && a.draw.noise_seed == b.draw.noise_seed &&
           a.bounded == b.bounded && a.last60_rms_deg == b.last60_rms_deg;
}

}  // namespace

TEST_CASE("a campaign's records do not depend on the thread count or on which slice runs them") {
    const CampaignSpec spec = short_spec(12, 400);
    const std::vector<RunRecord> one = run_campaign(spec, 0, 12, 1);
    const std::vector<RunRecord> three = run_campaign(spec, 0, 12, 3);
    std::vector<RunRecord> sliced = run_campaign(spec, 7, 12, 2);
    const std::vector<RunRecord> head = run_campaign(spec, 0, 7, 1);
    sliced.insert(sliced.begin(), head.begin(), head.end());
    REQUIRE(one.size() == 12 * spec.modes.size());
    REQUIRE(three.size() == one.size());
    REQUIRE(sliced.size() == one.size());
    for (size_t i = 0; i < one.size(); ++i) {
        CAPTURE(i);
        CHECK(same(one[i], three[i]));
        CHECK(same(one[i], sliced[i]));
    }
    CampaignSpec other = spec;
    other.seed = 43;
    CHECK(draw_run(other, 3).mass_kg != draw_run(spec, 3).mass_kg);
}

TEST_CASE("the draws cover their ranges, uniformly, and leave the trim as the controller's") {
    const CampaignSpec spec = short_spec(4000, 100);
    std::map<int, long> delays;
    double mass_lo = 1e9, mass_hi = 0, mass_sum = 0, factor_lo = 9, factor_hi = 0;
    for (long i = 0; i < spec.runs; ++i) {
        const RunDraw d = draw_run(spec, i);
        ++delays[d.delay_error];
        mass_lo = std::min(mass_lo, d.mass_kg);
        mass_hi = std::max(mass_hi, d.mass_kg);
        mass_sum += d.mass_kg;
        for (double f : {d.Ixx_factor, d.Iyy_factor, d.Izz_factor, d.Ixz_factor, d.S_factor, d.gamma_factor}) {
            factor_lo = std::min(factor_lo, f);
            factor_hi = std::max(factor_hi, f);
        }
    }
    CHECK(mass_lo >= 8.0);
    CHECK(mass_hi < 15.0);
    CHECK(mass_lo < 8.05);
    CHECK(mass_hi > 14.95);
    // the mean of U(8, 15) within 5 standard errors (sd 7/sqrt(12), 4000 draws)
    CHECK(std::fabs(mass_sum / spec.runs - 11.5) < 5 * 2.0207 / std::sqrt(4000.0));
    CHECK(factor_lo >= 0.8);
    CHECK(factor_hi < 1.2);
    REQUIRE(delays.size() == 5);
    for (const auto &[e, n] : delays) {
        CHECK(e >= -2);
        CHECK(e <= 2);
        CHECK(std::fabs(n - 800.0) < 5 * std::sqrt(800.0 * 0.8));  // binomial, 5 standard errors
    }
    const Study<double> s = study_of_run(spec, draw_run(spec, 17));
    CHECK(trim_disturbance_input(s.plant.heli) == trim_disturbance_input(s.model));
    CHECK(s.plant.delay_s == doctest::Approx(s.delay_s + draw_run(spec, 17).delay_error * s.sample_period_s));
    CHECK(s.plant.heli.mass == draw_run(spec, 17).mass_kg);
    CHECK(s.measurement.noise_angle_rad == doctest::Approx(0.1 * M_PI / 180));
}

TEST_CASE("a campaign run's figures are those of dpc_sim on the same study") {
    const CampaignSpec spec = short_spec(1, 3000);
    const RunDraw draw = draw_run(spec, 0);
    const RunRecord rec = fly(spec, draw, Mode::Classic);
    Study<double> s = study_of_run(spec, draw);
    s.controller.mode = Mode::Classic;
    const RunMetrics m = compute_metrics(run_simulation(s, Precision::Float));
    REQUIRE(rec.bounded);
    for (size_t a = 0; a < 3; ++a) CHECK(rec.last60_rms_deg[a] == doctest::Approx(m.last.rms_deg[a]).epsilon(1e-12));
}
