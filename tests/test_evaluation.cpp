// One way to judge a run for the study's report, the Monte Carlo campaign and the design
// engine (sim/evaluation.hpp): the same evaluation window, the same degrees, the same
// divergence limit; and one robustness envelope for the campaign's draws and the robust
// search's requirements (sim/robustness_envelope.hpp).
#include <doctest/doctest.h>

#include <cmath>

#include "campaign.hpp"
#include "report.hpp"
#include "requirements.hpp"
#include "sim/evaluation.hpp"
#include "sim/paper_study.hpp"
#include "support/paper_fixture.hpp"
#include "tracking.hpp"

using namespace dpc;
using namespace dpc::sim;

TEST_CASE("the evaluation window is the last 60 % of a run: k >= ceil(0.4 N)") {
    CHECK(evaluation_window_start(10) == 4);
    CHECK(evaluation_window_start(7) == 3);  // 2.8 rounds up
    CHECK(evaluation_window_start(3) == 2);  // 1.2 rounds up
    CHECK(evaluation_window_start(1) == 1);
    CHECK(evaluation_window_start(10000) == 4000);
    CHECK(kDegPerRad == 180 / M_PI);
    CHECK(kRadPerDeg == M_PI / 180);
}

TEST_CASE("the study's report takes its window's RMS over k >= ceil(0.4 N): a closed-form case") {
    SimResult r;
    r.study.steps = 7;
    for (long k = 0; k < 7; ++k) {
        Sample s{};
        s.k = k;
        s.x[1] = 1e-3 * static_cast<double>(k);  // theta error k mrad, the others zero
        r.samples.push_back(s);
    }
    const RunMetrics m = compute_metrics(r);
    CHECK(m.whole.samples == 7);
    CHECK(m.last.samples == 4);  // k = 3 .. 6
    const double expected = std::sqrt((9.0 + 16 + 25 + 36) / 4) * 1e-3 * kDegPerRad;
    CHECK(m.last.rms_deg[1] == doctest::Approx(expected).epsilon(1e-14));
    CHECK(m.last.rms_deg[0] == 0);
    CHECK(m.last.max_deg[1] == doctest::Approx(6e-3 * kDegPerRad).epsilon(1e-14));
    CHECK_FALSE(m.diverged);
}

TEST_CASE("the study, the campaign and the design engine measure the paper run alike") {
    // The paper design, in double, on the discrete model plant: the same closed loop for all
    // three.
    constexpr long kSteps = 3000;
    Study<double> study = paper_study<double>();
    study.steps = kSteps;
    const SimResult run = run_simulation(study, Precision::Double);
    const RunMetrics m = compute_metrics(run);
    REQUIRE_FALSE(m.diverged);
    const long first = evaluation_window_start(kSteps);
    CHECK(m.last.samples == kSteps - first);
    // A window one sample longer or shorter moves the figures far beyond the tolerances below.
    auto roll_rms_from = [&](long from) {
        double sum_sq = 0;
        for (const Sample &s : run.samples)
            if (s.k >= from) sum_sq += std::pow((s.x[0] - s.x_d[0]) * kDegPerRad, 2);
        return std::sqrt(sum_sq / static_cast<double>(kSteps - from));
    };
    CHECK(roll_rms_from(first) == doctest::Approx(m.last.rms_deg[0]).epsilon(1e-14));
    CHECK(std::fabs(roll_rms_from(first - 1) - m.last.rms_deg[0]) > 1e-9 * m.last.rms_deg[0]);
    CHECK(std::fabs(roll_rms_from(first + 1) - m.last.rms_deg[0]) > 1e-9 * m.last.rms_deg[0]);

    const design::Tracking t = design::paper_scenario_tracking(test::paper_params(), false, kSteps);
    REQUIRE_FALSE(t.diverged);

    CampaignSpec spec;
    spec.base = LoadedStudy{study, {}, "", ""};
    spec.precision = Precision::Double;
    spec.noise_angle_rad = spec.noise_rate_rad_s = 0;
    RunDraw nominal;  // every factor 1, no delay error
    nominal.mass_kg = study.plant.heli.mass;
    const RunRecord rec = fly(spec, nominal, Mode::Proposed);
    REQUIRE(rec.bounded);

    for (size_t a = 0; a < 3; ++a) {
        CAPTURE(a);
        CHECK(t.rms_deg[a] == doctest::Approx(m.last.rms_deg[a]).epsilon(1e-12));
        CHECK(rec.last60_rms_deg[a] == doctest::Approx(m.last.rms_deg[a]).epsilon(1e-12));
    }
}

TEST_CASE("diverged and bounded are two tests: an error past 180 deg, an angle at 90 deg") {
    CHECK_FALSE(past_divergence_limit(180));
    CHECK_FALSE(past_divergence_limit(-180));
    CHECK(past_divergence_limit(180.000001));
    CHECK(past_divergence_limit(-181));
    CHECK(past_divergence_limit(std::nan("")));
    CHECK(CampaignSpec{}.bound_rad == doctest::Approx(M_PI / 2).epsilon(1e-15));
    CHECK(kBoundedAngleDeg < kDivergedDeg);
}

TEST_CASE("the campaign draws over the envelope the robust search requires by default") {
    const CampaignSpec campaign;
    const design::Requirements required;
    CHECK(campaign.mass_min_kg == required.mass_lo_kg);
    CHECK(campaign.mass_max_kg == required.mass_hi_kg);
    CHECK(-campaign.delay_error_max == required.delay_lo);
    CHECK(campaign.delay_error_max == required.delay_hi);
    CHECK(required.mass_lo_kg == 8);
    CHECK(required.mass_hi_kg == 15);
    CHECK(required.delay_hi == 2);
}
