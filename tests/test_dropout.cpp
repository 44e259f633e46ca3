// Measurement dropouts (dpc_step_dropout): the bridged state is the one-step model
// prediction from the last state used, with the input that acted then and the held
// disturbance estimate; the observer holds its estimate exactly over a gap and takes the
// gap's model error through L on the first measured sample; the consecutive limit, its
// status and the resumption; and every C API rule dpc_step has.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "dpc/dpc.h"
#include "sim/plant/discrete_plant.hpp"
#include "support/paper_fixture.hpp"

using namespace dpc;
using namespace dpc::test;

namespace {

/// The closed loop of the paper study (double core) up to sample `until`, recording what
/// the bridging needs: the commands issued and the states used.
struct Loop {
    ParamsD p = paper_params();
    ControllerD<> ctl;
    sim::DiscretePlant<double, 64> plant;
    sim::Reference<double> ref = paper_reference();
    sim::Disturbance<double> dist = paper_disturbance();
    std::vector<VecU> issued;  ///< u(j), trim included
    long k = 0;

    Loop() {
        REQUIRE(ctl.init(p) == Status::Ok);
        REQUIRE(plant.configure(p.A, p.B, p.trim_input, p.delay_steps, VecX::Zero()));
    }
    VecX x_ref() const { return ref.at_sample(k + reference_lead(p.mode, p.delay_steps)); }
    /// u(j) + M_d, with u(j) = -M_d before the first sample.
    VecU net_input(long j) const { return j < 0 ? VecU::Zero() : VecU(issued[static_cast<size_t>(j)] + p.trim_input); }
    void finish(const VecU &u) {
        issued.push_back(u);
        plant.advance(u, dist);
        ++k;
    }
    void measured() {
        VecU u;
        REQUIRE(ctl.step(plant.state(), x_ref(), nullptr, u) == Status::Ok);
        finish(u);
    }
};

}  // namespace

TEST_CASE("a dropout step is the step on the model's one-step prediction from the last state used") {
    Loop loop;
    while (loop.k < 2000) loop.measured();
    VecX used = loop.plant.state();  // about to be used by a measured step
    loop.measured();
    for (int gap = 0; gap < 5; ++gap) {
        CAPTURE(gap);
        const long k = loop.k;
        // x^(k) = A x_used(k-1) + B [u(k-1-h) + M_d + dhat(k-1)], written out here
        const VecX bridged =
            loop.p.A * used + loop.p.B * (loop.net_input(k - 1 - loop.p.delay_steps) + loop.ctl.telemetry().dhat);
        ControllerD<> twin = loop.ctl;
        VecU u_twin, u;
        REQUIRE(twin.step(bridged, loop.x_ref(), nullptr, u_twin) == Status::Ok);
        REQUIRE(loop.ctl.step_dropout(loop.x_ref(), nullptr, u) == Status::Ok);
        CHECK(max_abs_diff(u, u_twin) <= 1e-12 * (1 + u_twin.cwiseAbs().maxCoeff()));
        CHECK(max_abs_diff(loop.ctl.telemetry().chi, twin.telemetry().chi) <= 1e-12);
        CHECK(loop.ctl.telemetry().dropouts == static_cast<std::uint32_t>(gap + 1));
        used = bridged;
        loop.finish(u);
    }
}

TEST_CASE("over a gap the observer holds its estimate; the first measurement moves it by L (x - x^)") {
    Loop loop;
    while (loop.k < 3000) loop.measured();
    VecX used = loop.plant.state();
    loop.measured();
    const VecU held = loop.ctl.telemetry().dhat;
    const double tol = 1e-14 * (1 + held.cwiseAbs().maxCoeff());
    auto bridge = [&](const VecX &from) {
        return VecX(loop.p.A * from + loop.p.B * (loop.net_input(loop.k - 1 - loop.p.delay_steps) + held));
    };
    VecU u;
    for (int gap = 0; gap < 40; ++gap) {
        CAPTURE(gap);
        used = bridge(used);
        REQUIRE(loop.ctl.step_dropout(loop.x_ref(), nullptr, u) == Status::Ok);
        CHECK(max_abs_diff(loop.ctl.telemetry().dhat, held) <= tol);
        loop.finish(u);
    }
    const VecX x = loop.plant.state();
    const VecX x_hat = bridge(used);  // the bridge this sample would have had
    REQUIRE(loop.ctl.step(x, loop.x_ref(), nullptr, u) == Status::Ok);
    const VecU jump = loop.ctl.telemetry().dhat - held;
    const VecU expected = loop.p.L * (x - x_hat);
    CHECK(expected.cwiseAbs().maxCoeff() > 1e-6);  // 40 samples of model error moved it
    CHECK(max_abs_diff(jump, expected) <= 1e-9 * expected.cwiseAbs().maxCoeff());
    CHECK(loop.ctl.telemetry().dropouts == 0);
}

TEST_CASE("past max_dropouts, and before any measurement, a dropout is refused and changes nothing") {
    ParamsD p = paper_params();
    p.max_dropouts = 3;
    ControllerD<> ctl;
    REQUIRE(ctl.init(p) == Status::Ok);
    const VecX x_ref = paper_reference().at_sample(30);
    const VecX x = VecX::Constant(0.01);
    VecU u;
    const VecU safe = ctl.safe_command();
    CHECK(ctl.step_dropout(x_ref, nullptr, u) == Status::DropoutLimit);  // nothing to bridge from yet
    CHECK(u == safe);
    CHECK(ctl.telemetry().steps == 0);
    REQUIRE(ctl.step(x, x_ref, nullptr, u) == Status::Ok);
    for (int i = 0; i < 3; ++i) REQUIRE(ctl.step_dropout(x_ref, nullptr, u) == Status::Ok);
    static ControllerD<> before;  // a byte copy: padding included
    std::memcpy(static_cast<void *>(&before), static_cast<const void *>(&ctl), sizeof ctl);
    CHECK(ctl.step_dropout(x_ref, nullptr, u) == Status::DropoutLimit);
    CHECK(u == safe);
    CHECK(std::memcmp(static_cast<const void *>(&before), static_cast<const void *>(&ctl), sizeof ctl) == 0);
    CHECK(ctl.telemetry().dropouts == 3);
    REQUIRE(ctl.step(x, x_ref, nullptr, u) == Status::Ok);  // a measurement resumes normally
    CHECK(ctl.telemetry().dropouts == 0);
    CHECK(ctl.telemetry().steps == 5);
    for (int i = 0; i < 3; ++i) CHECK(ctl.step_dropout(x_ref, nullptr, u) == Status::Ok);  // the count restarted
    ctl.reset();
    CHECK(ctl.step_dropout(x_ref, nullptr, u) == Status::DropoutLimit);  // nothing measured since reset
    p.max_dropouts = 0;
    REQUIRE(ctl.init(p) == Status::Ok);
    REQUIRE(ctl.step(x, x_ref, nullptr, u) == Status::Ok);
    CHECK(ctl.step_dropout(x_ref, nullptr, u) == Status::DropoutLimit);  // 0: never bridge
}

TEST_CASE("dpc_step_dropout follows dpc_step's rules: statuses, the safe command, no byte changed") {
    dpc_config_t cfg;
    dpc_config_paper(&cfg);
    CHECK(cfg.max_dropouts == 50);  // 0.5 s at T = 0.01 s
    auto c = std::make_unique<dpc_t>();
    std::memset(c.get(), 0x5A, sizeof(dpc_t));
    const float ref[6] = {0.05f, 0.02f, 0.17f, 0, 0, 0}, x[6] = {0.01f, -0.02f, 0.03f, 0, 0, 0};
    const float nan_ref[6] = {0.05f, NAN, 0.17f, 0, 0, 0}, inf_ff[3] = {0, INFINITY, 0};
    float u[3] = {7, 7, 7};
    CHECK(dpc_step_dropout(c.get(), ref, nullptr, u) == DPC_ERR_NOT_INITIALIZED);
    CHECK((u[0] == 0 && u[1] == 0 && u[2] == 0));
    CHECK(dpc_step_dropout(nullptr, ref, nullptr, u) == DPC_ERR_NULL_POINTER);
    REQUIRE(dpc_init(c.get(), &cfg) == DPC_OK);
    for (int k = 0; k < 40; ++k) REQUIRE(dpc_step(c.get(), x, ref, nullptr, u) == DPC_OK);
    float safe[3];
    REQUIRE(dpc_safe_command(c.get(), safe) == DPC_OK);
    dpc_t snapshot;
    std::memcpy(&snapshot, c.get(), sizeof snapshot);
    auto unchanged = [&] { return std::memcmp(&snapshot, c.get(), sizeof snapshot) == 0; };
    auto is_safe = [&] { return u[0] == safe[0] && u[1] == safe[1] && u[2] == safe[2]; };
    CHECK(dpc_step_dropout(c.get(), nullptr, nullptr, u) == DPC_ERR_NULL_POINTER);
    CHECK((is_safe() && unchanged()));
    CHECK(dpc_step_dropout(c.get(), ref, nullptr, nullptr) == DPC_ERR_NULL_POINTER);
    CHECK(unchanged());
    CHECK(dpc_step_dropout(c.get(), nan_ref, nullptr, u) == DPC_ERR_NONFINITE_REFERENCE);
    CHECK((is_safe() && unchanged()));
    CHECK(dpc_step_dropout(c.get(), ref, inf_ff, u) == DPC_ERR_NONFINITE_FEEDFORWARD);
    CHECK((is_safe() && unchanged()));
    alignas(16) unsigned char buffer[sizeof(dpc_t) + 16];
    std::memcpy(buffer + 4, c.get(), sizeof(dpc_t));
    CHECK(dpc_step_dropout(reinterpret_cast<dpc_t *>(buffer + 4), ref, nullptr, u) == DPC_ERR_MISALIGNED);
    CHECK((u[0] == 0 && u[1] == 0 && u[2] == 0));
    for (int i = 0; i < 50; ++i) REQUIRE(dpc_step_dropout(c.get(), ref, nullptr, u) == DPC_OK);
    dpc_telemetry_t t;
    REQUIRE(dpc_telemetry(c.get(), &t) == DPC_OK);
    CHECK(t.dropouts == 50);
    std::memcpy(&snapshot, c.get(), sizeof snapshot);
    CHECK(dpc_step_dropout(c.get(), ref, nullptr, u) == DPC_ERR_DROPOUT_LIMIT);
    CHECK((is_safe() && unchanged()));
    const std::string sentence = dpc_status_str(DPC_ERR_DROPOUT_LIMIT);
    CHECK(sentence.find("max_dropouts") != std::string::npos);
    CHECK(sentence.find("without") != std::string::npos);
    CHECK(dpc_step(c.get(), x, ref, nullptr, u) == DPC_OK);
    REQUIRE(dpc_telemetry(c.get(), &t) == DPC_OK);
    CHECK(t.dropouts == 0);
}
