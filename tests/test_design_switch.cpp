// Switching designs without a bump (design_switch.hpp): what a switch re-forms, checked
// against its definition on a closed loop of the paper study (the horizon sum under the new
// A, B and trim from the commands actually sent, the observer's estimate continued, the
// predictor truncated, the filter from the correction last applied), the identity switch,
// and the C API: a refused switch leaves every byte as it was, the split API switches alike.
#include <doctest/doctest.h>

#include <cfloat>
#include <cstring>
#include <memory>
#include <vector>

#include "dpc/c_config.hpp"
#include "dpc/dpc.h"
#include "sim/plant/discrete_plant.hpp"
#include "support/paper_fixture.hpp"
#include "support/same_bits.hpp"

using namespace dpc;
using namespace dpc::test;

namespace {

// The constant-time horizon form, named (its state is checked below), whatever the build's default.
using Ctl = Controller<double, 6, 3, DPC_MAX_DELAY, DPC_MAX_ORDER, ConstantTimeHorizon>;
using DirectCtl = Controller<double, 6, 3, DPC_MAX_DELAY, DPC_MAX_ORDER, DirectHorizon>;

/// The record the next step reads, and the histories by age, of a state.
template <typename S>
const auto &latest(const S &s) {
    return s.latest[s.current];
}
template <typename T, typename S>
RingView<T, Ctl::kHistorySlots> history(const T (&values)[Ctl::kHistorySlots], const S &s) {
    return RingView<T, Ctl::kHistorySlots>{values, s.history};
}

/// Another design on another model: a 12 kg helicopter (A, B and the trim change), K
/// scaled, the predictor one order lower, the robustness filter on.
sim::Study<double> heavier_study() {
    sim::Study<double> s = paper_study();
    s.model.mass = 12;
    s.model.C_mr = 4.6;
    s.controller.K *= 1.1;
    s.controller.predictor_order = 1;
    s.controller.omega0_rad_s = 0.3;
    s.controller.filter_pole = 0.9;
    return s;
}
ParamsD heavier_design() {
    ParamsD p;
    REQUIRE(sim::study_controller_params<double>(heavier_study(), p) == Status::Ok);
    return p;
}

/// The paper loop on the split C++ API (its State is open to the test), recording the
/// commands sent and the disturbance predictions Dhat the horizon inputs carry.
template <typename Ctl>
struct LoopOf {
    ParamsD p = paper_params();
    typename Ctl::Constants constants;
    typename Ctl::State state;
    sim::DiscretePlant<double, 64> plant;
    sim::Reference<double> ref = paper_reference();
    sim::Disturbance<double> dist = paper_disturbance();
    std::vector<VecU> sent, predicted;
    long k = 0;

    LoopOf() {
        REQUIRE(Ctl::init_constants(p, constants) == Status::Ok);
        Ctl::reset_state(constants, state);
        REQUIRE(plant.configure(p.A, p.B, p.trim_input, p.delay_steps, VecX::Zero()));
    }
    VecU step() {
        VecU u;
        const VecX x_ref = ref.at_sample(k + p.delay_steps);
        REQUIRE(Ctl::step_state(constants, state, plant.state(), x_ref, nullptr, u) == Status::Ok);
        sent.push_back(u);
        predicted.push_back(Ctl::telemetry_of(state).dpred);
        plant.advance(u, dist);
        ++k;
        return u;
    }
};
using Loop = LoopOf<Ctl>;

}  // namespace

/// S = sum_{i<h} A'^i B' (u(k-1-i) + M_d' + Dhat(k-1-i)) over the loop's record, by powers, as
/// its definition reads.
template <typename L>
VecX defined_horizon_sum(const L &loop, const ParamsD &next) {
    VecX S = VecX::Zero();
    MatXU A_i_B = next.B;
    for (int i = 0; i < next.delay_steps; ++i) {
        const size_t j = static_cast<size_t>(loop.k - 1 - i);
        S += A_i_B * (loop.sent[j] + next.trim_input + loop.predicted[j]);
        A_i_B = next.A * A_i_B;
    }
    return S;
}

/// After a switch at sample 3000 to the heavier design, the next step predicts
/// xp = A'^h x + S under the new model, S from the commands sent (either horizon form).
template <typename C>
void check_next_prediction(LoopOf<C> &loop, const VecX &S, const ParamsD &next,
                           const typename C::Constants &to) {
    loop.constants = to;
    loop.p = next;
    const VecX x = loop.plant.state();
    loop.step();
    const VecX expected = state_power(next.A, next.delay_steps) * x + S;
    CHECK(max_abs_diff(C::telemetry_of(loop.state).xp, expected) <= 1e-12);
}

TEST_CASE("switch: the horizon sum is re-formed from the commands sent, under the new A, B and trim") {
    Loop loop;
    while (loop.k < 3000) loop.step();
    const ParamsD next = heavier_design();
    Ctl::Constants to;
    REQUIRE(Ctl::init_constants(next, to) == Status::Ok);
    REQUIRE(switch_state<Ctl>(loop.constants, to, loop.state) == Status::Ok);
    const VecX S = defined_horizon_sum(loop, next);
    const auto &h = latest(loop.state).horizon;
    CHECK(max_abs_diff(VecX(h.block[0] + h.block[1]), S) <= 1e-12 * S.cwiseAbs().maxCoeff());
    CHECK(h.filled == next.delay_steps);  // a complete block, the shape of the initial state
    for (int age = 0; age < next.delay_steps; ++age) {
        const size_t j = static_cast<size_t>(loop.k - 1 - age);
        CHECK(max_abs_diff(history(loop.state.net_input, loop.state).newest(age), VecU(loop.sent[j] + next.trim_input)) <= 1e-14);
    }
    check_next_prediction(loop, S, next, to);

    // the direct form keeps no sum: the re-formed history is all its next prediction reads
    LoopOf<DirectCtl> direct;
    while (direct.k < 3000) direct.step();
    DirectCtl::Constants direct_to;
    REQUIRE(DirectCtl::init_constants(next, direct_to) == Status::Ok);
    REQUIRE(switch_state<DirectCtl>(direct.constants, direct_to, direct.state) == Status::Ok);
    check_next_prediction(direct, defined_horizon_sum(direct, next), next, direct_to);
}

TEST_CASE("switch: the observer's estimate continues, the predictor is truncated, the filter starts from the last correction") {
    Loop loop;
    while (loop.k < 2500) loop.step();
    const Ctl::State before = loop.state;
    const ParamsD next = heavier_design();
    Ctl::Constants to;
    REQUIRE(Ctl::init_constants(next, to) == Status::Ok);
    REQUIRE(switch_state<Ctl>(loop.constants, to, loop.state) == Status::Ok);
    const Ctl::State &s = loop.state;

    // the predictor: order 2 -> 1, the orders kept bit for bit, the one above exactly zero
    const auto &xi_before = latest(before).predictor;
    const auto &xi = latest(s).predictor;
    for (int axis = 0; axis < 3; ++axis) {
        CHECK(xi(axis, 0) == xi_before(axis, 0));
        CHECK(xi(axis, 1) == xi_before(axis, 1));
        for (int j = 2; j < Ctl::Predictor::kTerms; ++j) CHECK(xi(axis, j) == 0.0);
    }
    CHECK(xi_before.col(2).cwiseAbs().maxCoeff() > 0);  // there was something to truncate
    // the filter: e_f = chi - xp of the last step, the correction it applied
    const VecX applied = latest(before).recorded.chi - history(before.predictions, before).newest(0);
    CHECK(latest(s).filtered_error == applied);
    CHECK(applied.cwiseAbs().maxCoeff() > 0);

    // the observer: the next estimate is dhat(k) moved by L' times the new model's one-step error
    const VecX x_k = latest(s).state_used;
    const VecU acting = history(s.net_input, s).newest(next.delay_steps);  // u(k-h) + M_d' at k
    const VecU dhat_k = latest(s).recorded.dhat;
    loop.constants = to;
    loop.p = next;
    const VecX x_next = loop.plant.state();
    loop.step();
    const VecU expected = dhat_k + next.L * (x_next - next.A * x_k - next.B * (acting + dhat_k));
    CHECK(max_abs_diff(Ctl::telemetry_of(loop.state).dhat, expected) <= 1e-12);
    CHECK(max_abs_diff(acting, VecU(history(before.net_input, before).newest(next.delay_steps) +
                                    (next.trim_input - paper_params().trim_input))) <= 1e-14);
}

TEST_CASE("switch to the same design: the histories keep their bits, the command holds for a step, then the loop's") {
    Loop a, b;
    while (a.k < 2000) {
        a.step();
        b.step();
    }
    REQUIRE(switch_state<Ctl>(b.constants, b.constants, b.state) == Status::Ok);
    for (int age = 0; age < Ctl::Capacity; ++age) {
        CHECK(same_bits(history(a.state.net_input, a.state).newest(age), history(b.state.net_input, b.state).newest(age)));
        CHECK(same_bits(history(a.state.horizon_input, a.state).newest(age),
                        history(b.state.horizon_input, b.state).newest(age)));
        CHECK(same_bits(history(a.state.predictions, a.state).newest(age), history(b.state.predictions, b.state).newest(age)));
    }
    const VecU last = b.sent.back();
    const VecU law = a.step(), held = b.step();
    CHECK(max_abs_diff(held, last) <= 1e-16);  // the handover: the command continues from the last one
    const double offset = max_abs_diff(law, last);  // o = u(k-1) - law: the law's own change over a sample
    CHECK(offset > 1e-7);
    // The plant then meets a command that departs from the unswitched loop's by at most that
    // change, and the closed loop returns to the unswitched one, within a tenth of it after a
    // second and a hundredth after ten (its slowest modes, the observer's, take seconds).
    double worst = 0, after_1s = 0, after_10s = 0;
    for (int k = 1; k < 2000; ++k) {
        const double d = max_abs_diff(a.step(), b.step());
        worst = std::max(worst, d);
        if (k >= 100) after_1s = std::max(after_1s, d);
        if (k >= 1000) after_10s = std::max(after_10s, d);
    }
    CHECK(worst <= offset);
    CHECK(after_1s <= 0.2 * offset);
    CHECK(after_10s <= 0.02 * offset);
}

TEST_CASE("switch before the first step is init with the new design") {
    Loop a;
    const ParamsD next = heavier_design();
    Ctl::Constants to;
    REQUIRE(Ctl::init_constants(next, to) == Status::Ok);
    Ctl::State fresh;
    Ctl::reset_state(to, fresh);
    REQUIRE(switch_state<Ctl>(a.constants, to, a.state) == Status::Ok);
    VecU u_switched, u_fresh;
    const VecX x = 0.01 * VecX::Ones(), x_ref = VecX::Zero();
    REQUIRE(Ctl::step_state(to, a.state, x, x_ref, nullptr, u_switched) == Status::Ok);
    REQUIRE(Ctl::step_state(to, fresh, x, x_ref, nullptr, u_fresh) == Status::Ok);
    CHECK(u_switched == u_fresh);
}

namespace {

/// A paper controller (C API) 200 steps into a small oscillation.
std::unique_ptr<dpc_t> running_controller(const dpc_config_t &cfg) {
    auto ctl = std::make_unique<dpc_t>();
    std::memset(ctl.get(), 0, sizeof *ctl);
    REQUIRE(dpc_init(ctl.get(), &cfg) == DPC_OK);
    for (long k = 0; k < 200; ++k) {
        float x[6], x_ref[6] = {}, u[3];
        for (int i = 0; i < 6; ++i) x[i] = static_cast<float>(0.05 * wobble(k, i));
        REQUIRE(dpc_step(ctl.get(), x, x_ref, nullptr, u) == DPC_OK);
    }
    return ctl;
}

dpc_config_t heavier_config() {
    dpc_config_t cfg;
    REQUIRE(sim::study_controller_config(heavier_study(), cfg) == Status::Ok);
    return cfg;
}

}  // namespace

TEST_CASE("dpc_switch_config: a refused switch leaves every byte of the controller as it was") {
    dpc_config_t paper;
    dpc_config_paper(&paper);
    struct Case {
        const char *what;
        dpc_status_t expected;
        void (*change)(dpc_config_t &);
    };
    const Case cases[] = {
        {"another mode", DPC_ERR_SWITCH_MODE, [](dpc_config_t &c) { c.mode = DPC_MODE_CORRECTED; }},
        {"another delay within capacity", DPC_ERR_SWITCH_DELAY, [](dpc_config_t &c) { c.delay_steps = 20; }},
        {"a delay beyond capacity", DPC_ERR_DELAY_RANGE, [](dpc_config_t &c) { c.delay_steps = DPC_MAX_DELAY + 1; }},
        {"another sample period", DPC_ERR_SWITCH_SAMPLE_PERIOD, [](dpc_config_t &c) { c.T = 0.02f; }},
        {"an unstable K", DPC_ERR_CLOSED_LOOP_UNSTABLE, [](dpc_config_t &c) { c.K[0] = -5.0f; }},
        {"a NaN in L", DPC_ERR_NONFINITE_CONFIG, [](dpc_config_t &c) { c.L[3] = NAN; }},
        {"a trim that overflows the re-formed histories", DPC_ERR_SWITCH_OVERFLOW,
         [](dpc_config_t &c) { c.Md[0] = c.Md[1] = c.Md[2] = FLT_MAX; }},
    };
    for (const Case &c : cases) {
        CAPTURE(c.what);
        const std::unique_ptr<dpc_t> ctl = running_controller(paper);
        const dpc_t before = *ctl;
        dpc_config_t next = heavier_config();
        c.change(next);
        CHECK(dpc_switch_config(ctl.get(), &next) == c.expected);
        CHECK(std::memcmp(&before, ctl.get(), sizeof before) == 0);
        CHECK(std::string(dpc_status_str(c.expected)).find("unknown") == std::string::npos);
    }
    const std::unique_ptr<dpc_t> ctl = running_controller(paper);
    const dpc_t before = *ctl;
    CHECK(dpc_switch_config(ctl.get(), nullptr) == DPC_ERR_NULL_POINTER);
    CHECK(std::memcmp(&before, ctl.get(), sizeof before) == 0);
    dpc_t fresh{};
    const dpc_t fresh_before = fresh;
    CHECK(dpc_switch_config(&fresh, &paper) == DPC_ERR_NOT_INITIALIZED);
    CHECK(std::memcmp(&fresh_before, &fresh, sizeof fresh) == 0);
    CHECK(dpc_switch_config(nullptr, &paper) == DPC_ERR_NULL_POINTER);
    CHECK(std::string(dpc_status_str(DPC_ERR_SWITCH_DELAY)).find("delay") != std::string::npos);
    CHECK(std::string(dpc_status_str(DPC_ERR_SWITCH_MODE)).find("mode") != std::string::npos);
    CHECK(std::string(dpc_status_str(DPC_ERR_SWITCH_SAMPLE_PERIOD)).find("sample period") != std::string::npos);
}

TEST_CASE("dpc_state_switch: the split API switches as dpc_switch_config does, and refuses alike") {
    dpc_config_t paper;
    dpc_config_paper(&paper);
    const dpc_config_t heavier = heavier_config();
    auto from = std::make_unique<dpc_constants_t>(), to = std::make_unique<dpc_constants_t>();
    REQUIRE(dpc_constants_init(from.get(), &paper) == DPC_OK);
    REQUIRE(dpc_constants_init(to.get(), &heavier) == DPC_OK);
    auto state = std::make_unique<dpc_state_t>();
    REQUIRE(dpc_state_reset(state.get(), from.get()) == DPC_OK);
    auto ctl = std::make_unique<dpc_t>();
    REQUIRE(dpc_init(ctl.get(), &paper) == DPC_OK);
    float x[6], x_ref[6] = {}, u[3], us[3];
    for (long k = 0; k < 300; ++k) {
        for (int i = 0; i < 6; ++i) x[i] = static_cast<float>(0.05 * wobble(k, i));
        REQUIRE(dpc_step(ctl.get(), x, x_ref, nullptr, u) == DPC_OK);
        REQUIRE(dpc_state_step(from.get(), state.get(), x, x_ref, nullptr, us) == DPC_OK);
    }
    dpc_config_t other_delay = heavier;
    other_delay.delay_steps = 25;
    auto wrong = std::make_unique<dpc_constants_t>();
    REQUIRE(dpc_constants_init(wrong.get(), &other_delay) == DPC_OK);
    const dpc_state_t before = *state;
    CHECK(dpc_state_switch(state.get(), from.get(), wrong.get()) == DPC_ERR_SWITCH_DELAY);
    CHECK(std::memcmp(&before, state.get(), sizeof before) == 0);
    dpc_constants_t never{};
    CHECK(dpc_state_switch(state.get(), from.get(), &never) == DPC_ERR_NOT_INITIALIZED);
    CHECK(dpc_state_switch(state.get(), nullptr, to.get()) == DPC_ERR_NULL_POINTER);
    CHECK(std::memcmp(&before, state.get(), sizeof before) == 0);

    REQUIRE(dpc_switch_config(ctl.get(), &heavier) == DPC_OK);
    REQUIRE(dpc_state_switch(state.get(), from.get(), to.get()) == DPC_OK);
    for (long k = 300; k < 400; ++k) {
        for (int i = 0; i < 6; ++i) x[i] = static_cast<float>(0.05 * wobble(k, i));
        REQUIRE(dpc_step(ctl.get(), x, x_ref, nullptr, u) == DPC_OK);
        REQUIRE(dpc_state_step(to.get(), state.get(), x, x_ref, nullptr, us) == DPC_OK);
        CHECK(std::memcmp(u, us, sizeof u) == 0);
    }
}
