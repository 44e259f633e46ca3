// The study model: the paper study's signal terms reproduce MODEL.md section 5's closed
// forms bit for bit (float and double); each term kind, a table and the derived rates
// against closed forms; the reference-lead rule in its one home; the plant's delay line
// for whole and fractional delays; a changed delay moves controller and plant together.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "cli.hpp"
#include "sim/paper_study.hpp"
#include "sim/plant/discrete_plant.hpp"
#include "sim/plant/rk4_plant.hpp"
#include "sim/study_controller.hpp"
#include "simulation.hpp"
#include "support/paper_fixture.hpp"

using namespace dpc;
using namespace dpc::sim;

namespace {

template <typename S>
bool same_bits(S a, S b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

/// MODEL.md section 5 written out as the paper states it, independently of the terms.
template <typename S>
typename HeliDims<S>::VecX paper_reference_closed_form(long k, S T) {
    const S pi = S(3.14159265358979323846), deg = pi / S(180), f = S(1) / S(20), t = T * S(k);
    const S w1 = pi * f, w2 = S(2) * pi * f;
    typename HeliDims<S>::VecX x;
    x << S(5) * deg * scenario_sin(w1 * t), S(10) * deg * scenario_sin(w2 * t), S(10) * deg,
        S(5) * deg * w1 * scenario_cos(w1 * t), S(10) * deg * w2 * scenario_cos(w2 * t), S(0);
    return x;
}
template <typename S>
S paper_disturbance_closed_form(S k) {
    return S(0.01) * scenario_sin(S(0.001) * S(3.14159265358979323846) * k);
}

template <typename S>
void check_paper_signals_bit_for_bit() {
    const Study<S> s = paper_study<S>();
    const Reference<S> ref(s.reference, s.sample_period_s);
    const Disturbance<S> dist(s.disturbance, s.sample_period_s);
    long mismatches = 0;
    for (long k = 0; k <= 20000; ++k) {
        const auto x = ref.at_sample(k), expected = paper_reference_closed_form<S>(k, s.sample_period_s);
        for (int i = 0; i < 6; ++i) mismatches += !same_bits(x(i), expected(i));
        const S d = paper_disturbance_closed_form<S>(S(k));
        for (int c = 0; c < 3; ++c) mismatches += !same_bits(dist.at_sample(k)(c), d);
        const S t = s.sample_period_s * S(k) + s.sample_period_s * S(0.3);  // between samples
        for (int c = 0; c < 3; ++c)
            mismatches += !same_bits(dist.at_time(t)(c), paper_disturbance_closed_form<S>(t / s.sample_period_s));
    }
    CHECK(mismatches == 0);
}

}  // namespace

TEST_CASE("the paper study's terms reproduce MODEL.md section 5's reference and disturbance bit for bit") {
    SUBCASE("double") { check_paper_signals_bit_for_bit<double>(); }
    SUBCASE("float (the target's portable trigonometry)") { check_paper_signals_bit_for_bit<float>(); }
}

TEST_CASE("each term kind matches its closed form, and the rates are their time derivatives") {
    const double T = 0.01;
    Signal<double> s;
    SignalTerm<double> c, st, ramp, wave, per_sample;
    c.kind = TermKind::Constant;
    c.value = 0.3;
    st.kind = TermKind::Step;
    st.time_s = 0.07;  // 0.01 * 7 rounds above 0.07: the step must still act from k = 7
    st.value = -0.2;
    ramp.kind = TermKind::Ramp;
    ramp.time_s = 0.5;
    ramp.value = 0.4;
    wave.kind = TermKind::Sine;
    wave.value = 0.25;
    wave.frequency = 1.5;
    wave.phase_rad = 0.7;
    per_sample.kind = TermKind::Sine;
    per_sample.value = 0.1;
    per_sample.frequency = 0.002;
    per_sample.per_sample = true;
    for (const auto &t : {c, st, ramp, wave, per_sample}) REQUIRE(s.add(t));
    const double pi = 3.14159265358979323846;
    for (long k = 0; k < 300; ++k) {
        CAPTURE(k);
        const double t = k * T;
        const double expected = 0.3 + (k >= 7 ? -0.2 : 0.0) + (t >= 0.5 ? 0.4 * (t - 0.5) : 0.0) +
                                0.25 * std::sin(2 * pi * 1.5 * t + 0.7) + 0.1 * std::sin(2 * pi * 0.002 * k);
        CHECK(s.at_sample(k, T) == doctest::Approx(expected).epsilon(1e-14));
        const double rate = (t >= 0.5 ? 0.4 : 0.0) + 0.25 * 2 * pi * 1.5 * std::cos(2 * pi * 1.5 * t + 0.7) +
                            0.1 * (2 * pi * 0.002 / T) * std::cos(2 * pi * 0.002 * k);
        CHECK(s.rate_at_sample(k, T) == doctest::Approx(rate).epsilon(1e-13));
    }
    CHECK(s.at_sample(6, T) == doctest::Approx(0.3 + 0.25 * std::sin(2 * pi * 1.5 * 0.06 + 0.7) +
                                               0.1 * std::sin(2 * pi * 0.002 * 6)));
    // a signal is full at kMaxTerms
    Signal<double> full;
    for (int i = 0; i < Signal<double>::kMaxTerms; ++i) CHECK(full.add(c));
    CHECK_FALSE(full.add(c));
}

TEST_CASE("a table holds its rows as samples, its last row after the end, and differences for rates") {
    const double T = 0.01;
    const double data[] = {1.0, 10.0, 2.0, 20.0, 4.0, 40.0};  // two columns, three rows
    Signal<double> a, b;
    a.set_table({data, 3, 2});
    b.set_table({data + 1, 3, 2});
    CHECK(a.at_sample(0, T) == 1.0);
    CHECK(a.at_sample(2, T) == 4.0);
    CHECK(a.at_sample(99, T) == 4.0);
    CHECK(b.at_sample(1, T) == 20.0);
    CHECK(a.at_time(0.0199999, T) == 2.0);  // zero-order hold between samples
    CHECK(a.at_time(0.02 - 1e-13, T) == 4.0);  // within the switch tolerance of sample 2
    CHECK(a.rate_at_sample(1, T) == doctest::Approx((4.0 - 1.0) / (2 * T)));
    CHECK(a.rate_at_sample(0, T) == doctest::Approx((2.0 - 1.0) / T));
    CHECK(a.rate_at_sample(5, T) == 0.0);
}

TEST_CASE("the reference lead has one home: h in every predicting mode, 0 in none, in C++ and in C") {
    const Mode predicting[] = {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic};
    for (Mode m : predicting) {
        CHECK(reference_lead(m, 30) == 30);
        CHECK(reference_lead(m, 1) == 1);
    }
    CHECK(reference_lead(Mode::None, 30) == 0);
    for (int m = 0; m <= 4; ++m) {
        uint16_t lead = 7777;
        REQUIRE(dpc_reference_lead(static_cast<dpc_mode_t>(m), 45, &lead) == DPC_OK);
        CHECK(lead == reference_lead(static_cast<Mode>(m), 45));
    }
    uint16_t untouched = 7;
    CHECK(dpc_reference_lead(static_cast<dpc_mode_t>(5), 30, &untouched) == DPC_ERR_MODE);
    CHECK(untouched == 7);
    CHECK(dpc_reference_lead(DPC_MODE_PROPOSED, 30, nullptr) == DPC_ERR_NULL_POINTER);
    Study<double> s = paper_study<double>();
    CHECK(study_reference_lead(s) == 30);
    s.controller.mode = Mode::None;
    CHECK(study_reference_lead(s) == 0);
}

TEST_CASE("the discrete plant delays by whole samples, and blends the two commands of a fractional delay") {
    using VecU = HeliDims<double>::VecU;
    using VecX = HeliDims<double>::VecX;
    const VecU trim(0, 0, 4.7);
    // x(k+1) = [v(k) + M_d; 0]: the plant shows what reaches it
    HeliDims<double>::MatXX A = HeliDims<double>::MatXX::Zero();
    HeliDims<double>::MatXU B = HeliDims<double>::MatXU::Zero();
    B.topRows<3>().setIdentity();
    auto command = [](long k) { return VecU(double(k), 2.0 * k, -1.0 * k); };
    for (int n : {0, 1, 3, 30}) {
        for (double f : {0.0, 0.25, 0.5}) {
            CAPTURE(n);
            CAPTURE(f);
            DiscretePlant<double, 64> plant;
            REQUIRE(plant.configure(A, B, trim, PlantDelay<double>{n, f}, VecX::Zero()));
            const Disturbance<double> none;
            auto issued = [&](long j) { return j < 0 ? VecU(-trim) : command(j); };
            for (long k = 0; k < 100; ++k) {
                plant.advance(command(k), none);
                const VecU got = plant.state().head<3>() - trim;
                const VecU expected = f == 0 ? issued(k - n) : VecU((1 - f) * issued(k - n) + f * issued(k - n - 1));
                CHECK(dpc::test::max_abs_diff(got, expected) <= 1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
            }
        }
    }
    DiscretePlant<double, 4> small;
    CHECK(small.configure(A, B, trim, PlantDelay<double>{4, 0.0}, VecX::Zero()));
    CHECK_FALSE(small.configure(A, B, trim, PlantDelay<double>{4, 0.5}, VecX::Zero()));  // needs one more slot
    CHECK_FALSE(small.configure(A, B, trim, PlantDelay<double>{5, 0.0}, VecX::Zero()));
}

TEST_CASE("a fractional delay in the continuous plant is exact: 30.5 samples of T equal 61 samples of T/2") {
    using dpc::test::MatXU;
    using dpc::test::MatXX;
    using dpc::test::VecU;
    using dpc::test::VecX;
    MatXX A_c;
    MatXU B_c;
    REQUIRE(continuous_heli_model(paper_heli_params<double>(), A_c, B_c) == Status::Ok);
    const VecU trim = trim_disturbance_input(paper_heli_params<double>());
    ContinuousPlant<double, 64> fractional;
    ContinuousPlant<double, 128> fine;
    REQUIRE(fractional.configure({A_c, B_c}, trim, 0.01, PlantDelay<double>{30, 0.5}, 0.0, VecX::Zero()));
    REQUIRE(fine.configure({A_c, B_c}, trim, 0.005, PlantDelay<double>::whole(61), 0.0, VecX::Zero()));
    const Disturbance<double> none;
    double worst = 0, largest = 0;
    for (long k = 0; k < 400; ++k) {
        const VecU u = -trim + VecU(0.01 * std::sin(0.05 * k), -0.005 * std::cos(0.11 * k), 0.2 * std::cos(0.03 * k));
        fractional.advance(u, none);
        fine.advance(u, none);  // the same command held over both halves of the sample
        fine.advance(u, none);
        worst = std::max(worst, dpc::test::max_abs_diff(fractional.state(), fine.state()));
        largest = std::max(largest, fine.state().cwiseAbs().maxCoeff());
    }
    CHECK(largest > 1e-3);          // the inputs moved the plant
    CHECK(worst <= 1e-9 * largest);  // RK4's error at two step sizes, not half a sample of delay
}

TEST_CASE("--delay moves the controller's h and the plant's delay together") {
    CliOptions o;
    REQUIRE(parse_cli({"--delay", "0.2", "--controller", "classic", "--out", "x"}, o) == "");
    Study<double> s = o.study.study;
    CHECK(s.delay_s == 0.2);
    CHECK(s.plant.delay_s == 0.2);
    ControllerParams<double, 6, 3> p;
    REQUIRE(study_controller_params<double>(s, p) == Status::Ok);
    CHECK(p.delay_steps == 20);
    // classic predicts x(k+h) exactly without disturbance only if the plant's delay is h too
    s.disturbance = DisturbanceSignals<double>{};
    s.steps = 600;
    const SimResult r = run_simulation(s, Precision::Double);
    REQUIRE(r.samples.size() == 600);
    double worst = 0;
    for (size_t k = 0; k + 20 < r.samples.size(); ++k)
        for (size_t i = 0; i < 6; ++i) worst = std::max(worst, std::fabs(r.samples[k].xp[i] - r.samples[k + 20].x[i]));
    CHECK(worst <= 1e-12);
    // a plant-only delay leaves the controller's h alone
    CliOptions q;
    REQUIRE(parse_cli({"--plant-delay", "0.31", "--delay", "0.3", "--out", "x"}, q) == "");
    CHECK(q.study.study.delay_s == 0.3);
    CHECK(q.study.study.plant.delay_s == 0.31);  // plant-only flags apply after the shared ones
}
