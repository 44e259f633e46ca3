// "Bumpless", defined and measured. A switch from design X to design Y before sample k_s,
// in the middle of the paper scenario (float C API, the paper's discrete plant), is compared
// with the two ways of not switching bumplessly:
//   switched  dpc_switch_config(Y) at k_s (the physical histories kept, the rest re-formed),
//   (a)       dpc_init(Y) at k_s (a fresh controller: histories and estimates from zero),
//   (b)       Y from sample 0 (no switch at all),
// by the command's jump, max over the second after the switch of |u(k) - u(k-1)|_inf (a
// fresh init's bump comes partly at k_s + h, when its first prediction error is known), the
// jump at k_s itself, and the peak angle tracking error over that second. Bumpless means:
// the switch adds no transient of its own, so its jumps (at k_s, and the largest over the
// second) are at least 5 times closer to (b)'s (the command's own variation) than (a)'s
// are, and its tracking is never worse than (a)'s. The peak error over the first second is
// mostly the plant's state at the switch, which no controller changes within the 0.3 s
// delay; it is reported, and bounded by (a)'s. Two instants: 45 s, where the disturbance is
// at its crest (a fresh estimate of 0 is wrong by its full amplitude), and 50 s, a zero
// crossing (0 is right by luck, so (a)'s jump at k_s is small, and X's estimate lags most).
#include <doctest/doctest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "design_schedule.hpp"
#include "dpc/dpc.h"
#include "sim/plant/discrete_plant.hpp"
#include "sim/units.hpp"
#include "support/paper_fixture.hpp"
#include "support/shipped_files.hpp"

using namespace dpc;
using namespace dpc::test;

namespace {

constexpr long kAfter = 100;        ///< [samples] the second after the switch

dpc_config_t design_config(const std::string &file) {
    sim::Study<double> design;
    REQUIRE(sim::read_scheduled_design(design_file(file), design) == "");
    dpc_config_t cfg;
    REQUIRE(sim::study_controller_config(design, cfg) == Status::Ok);
    return cfg;
}

enum class Start { Switched, FreshInit, NewAllAlong };

struct Figures {
    double jump = 0;        ///< |u(k_s) - u(k_s - 1)|_inf [input units]
    double max_step = 0;    ///< max |u(k) - u(k-1)|_inf over the second after the switch
    double peak_deg = 0;    ///< max angle error over [k_s, k_s + 1 s) [deg]
    std::vector<VecU> u;    ///< u(k_s) .. u(k_s + 1 s - 1)
};

Figures run(const dpc_config_t &x_design, const dpc_config_t &y_design, Start start, long kSwitch) {
    const ParamsD p = paper_params();  // the plant: the paper's helicopter, as both designs model it
    sim::DiscretePlant<double, 64> plant;
    REQUIRE(plant.configure(p.A, p.B, p.trim_input, p.delay_steps, VecX::Zero()));
    const sim::Reference<double> ref = paper_reference();
    const sim::Disturbance<double> dist = paper_disturbance();
    auto ctl = std::make_unique<dpc_t>();
    REQUIRE(dpc_init(ctl.get(), start == Start::NewAllAlong ? &y_design : &x_design) == DPC_OK);
    Figures f;
    VecU previous = VecU::Zero();
    for (long k = 0; k < kSwitch + kAfter; ++k) {
        if (k == kSwitch && start == Start::Switched) REQUIRE(dpc_switch_config(ctl.get(), &y_design) == DPC_OK);
        if (k == kSwitch && start == Start::FreshInit) REQUIRE(dpc_init(ctl.get(), &y_design) == DPC_OK);
        float x[6], x_ref[6], u[3];
        const VecX state = plant.state(), target = ref.at_sample(k + p.delay_steps);
        for (int i = 0; i < 6; ++i) {
            x[i] = static_cast<float>(state(i));
            x_ref[i] = static_cast<float>(target(i));
        }
        REQUIRE(dpc_step(ctl.get(), x, x_ref, nullptr, u) == DPC_OK);
        const VecU command(u[0], u[1], u[2]);
        if (k == kSwitch) f.jump = (command - previous).cwiseAbs().maxCoeff();
        const VecX error = state - ref.at_sample(k);
        const double e_deg = error.head<3>().cwiseAbs().maxCoeff() * sim::kDegPerRad;
        if (k >= kSwitch && k < kSwitch + kAfter) {
            f.u.push_back(command);
            f.max_step = std::max(f.max_step, (command - previous).cwiseAbs().maxCoeff());
            f.peak_deg = std::max(f.peak_deg, e_deg);
        }
        previous = command;
        plant.advance(command, dist);
    }
    return f;
}

double command_distance(const Figures &a, const Figures &b) {
    double d = 0;
    for (size_t i = 0; i < a.u.size(); ++i) d = std::max(d, (a.u[i] - b.u[i]).cwiseAbs().maxCoeff());
    return d;
}

/// The figures of one switch, printed as a row of the table in docs/switching.md.
void check_bumpless(const char *label, const dpc_config_t &from, const dpc_config_t &to, long k_s) {
    const Figures sw = run(from, to, Start::Switched, k_s), fresh = run(from, to, Start::FreshInit, k_s),
                  along = run(from, to, Start::NewAllAlong, k_s);
    std::printf("| %s at %ld s | %.2g / %.2g / %.2g | %.2g / %.2g / %.2g | %.3g / %.3g / %.3g | %.2g / %.2g |\n", label,
                k_s / 100, sw.jump, fresh.jump, along.jump, sw.max_step, fresh.max_step, along.max_step, sw.peak_deg,
                fresh.peak_deg, along.peak_deg, command_distance(sw, along), command_distance(fresh, along));
    const std::string switch_label = label;
    CAPTURE(switch_label);
    CAPTURE(k_s);
    CHECK(sw.max_step <= fresh.max_step);
    CHECK(sw.peak_deg <= fresh.peak_deg);
    CHECK(std::fabs(sw.max_step - along.max_step) <= 0.2 * std::fabs(fresh.max_step - along.max_step));
    CHECK(std::fabs(sw.jump - along.jump) <= 0.2 * std::fabs(fresh.jump - along.jump));
}

}  // namespace

TEST_CASE("bumpless: paper -> robust and back mid-scenario, the switch adds no transient that a fresh init would") {
    const dpc_config_t paper = design_config("paper.json"), robust = design_config("robust.json");
    std::printf("| switch | jump at k_s: switched / (a) / (b) | max jump over 1 s | peak error over 1 s [deg] | "
                "max abs(u - u_b) over 1 s: switched / (a) |\n|---|---|---|---|---|\n");
    check_bumpless("paper -> robust", paper, robust, 4500);
    check_bumpless("robust -> paper", robust, paper, 4500);
    check_bumpless("paper -> robust", paper, robust, 5000);
    check_bumpless("robust -> paper", robust, paper, 5000);
}
