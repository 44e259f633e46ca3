// The closed-loop one-step matrix against the real controller: from a state reached by a
// randomly excited run of dpc::Controller<double> against a mismatched plant (another mass,
// an input-gain error, a whole or fractional delay error), iterating s(k+1) = M s(k) must
// reproduce the simulation's x(k) and u(k) to 1e-10 relative, in every mode, with and
// without the robustness filter. The state is read off the run's own signals (telemetry,
// applied inputs), not computed by the code under test.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "closed_loop.hpp"
#include "dpc/disturbance_predictor.hpp"
#include "support/design_fixture.hpp"

using namespace dpc;
using namespace dpc::test;
using dpc::design::ClosedLoop;
using dpc::design::TruePlant;

namespace {

struct Record {
    VecX x, chi, xp;
    VecU u, dhat, Dhat;
};

struct Case {
    Mode mode;
    double filter_pole;
    double plant_mass_kg, input_gain, delay_steps;
};

TruePlant true_plant(const Case &c) {
    TruePlant p;
    HeliParams<double> heli = paper_heli_params<double>();
    heli.mass = c.plant_mass_kg;
    REQUIRE(design::set_plant_model(heli, 0.01, Discretization::Euler, p) == "");
    p.input_gain.setConstant(c.input_gain);
    p.delay_steps = c.delay_steps;
    return p;
}

/// Worst of |a - b| / max |b| over a window, per signal.
struct Worst {
    double max_ref = 0, max_diff = 0;
    void add(const Eigen::VectorXd &a, const Eigen::VectorXd &b) {
        max_ref = std::max(max_ref, b.cwiseAbs().maxCoeff());
        max_diff = std::max(max_diff, (a - b).cwiseAbs().maxCoeff());
    }
    double relative() const { return max_diff / max_ref; }
};

void check_case(const Case &c) {
    ParamsD p = paper_params(c.mode);
    p.filter_pole = c.filter_pole;
    const TruePlant plant = true_plant(c);
    ClosedLoop loop;
    REQUIRE(design::build_closed_loop(p, plant, loop) == "");
    const design::ClosedLoopLayout &l = loop.layout;
    const int h = p.delay_steps;

    // A run excited by a random start (state and the plant's past inputs) and a random
    // reference until k0; reference 0 from k0 on, as the matrix assumes.
    ControllerD<64, 4> ctl;
    REQUIRE(ctl.init(p) == Status::Ok);
    design::MismatchedPlant sim = plant_from_random_start(plant, p.trim_input, 3);
    const long k0 = 2 * (l.input_count + h) + 7, steps = k0 + 300;
    std::vector<Record> run;
    for (long k = 0; k < steps; ++k) {
        VecX x_ref = VecX::Zero();
        if (k < k0)
            for (int i = 0; i < 6; ++i) x_ref(i) = 0.02 * wobble(k, i + 2);
        Record r;
        r.x = sim.state();
        REQUIRE(ctl.step(r.x, x_ref, nullptr, r.u) == Status::Ok);
        const auto t = ctl.telemetry();
        r.chi = t.chi;
        r.xp = t.xp;
        r.dhat = t.dhat;
        r.Dhat = t.dpred;
        run.push_back(r);
        sim.advance(r.u);
    }
    auto at = [&run](long k) -> const Record & { return run[static_cast<size_t>(k)]; };

    // s(k0) from the run's signals.
    Eigen::VectorXd s = Eigen::VectorXd::Zero(l.size);
    s.segment<6>(l.x) = at(k0).x;
    if (l.observer >= 0) s.segment<3>(l.observer) = p.L * at(k0).x - at(k0).dhat;  // dhat = L x - z
    if (l.predictor >= 0) {
        // xihat(k0): the predictor recursion on the recorded dhat from its initial state 0.
        DisturbancePredictor<double, 3, 4> predictor;
        predictor.configure(p.sample_period_s, h, p.predictor_order, p.omega0_rad_s);
        auto xihat = DisturbancePredictor<double, 3, 4>::initial_state(), next = xihat;
        for (long k = 0; k < k0; ++k) {
            VecU Dhat;
            predictor.update(xihat, at(k).dhat, Dhat, next);
            REQUIRE(max_abs_diff(Dhat, at(k).Dhat) == 0.0);  // the same recursion as the controller's
            xihat = next;
        }
        const int terms = p.predictor_order + 1;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < terms; ++j) s(l.predictor + i * terms + j) = xihat(i, j);
    }
    if (l.filter >= 0) s.segment<3>(l.filter) = p.K * (at(k0 - 1).chi - at(k0 - 1).xp);  // K e_f(k0-1)
    for (int j = 1; j <= l.input_count; ++j) s.segment<3>(l.inputs + 3 * (j - 1)) = at(k0 - j).u + p.trim_input;
    for (int j = 1; j <= l.history_count; ++j) {
        if (l.predicted_disturbances >= 0) s.segment<3>(l.predicted_disturbances + 3 * (j - 1)) = at(k0 - j).Dhat;
        if (l.predictions >= 0) s.segment<3>(l.predictions + 3 * (j - 1)) = p.K * at(k0 - j).xp;
    }

    Worst x_err, u_err;
    for (long k = k0; k < steps; ++k) {
        x_err.add(s.segment<6>(l.x), at(k).x);
        u_err.add(loop.command * s, at(k).u + p.trim_input);
        s = loop.M * s;
    }
    CHECK(x_err.relative() <= 1e-10);
    CHECK(u_err.relative() <= 1e-10);
    CHECK(x_err.max_ref > 1e-6);  // a live run, not a comparison of zeros
}

}  // namespace

TEST_CASE("iterating the closed-loop matrix reproduces the real controller against a mismatched plant") {
    for (Mode m : {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic, Mode::None}) {
        for (double pole : {0.0, 0.9}) {
            for (const Case &mismatch : {Case{m, pole, 10, 1, 30}, Case{m, pole, 12, 1.3, 30}, Case{m, pole, 9, 0.8, 31},
                                         Case{m, pole, 10, 1, 28.63}, Case{m, pole, 14, 1.7, 32.5},
                                         Case{m, pole, 10, 1, 0.4}}) {
                const std::string label = std::string(mode_name(m)) + " p=" + std::to_string(pole) +
                                          " mass=" + std::to_string(mismatch.plant_mass_kg) +
                                          " gain=" + std::to_string(mismatch.input_gain) +
                                          " delay=" + std::to_string(mismatch.delay_steps);
                CAPTURE(label);
                check_case(mismatch);
            }
        }
    }
}
