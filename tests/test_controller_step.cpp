// Every quantity of a controller step equals a direct recomputation from MODEL.md section
// 3-4 out of the recorded history: xp(k) by a brute-force h-step rollout of the model,
// chi(k) from the stored xp(k-h), u(k) from the saturated law, in every mode, with the
// input limits binding and with the ring buffers wrapping (capacity == h).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "sim/plant/discrete_plant.hpp"
#include "dpc/feedforward.hpp"
#include "support/paper_fixture.hpp"

using namespace dpc;
using namespace dpc::test;

namespace {

struct Record {
    VecX x, x_ref, xp, chi;
    VecU u, dhat, Dhat;
};

/// Closed loop on the discrete plant; returns the per-step record.
template <typename Ctl>
std::vector<Record> run_loop(Ctl &ctl, const ParamsD &p, long steps) {
    sim::DiscretePlant<double, 64> plant;
    plant.configure(p.A, p.B, p.trim_input, p.delay_steps, VecX::Zero());
    const sim::Reference<double> ref = test::paper_reference();
    const sim::Disturbance<double> dist = test::paper_disturbance();
    const long lead = reference_lead(p.mode, p.delay_steps);
    std::vector<Record> out;
    for (long k = 0; k < steps; ++k) {
        Record r;
        r.x = plant.state();
        r.x_ref = ref.at_sample(k + lead);
        REQUIRE(ctl.step(r.x, r.x_ref, nullptr, r.u) == Status::Ok);
        r.xp = ctl.telemetry().xp;
        r.chi = ctl.telemetry().chi;
        r.dhat = ctl.telemetry().dhat;
        r.Dhat = ctl.telemetry().dpred;
        CHECK(ctl.telemetry().u == r.u);
        out.push_back(r);
        plant.advance(r.u, dist);
    }
    return out;
}

/// MODEL.md 3c by rollout: start at x(k) and apply u(j) + M_d + Dhat(j), j = k-h .. k-1,
/// through the model (u(j) + M_d = 0 and Dhat(j) = 0 before the first sample). dob-hold
/// holds its current estimate instead of the stored Dhat(j).
VecX rollout(const ParamsD &p, const std::vector<Record> &rec, long k, const VecU *held_estimate) {
    VecX z = rec[static_cast<size_t>(k)].x;
    for (long j = k - p.delay_steps; j < k; ++j) {
        const bool before_start = j < 0;
        const Record &r = rec[static_cast<size_t>(before_start ? 0 : j)];
        const VecU net_input = before_start ? VecU::Zero() : VecU(r.u + p.trim_input);
        const VecU disturbance = held_estimate != nullptr ? *held_estimate : before_start ? VecU::Zero() : r.Dhat;
        z = p.A * z + p.B * (net_input + disturbance);
    }
    return z;
}

template <int Capacity>
void check_mode_against_recomputation(Mode mode, bool saturate) {
    ParamsD p = paper_params(mode);
    if (saturate) {  // tight enough to bind often during the run
        p.u_min = VecU(-0.003, -0.002, -4.8);
        p.u_max = VecU(0.003, 0.004, -4.74);
    }
    ControllerD<Capacity> ctl;
    REQUIRE(ctl.init(p) == Status::Ok);
    const long steps = 400;
    const std::vector<Record> rec = run_loop(ctl, p, steps);
    const int h = p.delay_steps;
    int saturated_samples = 0;
    double worst_xp = 0, worst_chi = 0, worst_u = 0;
    for (long k = 0; k < steps; ++k) {
        const Record &r = rec[static_cast<size_t>(k)];
        // Dhat as the mode defines it.
        if (mode == Mode::DobHold) CHECK(r.Dhat == r.dhat);
        if (mode == Mode::Classic || mode == Mode::Corrected || mode == Mode::None) CHECK(r.Dhat.isZero(0));
        // xp(k); mode None predicts nothing and reports 0
        const VecX xp = mode == Mode::None ? VecX::Zero() : rollout(p, rec, k, mode == Mode::DobHold ? &r.dhat : nullptr);
        worst_xp = std::max(worst_xp, max_abs_diff(r.xp, xp) / (1 + xp.cwiseAbs().maxCoeff()));
        // chi(k)
        VecX chi = r.xp;
        if (mode == Mode::None) chi = r.x;
        if ((mode == Mode::Proposed || mode == Mode::Corrected) && k >= h)
            chi = r.xp + (r.x - rec[static_cast<size_t>(k - h)].xp);
        worst_chi = std::max(worst_chi, max_abs_diff(r.chi, chi));
        // u(k)
        const VecU unclamped = -(p.K * (chi - r.x_ref)) - r.Dhat - p.trim_input;
        const VecU u = unclamped.cwiseMax(p.u_min).cwiseMin(p.u_max);
        if (u != unclamped) ++saturated_samples;
        worst_u = std::max(worst_u, max_abs_diff(r.u, u));
    }
    CHECK(worst_xp <= 1e-13);
    CHECK(worst_chi <= 1e-13);
    CHECK(worst_u <= 1e-13);
    if (saturate) CHECK(saturated_samples > 20);
}

}  // namespace

TEST_CASE("each mode's step equals the direct recomputation from MODEL.md, unsaturated") {
    for (Mode m : {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic, Mode::None}) {
        const std::string mode = mode_name(m);
        CAPTURE(mode);
        check_mode_against_recomputation<64>(m, false);
    }
}

TEST_CASE("each mode's step equals the direct recomputation with saturation binding and rings at capacity h") {
    for (Mode m : {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic, Mode::None}) {
        const std::string mode = mode_name(m);
        CAPTURE(mode);
        check_mode_against_recomputation<30>(m, true);  // capacity == h: every push wraps
    }
}

TEST_CASE("without disturbance, classic predicts x(k+h) exactly") {
    ParamsD p = paper_params(Mode::Classic);
    ControllerD<> ctl;
    REQUIRE(ctl.init(p) == Status::Ok);
    sim::DiscretePlant<double, 64> plant;
    VecX x0;
    x0 << 0.02, -0.01, 0.05, 0.1, -0.05, 0.02;
    plant.configure(p.A, p.B, p.trim_input, p.delay_steps, x0);
    const sim::Reference<double> ref = test::paper_reference();
    const sim::Disturbance<double> no_disturbance;  // d = 0
    std::vector<VecX> x, xp;
    for (long k = 0; k < 600; ++k) {
        x.push_back(plant.state());
        VecU u;
        REQUIRE(ctl.step(plant.state(), ref.at_sample(k + reference_lead(p.mode, p.delay_steps)), nullptr, u) == Status::Ok);
        xp.push_back(ctl.telemetry().xp);
        plant.advance(u, no_disturbance);
    }
    double worst = 0;
    for (size_t k = 0; k + 30 < x.size(); ++k) worst = std::max(worst, max_abs_diff(xp[k], x[k + 30]));
    CHECK(worst <= 1e-14);
}

TEST_CASE("the proposed controller drives the tracking error to zero under a constant disturbance") {
    // The paper's claim for constant d (end of Sec. III). Classic, with no estimate of d,
    // keeps a steady-state error: the fixture discriminates.
    VecX x_ref;
    x_ref << 0.05, -0.03, 0.1, 0, 0, 0;  // a constant attitude, at rest
    const VecU d(0.01, -0.02, 0.015);
    for (Mode m : {Mode::Proposed, Mode::Classic}) {
        ParamsD p = paper_params(m);
        ControllerD<> ctl;
        REQUIRE(ctl.init(p) == Status::Ok);
        sim::DiscretePlant<double, 64> plant;
        plant.configure(p.A, p.B, p.trim_input, p.delay_steps, VecX::Zero());
        struct Constant {
            VecU d;
            VecU at_sample(long) const { return d; }
        } constant{d};
        for (long k = 0; k < 20000; ++k) {
            VecU u;
            REQUIRE(ctl.step(plant.state(), x_ref, nullptr, u) == Status::Ok);
            plant.advance(u, constant);
        }
        const double error = max_abs_diff(plant.state(), x_ref);
        if (m == Mode::Proposed) {
            CHECK(error <= 1e-9);
            CHECK(max_abs_diff(ctl.telemetry().dhat, d) <= 1e-10);
            CHECK(max_abs_diff(ctl.telemetry().dpred, d) <= 1e-10);
        } else {
            CHECK(error > 1e-3);
        }
    }
}

TEST_CASE("with the 0.3 s delay and no prediction the loop diverges, and classic prediction fixes it") {
    for (Mode m : {Mode::None, Mode::Classic}) {
        ParamsD p = paper_params(m);
        ControllerD<> ctl;
        REQUIRE(ctl.init(p) == Status::Ok);
        const std::vector<Record> rec = run_loop(ctl, p, 3000);
        double late_peak = 0;
        for (size_t k = 2000; k < rec.size(); ++k) late_peak = std::max(late_peak, rec[k].x.cwiseAbs().maxCoeff());
        if (m == Mode::None)
            CHECK(late_peak > 1e6);
        else
            CHECK(late_peak < 1.0);
    }
}

TEST_CASE("the first h steps use the uncorrected prediction: chi = xp for k < h") {
    ParamsD p = paper_params(Mode::Proposed);
    ControllerD<> ctl;
    REQUIRE(ctl.init(p) == Status::Ok);
    const std::vector<Record> rec = run_loop(ctl, p, 31);
    for (size_t k = 0; k < 30; ++k) CHECK(rec[k].chi == rec[k].xp);
    CHECK(rec[30].chi != rec[30].xp);
}

TEST_CASE("reset returns the controller to sample 0: the same run repeats bit for bit") {
    ParamsD p = paper_params(Mode::Proposed);
    ControllerD<> ctl;
    REQUIRE(ctl.init(p) == Status::Ok);
    const std::vector<Record> first = run_loop(ctl, p, 200);
    ctl.reset();
    CHECK(ctl.telemetry().steps == 0);
    const std::vector<Record> second = run_loop(ctl, p, 200);
    for (size_t k = 0; k < first.size(); ++k) REQUIRE(first[k].u == second[k].u);
}

TEST_CASE("with feedforward of a model-consistent reference, classic tracks it exactly once transients decay") {
    // x_d(k+1) = A x_d(k) + B u_d(k): then u_ff(k+h) = B^+ (x_d(k+h+1) - A x_d(k+h)) = u_d(k+h),
    // and with d = 0 the error obeys e(k+1) = (A - B K) e(k) -> 0. Without feedforward it
    // does not: the fixture needs the right sample of the feedforward (k + h, not k).
    const ParamsD p = paper_params(Mode::Classic);
    ReferenceFeedforward<double, 6, 3> ff;
    REQUIRE(ff.configure(p.A, p.B));
    CHECK(max_abs_diff(Eigen::Matrix3d::Identity(), Eigen::Matrix3d(ff.B_pinv() * p.B)) <= 1e-12);
    std::vector<VecX> xd{VecX::Zero()};
    for (long k = 0; k < 20000; ++k) {
        const VecU u_d(0.002 * std::sin(0.01 * k), 0.001 * std::cos(0.013 * k), 0.05 * std::sin(0.007 * k));
        xd.push_back(p.A * xd.back() + p.B * u_d);
    }
    for (bool feedforward : {true, false}) {
        ControllerD<> ctl;
        REQUIRE(ctl.init(p) == Status::Ok);
        sim::DiscretePlant<double, 64> plant;
        plant.configure(p.A, p.B, p.trim_input, p.delay_steps, VecX::Zero());
        const sim::Disturbance<double> none;  // d = 0
        double late_error = 0;
        for (long k = 0; k + p.delay_steps + 1 < static_cast<long>(xd.size()); ++k) {
            const VecX &x_ref = xd[static_cast<size_t>(k + p.delay_steps)];
            const VecU u_ff = ff.input(xd[static_cast<size_t>(k + p.delay_steps + 1)], x_ref);
            VecU u;
            REQUIRE(ctl.step(plant.state(), x_ref, feedforward ? &u_ff : nullptr, u) == Status::Ok);
            if (k > 15000) late_error = std::max(late_error, max_abs_diff(plant.state(), xd[static_cast<size_t>(k)]));
            plant.advance(u, none);
        }
        if (feedforward)
            CHECK(late_error <= 1e-9);
        else
            CHECK(late_error > 1e-3);
    }
}

TEST_CASE("feedforward is added to the law before saturation") {
    ParamsD p = paper_params(Mode::Classic);
    p.u_max = VecU(0.01, 0.01, 1e9);
    ControllerD<> a, b;
    REQUIRE(a.init(p) == Status::Ok);
    REQUIRE(b.init(p) == Status::Ok);
    const VecX x = VecX::Zero(), ref = VecX::Zero();
    const VecU ff(0.002, 0.5, -0.25);
    VecU ua, ub;
    REQUIRE(a.step(x, ref, nullptr, ua) == Status::Ok);
    REQUIRE(b.step(x, ref, &ff, ub) == Status::Ok);
    CHECK(ub(0) == doctest::Approx(ua(0) + ff(0)).epsilon(1e-15));
    CHECK(ub(1) == 0.01);  // clamped
    CHECK(ub(2) == doctest::Approx(ua(2) + ff(2)).epsilon(1e-15));
}
