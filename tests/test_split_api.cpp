// The split C API (dpc_constants_t read-only after init, dpc_state_t advanced by a step)
// runs the same controller as dpc_t: bit-identical commands and telemetry, shared
// constants, the same argument checks, and a constants object that no step writes.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "dpc/dpc.h"
#include "support/paper_fixture.hpp"

namespace {

void inputs(long k, float x[6], float x_ref[6]) {
    for (int i = 0; i < 6; ++i) {
        x[i] = static_cast<float>(0.1 * dpc::test::wobble(k, i));
        x_ref[i] = static_cast<float>(0.05 * dpc::test::wobble(k + 1000, i));
    }
}

}  // namespace

TEST_CASE("split API: the same commands and telemetry as dpc_t, bit for bit, with shared constants") {
    dpc_config_t cfg;
    dpc_config_paper(&cfg);
    auto ctl = std::make_unique<dpc_t>();
    auto constants = std::make_unique<dpc_constants_t>();
    auto a = std::make_unique<dpc_state_t>(), b = std::make_unique<dpc_state_t>();
    REQUIRE(dpc_init(ctl.get(), &cfg) == DPC_OK);
    REQUIRE(dpc_constants_init(constants.get(), &cfg) == DPC_OK);
    REQUIRE(dpc_state_reset(a.get(), constants.get()) == DPC_OK);
    REQUIRE(dpc_state_reset(b.get(), constants.get()) == DPC_OK);
    auto frozen = std::make_unique<dpc_constants_t>(*constants);
    for (long k = 0; k < 4 * cfg.delay_steps + 3; ++k) {
        float x[6], x_ref[6], u[3], ua[3], ub[3];
        inputs(k, x, x_ref);
        REQUIRE(dpc_step(ctl.get(), x, x_ref, nullptr, u) == DPC_OK);
        REQUIRE(dpc_state_step(constants.get(), a.get(), x, x_ref, nullptr, ua) == DPC_OK);
        REQUIRE(dpc_state_step(constants.get(), b.get(), x, x_ref, nullptr, ub) == DPC_OK);
        CHECK(std::memcmp(u, ua, sizeof u) == 0);
        CHECK(std::memcmp(u, ub, sizeof u) == 0);
    }
    dpc_telemetry_t t, ta;
    REQUIRE(dpc_telemetry(ctl.get(), &t) == DPC_OK);
    REQUIRE(dpc_state_telemetry(a.get(), &ta) == DPC_OK);
    CHECK(std::memcmp(&t, &ta, sizeof t) == 0);
    CHECK(std::memcmp(frozen.get(), constants.get(), sizeof(dpc_constants_t)) == 0);  // never written by a step
    MESSAGE("DPC_MAX_DELAY " << DPC_MAX_DELAY << ": sizeof dpc_t " << sizeof(dpc_t) << ", dpc_constants_t "
                             << sizeof(dpc_constants_t) << ", dpc_state_t " << sizeof(dpc_state_t));
}

TEST_CASE("split API: argument checks name the culprit and write nothing") {
    dpc_config_t cfg;
    dpc_config_paper(&cfg);
    auto constants = std::make_unique<dpc_constants_t>();
    auto state = std::make_unique<dpc_state_t>();
    std::memset(constants.get(), 0, sizeof(dpc_constants_t));
    std::memset(state.get(), 0, sizeof(dpc_state_t));
    float x[6] = {}, u[3] = {1, 1, 1};
    CHECK(dpc_constants_init(nullptr, &cfg) == DPC_ERR_NULL_POINTER);
    CHECK(dpc_constants_init(constants.get(), nullptr) == DPC_ERR_NULL_POINTER);
    CHECK(dpc_state_reset(state.get(), constants.get()) == DPC_ERR_NOT_INITIALIZED);
    cfg.T = -1;
    CHECK(dpc_constants_init(constants.get(), &cfg) == DPC_ERR_SAMPLE_PERIOD);
    const dpc_constants_t zero = *constants;
    CHECK(std::memcmp(&zero, constants.get(), sizeof zero) == 0);
    dpc_config_paper(&cfg);
    REQUIRE(dpc_constants_init(constants.get(), &cfg) == DPC_OK);
    CHECK(dpc_state_step(constants.get(), state.get(), x, x, nullptr, u) == DPC_ERR_NOT_INITIALIZED);  // never reset
    CHECK((u[0] == 0 && u[1] == 0 && u[2] == 0));
    CHECK(dpc_state_step(constants.get(), nullptr, x, x, nullptr, u) == DPC_ERR_NULL_POINTER);
    CHECK(dpc_state_reset(nullptr, constants.get()) == DPC_ERR_NULL_POINTER);
    REQUIRE(dpc_state_reset(state.get(), constants.get()) == DPC_OK);
    CHECK(dpc_state_step(constants.get(), state.get(), nullptr, x, nullptr, u) == DPC_ERR_NULL_POINTER);
    CHECK(u[2] == doctest::Approx(-cfg.Md[2]));  // the safe command: trim hold
    x[0] = NAN;
    CHECK(dpc_state_step(constants.get(), state.get(), x, x, nullptr, u) == DPC_ERR_NONFINITE_STATE);
    auto *misaligned = reinterpret_cast<dpc_state_t *>(reinterpret_cast<unsigned char *>(state.get()) + 4);
    CHECK(dpc_state_step(constants.get(), misaligned, x, x, nullptr, u) == DPC_ERR_MISALIGNED);
}
