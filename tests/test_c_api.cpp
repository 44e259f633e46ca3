// Every error path of the C API: a specific status, a documented safe output, no state
// change, and no access outside the caller's buffers (run under ASan/UBSan in CI).
#include <doctest/doctest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "c_api_from_c.h"
#include "dpc/discretize.hpp"
#include "dpc/dpc.h"
#include "dpc/heli_model.hpp"

namespace {

dpc_config_t paper() {
    dpc_config_t c;
    dpc_config_paper(&c);
    return c;
}

/// A controller in static-like heap storage, filled with a pattern before init.
std::unique_ptr<dpc_t> fresh_storage(unsigned char pattern) {
    auto s = std::make_unique<dpc_t>();
    std::memset(s.get(), pattern, sizeof(dpc_t));
    return s;
}

bool same_bytes(const dpc_t &a, const dpc_t &b) { return std::memcmp(&a, &b, sizeof(dpc_t)) == 0; }

const float kX[6] = {0.01f, -0.02f, 0.03f, 0.001f, -0.002f, 0.003f};
const float kRef[6] = {0.05f, 0.02f, 0.17f, 0, 0, 0};

/// A running controller after a few accepted steps.
std::unique_ptr<dpc_t> running(const dpc_config_t &cfg = paper()) {
    auto c = fresh_storage(0);
    REQUIRE(dpc_init(c.get(), &cfg) == DPC_OK);
    float u[3];
    for (int k = 0; k < 40; ++k) REQUIRE(dpc_step(c.get(), kX, kRef, nullptr, u) == DPC_OK);
    return c;
}

/// A = diag(a I, 0.5 I), B = [b I; 0], K = [k I, 0], L = [l I, 0] at the full capacity:
/// decoupled axes whose powers, gains and products are easy to drive to float's limits.
void diagonal_model(dpc_config_t &c, float a, float b, float k, float l) {
    std::memset(c.A, 0, sizeof c.A);
    std::memset(c.B, 0, sizeof c.B);
    std::memset(c.K, 0, sizeof c.K);
    std::memset(c.L, 0, sizeof c.L);
    for (int i = 0; i < 3; ++i) {
        c.A[i * 6 + i] = a;
        c.A[(i + 3) * 6 + i + 3] = 0.5f;
        c.B[i * 3 + i] = b;
        c.K[i * 6 + i] = k;
        c.L[i * 6 + i] = l;
    }
    c.delay_steps = DPC_MAX_DELAY;
}

dpc_status_t init_with(void (*edit)(dpc_config_t &)) {
    dpc_config_t c = paper();
    edit(c);
    auto storage = fresh_storage(0);
    return dpc_init(storage.get(), &c);
}

}  // namespace

TEST_CASE("every status has its own sentence and unknown codes are named as such") {
    std::set<std::string> sentences;
    for (int code = DPC_OK; code >= DPC_STATUS_MIN; --code) {
        const char *s = status_str_from_int(code);
        REQUIRE(s != nullptr);
        CHECK(std::string(s) != "unknown status code");
        sentences.insert(s);
    }
    CHECK(sentences.size() == static_cast<size_t>(DPC_OK - DPC_STATUS_MIN + 1));
    CHECK(std::string(status_str_from_int(DPC_STATUS_MIN - 1)) == "unknown status code");
    CHECK(std::string(status_str_from_int(5)) == "unknown status code");
    CHECK(std::string(status_str_from_int(-100000)) == "unknown status code");
    CHECK(std::string(dpc_mode_str(DPC_MODE_DOB_HOLD)) == "dob-hold");
    CHECK(std::string(mode_str_from_int(9)) == "unknown");
    CHECK(std::string(mode_str_from_int(-1)) == "unknown");
}

TEST_CASE("dpc_config_paper is MODEL.md section 5") {
    const dpc_config_t c = paper();
    CHECK(c.T == 0.01f);
    CHECK(c.delay_steps == 30);
    CHECK(c.predictor_order == 2);
    CHECK(c.omega0 == 0.35f);
    CHECK(c.mode == DPC_MODE_PROPOSED);
    const float K[18] = {0.2f, 0, 0, 0.4f, 0, 0, 0, 0.7f, 0, 0, 0.8f, 0, 0, 0, 0.45f, 0, 0, 1};
    const float L[18] = {0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 4, 0, 0, 0, 0, 0, 0, 10};
    for (int i = 0; i < 18; ++i) {
        CHECK(c.K[i] == K[i]);
        CHECK(c.L[i] == L[i]);
    }
    CHECK(c.A[3 * 6 + 3] == doctest::Approx(1 - 0.0513421).epsilon(1e-6));  // I + A_c T, row-major
    CHECK(c.B[3 * 3 + 0] == doctest::Approx(0.7475407).epsilon(1e-6));
    CHECK(c.Md[2] == doctest::Approx(4.76310).epsilon(1e-6));
    for (int i = 0; i < 3; ++i) {
        CHECK(std::isinf(c.u_min[i]));
        CHECK(c.u_min[i] < 0);
        CHECK(std::isinf(c.u_max[i]));
        CHECK(c.u_max[i] > 0);
    }
    CHECK(c.filter_pole == 0.0f);  // the paper's raw correction
    dpc_config_paper(nullptr);  // no effect, no crash
}

TEST_CASE("dpc_init rejects each invalid configuration with its own status") {
    CHECK(init_with([](dpc_config_t &) {}) == DPC_OK);
    CHECK(init_with([](dpc_config_t &c) { c.T = 0; }) == DPC_ERR_SAMPLE_PERIOD);
    CHECK(init_with([](dpc_config_t &c) { c.T = -0.01f; }) == DPC_ERR_SAMPLE_PERIOD);
    CHECK(init_with([](dpc_config_t &c) { c.T = NAN; }) == DPC_ERR_SAMPLE_PERIOD);
    CHECK(init_with([](dpc_config_t &c) { c.delay_steps = 0; }) == DPC_ERR_DELAY_RANGE);
    CHECK(init_with([](dpc_config_t &c) { c.delay_steps = DPC_MAX_DELAY + 1; }) == DPC_ERR_DELAY_RANGE);
    CHECK(init_with([](dpc_config_t &c) { c.delay_steps = DPC_MAX_DELAY; }) == DPC_OK);
    CHECK(init_paper_with_mode(5) == DPC_ERR_MODE);  // any int may reach the API from C
    CHECK(init_paper_with_mode(-1) == DPC_ERR_MODE);
    CHECK(init_paper_with_mode(1 << 30) == DPC_ERR_MODE);
    CHECK(init_paper_with_mode(DPC_MODE_NONE) == DPC_OK);
    CHECK(init_with([](dpc_config_t &c) { c.predictor_order = DPC_MAX_ORDER + 1; }) == DPC_ERR_ORDER_RANGE);
    CHECK(init_with([](dpc_config_t &c) { c.predictor_order = DPC_MAX_ORDER; }) == DPC_OK);
    // r <= h - 2 binds only where the predictor runs.
    CHECK(init_with([](dpc_config_t &c) { c.delay_steps = 3; c.predictor_order = 2; }) == DPC_ERR_ORDER_RANGE);
    CHECK(init_with([](dpc_config_t &c) { c.delay_steps = 3; c.predictor_order = 1; }) == DPC_OK);
    CHECK(init_with([](dpc_config_t &c) { c.delay_steps = 1; c.predictor_order = 0; }) == DPC_ERR_ORDER_RANGE);
    CHECK(init_with([](dpc_config_t &c) { c.delay_steps = 1; c.mode = DPC_MODE_CLASSIC; }) == DPC_OK);
    CHECK(init_with([](dpc_config_t &c) { c.omega0 = 0; }) == DPC_ERR_OMEGA0);
    CHECK(init_with([](dpc_config_t &c) { c.omega0 = -0.35f; }) == DPC_ERR_OMEGA0);
    CHECK(init_with([](dpc_config_t &c) { c.omega0 = INFINITY; }) == DPC_ERR_OMEGA0);
    CHECK(init_with([](dpc_config_t &c) { c.omega0 = 200.0f; }) == DPC_ERR_OMEGA0);  // omega0 T = 2
    CHECK(init_with([](dpc_config_t &c) { c.filter_pole = 0.98f; }) == DPC_OK);
    CHECK(init_with([](dpc_config_t &c) { c.filter_pole = 1.0f; }) == DPC_ERR_FILTER_POLE);  // an integrator
    CHECK(init_with([](dpc_config_t &c) { c.filter_pole = -0.1f; }) == DPC_ERR_FILTER_POLE);
    CHECK(init_with([](dpc_config_t &c) { c.filter_pole = NAN; }) == DPC_ERR_FILTER_POLE);
    CHECK(init_with([](dpc_config_t &c) { c.filter_pole = INFINITY; }) == DPC_ERR_FILTER_POLE);
    CHECK(init_with([](dpc_config_t &c) { c.filter_pole = 0.5f; c.mode = DPC_MODE_CLASSIC; }) == DPC_OK);
    CHECK(init_with([](dpc_config_t &c) { c.filter_pole = 2.0f; c.mode = DPC_MODE_CLASSIC; }) == DPC_ERR_FILTER_POLE);
    CHECK(std::string(dpc_status_str(DPC_ERR_FILTER_POLE)).find("filter pole") != std::string::npos);
    CHECK(init_with([](dpc_config_t &c) { c.A[7] = NAN; }) == DPC_ERR_NONFINITE_CONFIG);
    CHECK(init_with([](dpc_config_t &c) { c.B[17] = INFINITY; }) == DPC_ERR_NONFINITE_CONFIG);
    CHECK(init_with([](dpc_config_t &c) { c.K[0] = NAN; }) == DPC_ERR_NONFINITE_CONFIG);
    CHECK(init_with([](dpc_config_t &c) { c.L[5] = -INFINITY; }) == DPC_ERR_NONFINITE_CONFIG);
    CHECK(init_with([](dpc_config_t &c) { c.Md[2] = NAN; }) == DPC_ERR_NONFINITE_CONFIG);
    CHECK(init_with([](dpc_config_t &c) { c.u_min[0] = 1; c.u_max[0] = 0; }) == DPC_ERR_INPUT_LIMITS);
    CHECK(init_with([](dpc_config_t &c) { c.u_min[1] = NAN; }) == DPC_ERR_INPUT_LIMITS);
    CHECK(init_with([](dpc_config_t &c) { c.u_min[2] = INFINITY; }) == DPC_ERR_INPUT_LIMITS);
    CHECK(init_with([](dpc_config_t &c) { c.u_max[2] = -INFINITY; }) == DPC_ERR_INPUT_LIMITS);
    CHECK(init_with([](dpc_config_t &c) { c.u_min[0] = c.u_max[0] = 0.1f; }) == DPC_OK);  // a fixed input is legal
    CHECK(init_with([](dpc_config_t &c) { for (float &k : c.K) k = -k; }) == DPC_ERR_CLOSED_LOOP_UNSTABLE);
    CHECK(init_with([](dpc_config_t &c) { for (float &k : c.K) k = 0; }) == DPC_ERR_CLOSED_LOOP_UNSTABLE);
    CHECK(init_with([](dpc_config_t &c) { for (float &l : c.L) l = 0; }) == DPC_ERR_OBSERVER_UNSTABLE);
    CHECK(init_with([](dpc_config_t &c) { for (float &l : c.L) l = -l; }) == DPC_ERR_OBSERVER_UNSTABLE);
    // A^h overflows float while A - B K and I - L B are Schur: A = diag(5 I, 0.5 I), B = [I; 0].
    CHECK(init_with([](dpc_config_t &c) { diagonal_model(c, 5, 1, 5, 1); }) ==
          (DPC_MAX_DELAY >= 56 ? DPC_ERR_PRECOMPUTE_OVERFLOW : DPC_OK));
    // The horizon sum of dob-hold overflows although every A^i B is finite.
    CHECK(init_with([](dpc_config_t &c) {
              diagonal_model(c, 1, 1e37f, 5e-38f, 5e-38f);
              c.mode = DPC_MODE_DOB_HOLD;
          }) == (DPC_MAX_DELAY >= 35 ? DPC_ERR_PRECOMPUTE_OVERFLOW : DPC_OK));
    // The predictor's C_p = T^j C(h, j+1) overflows for an absurd sample period.
    CHECK(init_with([](dpc_config_t &c) {
              c.T = 1e10f;
              c.omega0 = 1e-10f;
              c.predictor_order = 4;
          }) == DPC_ERR_PRECOMPUTE_OVERFLOW);
    CHECK(dpc_init(nullptr, nullptr) == DPC_ERR_NULL_POINTER);
    auto s = fresh_storage(0);
    CHECK(dpc_init(s.get(), nullptr) == DPC_ERR_NULL_POINTER);
    const dpc_config_t c = paper();
    CHECK(dpc_init(nullptr, &c) == DPC_ERR_NULL_POINTER);
}

TEST_CASE("a rejected init leaves fresh storage untouched and a running controller exactly as it was") {
    dpc_config_t bad = paper();
    bad.omega0 = -1;
    auto fresh = fresh_storage(0xA5);
    const auto before_fresh = fresh_storage(0xA5);
    CHECK(dpc_init(fresh.get(), &bad) == DPC_ERR_OMEGA0);
    CHECK(same_bytes(*fresh, *before_fresh));
    float u[3];
    CHECK(dpc_step(fresh.get(), kX, kRef, nullptr, u) == DPC_ERR_NOT_INITIALIZED);

    auto ctl = running();
    const dpc_t snapshot = *ctl;
    CHECK(dpc_init(ctl.get(), &bad) == DPC_ERR_OMEGA0);
    CHECK(same_bytes(*ctl, snapshot));
    dpc_t twin = snapshot;  // still running, and on the same trajectory as its copy
    float u1[3], u2[3];
    CHECK(dpc_step(ctl.get(), kX, kRef, nullptr, u1) == DPC_OK);
    CHECK(dpc_step(&twin, kX, kRef, nullptr, u2) == DPC_OK);
    CHECK(std::memcmp(u1, u2, sizeof u1) == 0);
}

TEST_CASE("a step rejected for its inputs changes no byte and returns the documented safe command") {
    dpc_config_t cfg = paper();
    cfg.u_max[2] = -5.0f;  // the trim hold -M_d = -4.763 N is clamped to the limit
    cfg.u_min[2] = -6.0f;
    auto ctl = running(cfg);
    const dpc_t snapshot = *ctl;
    const float expected_safe[3] = {0.0f, 0.0f, -5.0f};
    auto check_rejected = [&](dpc_status_t got, dpc_status_t want, const float *u) {
        CHECK(got == want);
        for (int i = 0; i < 3; ++i) CHECK(u[i] == expected_safe[i]);
        CHECK(same_bytes(*ctl, snapshot));
    };
    for (int i = 0; i < 6; ++i) {
        float x[6], ref[6];
        std::memcpy(x, kX, sizeof x);
        std::memcpy(ref, kRef, sizeof ref);
        x[i] = (i % 2) ? NAN : INFINITY;
        float u[3] = {7, 7, 7};
        check_rejected(dpc_step(ctl.get(), x, kRef, nullptr, u), DPC_ERR_NONFINITE_STATE, u);
        ref[i] = (i % 2) ? -INFINITY : NAN;
        check_rejected(dpc_step(ctl.get(), kX, ref, nullptr, u), DPC_ERR_NONFINITE_REFERENCE, u);
    }
    const float bad_ff[3] = {0, NAN, 0};
    float u[3];
    check_rejected(dpc_step(ctl.get(), kX, kRef, bad_ff, u), DPC_ERR_NONFINITE_FEEDFORWARD, u);
    check_rejected(dpc_step(ctl.get(), nullptr, kRef, nullptr, u), DPC_ERR_NULL_POINTER, u);
    check_rejected(dpc_step(ctl.get(), kX, nullptr, nullptr, u), DPC_ERR_NULL_POINTER, u);
    CHECK(dpc_step(ctl.get(), kX, kRef, nullptr, nullptr) == DPC_ERR_NULL_POINTER);
    CHECK(same_bytes(*ctl, snapshot));
    float safe[3];
    CHECK(dpc_safe_command(ctl.get(), safe) == DPC_OK);
    CHECK(std::memcmp(safe, expected_safe, sizeof safe) == 0);
}

TEST_CASE("a step rejected for overflow leaves the controller on exactly its old course") {
    // The overflow is found after the arithmetic, whose scratch (the spare record of the
    // step's results, the histories' spare slot) has been written; the state proper is untouched. Property: from then
    // on the controller commands, bit for bit, what a copy taken before the step does;
    // with the robustness filter on, its state is part of that course.
    for (const float pole : {0.0f, 0.9f}) {
        CAPTURE(pole);
        dpc_config_t cfg = paper();
        cfg.filter_pole = pole;
        auto ctl = running(cfg);
        dpc_t twin = *ctl;
        const float huge[6] = {FLT_MAX, FLT_MAX, FLT_MAX, FLT_MAX, FLT_MAX, FLT_MAX};
        float u[3] = {7, 7, 7};
        CHECK(dpc_step(ctl.get(), huge, kRef, nullptr, u) == DPC_ERR_STEP_OVERFLOW);
        CHECK(u[0] == 0.0f);
        CHECK(u[2] == doctest::Approx(-4.76310).epsilon(1e-6));  // the trim hold -M_d
        for (int k = 0; k < 50; ++k) {
            float x[6];
            for (int i = 0; i < 6; ++i) x[i] = kX[i] * static_cast<float>(1 + (k + i) % 5);
            float a[3], b[3];
            REQUIRE(dpc_step(ctl.get(), x, kRef, nullptr, a) == DPC_OK);
            REQUIRE(dpc_step(&twin, x, kRef, nullptr, b) == DPC_OK);
            REQUIRE(std::memcmp(a, b, sizeof a) == 0);
        }
        dpc_telemetry_t ta, tb;
        REQUIRE(dpc_telemetry(ctl.get(), &ta) == DPC_OK);
        REQUIRE(dpc_telemetry(&twin, &tb) == DPC_OK);
        CHECK(std::memcmp(&ta, &tb, sizeof ta) == 0);
    }
}

TEST_CASE("saturation does not hide an overflow of the law: the step is rejected") {
    dpc_config_t cfg = paper();
    for (int i = 0; i < 3; ++i) {
        cfg.u_min[i] = -10;
        cfg.u_max[i] = 10;
    }
    auto ctl = running(cfg);
    const float x[6] = {0, 0, 0, 0, 0, 0};
    const float x_ref[6] = {0, -3.4e38f, 0, 0, -3.4e38f, 0};  // 0.7 e + 0.8 e overflows
    float u[3];
    CHECK(dpc_step(ctl.get(), x, x_ref, nullptr, u) == DPC_ERR_STEP_OVERFLOW);
}

TEST_CASE("mode none is not rejected for the prediction it does not make") {
    // None has no prediction (MODEL.md section 4): a state whose xp would overflow float
    // but whose command does not is an accepted step, with xp reported as 0.
    dpc_config_t cfg = paper();
    cfg.mode = DPC_MODE_NONE;
    auto ctl = running(cfg);
    const float x[6] = {3e38f, 0, 0, 3e38f, 0, 0};  // u = -1.8e38 is finite, xp(phi) = 3.46e38 is not
    float u[3];
    CHECK(dpc_step(ctl.get(), x, kRef, nullptr, u) == DPC_OK);
    dpc_telemetry_t t;
    REQUIRE(dpc_telemetry(ctl.get(), &t) == DPC_OK);
    for (float v : t.xp) CHECK(v == 0.0f);
    cfg.mode = DPC_MODE_CLASSIC;  // classic predicts, and overflows on the same state
    auto classic = running(cfg);
    CHECK(dpc_step(classic.get(), x, kRef, nullptr, u) == DPC_ERR_STEP_OVERFLOW);
}

TEST_CASE("NULL and uninitialized controllers get zeros and their own status") {
    float u[3] = {7, 7, 7};
    CHECK(dpc_step(nullptr, kX, kRef, nullptr, u) == DPC_ERR_NULL_POINTER);
    CHECK((u[0] == 0 && u[1] == 0 && u[2] == 0));
    for (unsigned char pattern : {0x00, 0xA5, 0xFF}) {
        auto s = fresh_storage(pattern);
        u[0] = u[1] = u[2] = 7;
        CHECK(dpc_step(s.get(), kX, kRef, nullptr, u) == DPC_ERR_NOT_INITIALIZED);
        CHECK((u[0] == 0 && u[1] == 0 && u[2] == 0));
        dpc_telemetry_t t;
        std::memset(&t, 0x7F, sizeof t);
        CHECK(dpc_telemetry(s.get(), &t) == DPC_ERR_NOT_INITIALIZED);
        CHECK(t.steps == 0);
        CHECK(t.u[2] == 0);
        CHECK(dpc_safe_command(s.get(), u) == DPC_ERR_NOT_INITIALIZED);
        dpc_reset(s.get());  // no effect
        CHECK(dpc_step(s.get(), kX, kRef, nullptr, u) == DPC_ERR_NOT_INITIALIZED);
    }
    dpc_reset(nullptr);
    dpc_telemetry_t t;
    CHECK(dpc_telemetry(nullptr, &t) == DPC_ERR_NULL_POINTER);
    auto ctl = running();
    CHECK(dpc_telemetry(ctl.get(), nullptr) == DPC_ERR_NULL_POINTER);
    CHECK(dpc_safe_command(nullptr, u) == DPC_ERR_NULL_POINTER);
    CHECK(dpc_safe_command(ctl.get(), nullptr) == DPC_ERR_NULL_POINTER);
}

TEST_CASE("storage off the 16-byte boundary is rejected before a byte of it is read or written") {
    // A running controller copied into a buffer at every misaligned offset: an aligned copy
    // would step (the bytes are valid), so only the alignment check can reject these. The
    // guard bytes around the copy must not change, and the copy itself must not either.
    auto original = running();
    constexpr std::size_t kGuard = 64;
    alignas(16) static unsigned char buffer[sizeof(dpc_t) + 2 * kGuard];
    const dpc_config_t cfg = paper();
    for (std::size_t offset = 1; offset < DPC_STORAGE_ALIGNMENT; ++offset) {
        std::memset(buffer, 0x5A, sizeof buffer);
        unsigned char *at = buffer + kGuard + offset;
        std::memcpy(at, original.get(), sizeof(dpc_t));
        std::vector<unsigned char> before(buffer, buffer + sizeof buffer);
        dpc_t *misaligned = reinterpret_cast<dpc_t *>(at);
        float u[3] = {7, 7, 7};
        CHECK(dpc_step(misaligned, kX, kRef, nullptr, u) == DPC_ERR_MISALIGNED);
        CHECK((u[0] == 0 && u[1] == 0 && u[2] == 0));
        CHECK(dpc_init(misaligned, &cfg) == DPC_ERR_MISALIGNED);
        dpc_telemetry_t t;
        std::memset(&t, 0x7F, sizeof t);
        CHECK(dpc_telemetry(misaligned, &t) == DPC_ERR_MISALIGNED);
        CHECK((t.steps == 0 && t.u[2] == 0));
        u[0] = 7;
        CHECK(dpc_safe_command(misaligned, u) == DPC_ERR_MISALIGNED);
        CHECK(u[0] == 0);
        dpc_reset(misaligned);  // no effect
        CHECK(std::memcmp(before.data(), buffer, sizeof buffer) == 0);
    }
    // The same bytes on the boundary are a working controller: the fixture is not broken.
    dpc_t *aligned = reinterpret_cast<dpc_t *>(buffer + kGuard);
    std::memcpy(aligned, original.get(), sizeof(dpc_t));
    float u[3];
    CHECK(dpc_step(aligned, kX, kRef, nullptr, u) == DPC_OK);
}

TEST_CASE("telemetry reports the last accepted step, and reset returns it to zero") {
    auto ctl = running();
    dpc_telemetry_t t;
    REQUIRE(dpc_telemetry(ctl.get(), &t) == DPC_OK);
    CHECK(t.steps == 40);
    CHECK(t.u[2] == doctest::Approx(-4.76).epsilon(0.05));
    float u[3];
    REQUIRE(dpc_step(ctl.get(), kX, kRef, nullptr, u) == DPC_OK);
    REQUIRE(dpc_telemetry(ctl.get(), &t) == DPC_OK);
    CHECK(std::memcmp(t.u, u, sizeof u) == 0);
    CHECK(t.steps == 41);
    dpc_reset(ctl.get());
    REQUIRE(dpc_telemetry(ctl.get(), &t) == DPC_OK);
    CHECK(t.steps == 0);
    for (float v : t.xp) CHECK(v == 0);
}

TEST_CASE("dpc_heli_model: paper model, ZOH option, and every error leaves the outputs unwritten") {
    dpc_heli_params_t p;
    dpc_heli_params_paper(&p);
    CHECK(p.mass == 10.0f);
    CHECK(p.C_mr == 3.8f);
    float A[36], B[18], Md[3];
    REQUIRE(dpc_heli_model(&p, 0.01f, 0, A, B, Md) == DPC_OK);
    const dpc_config_t c = paper();
    CHECK(std::memcmp(A, c.A, sizeof A) == 0);
    CHECK(std::memcmp(B, c.B, sizeof B) == 0);
    // ZOH in float against the double-precision core's exact discretization.
    float Az[36], Bz[18], Mz[3];
    REQUIRE(dpc_heli_model(&p, 0.01f, 1, Az, Bz, Mz) == DPC_OK);
    Eigen::Matrix<double, 6, 6> A_c, A_zoh;
    Eigen::Matrix<double, 6, 3> B_c, B_zoh;
    REQUIRE(dpc::continuous_heli_model(dpc::paper_heli_params<double>(), A_c, B_c) == dpc::Status::Ok);
    REQUIRE(dpc::discretize<double, 6, 3>(A_c, B_c, 0.01, dpc::Discretization::ZeroOrderHold, A_zoh, B_zoh) ==
            dpc::Status::Ok);
    double worst = 0;
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) worst = std::max(worst, std::fabs(static_cast<double>(Az[i * 6 + j]) - A_zoh(i, j)));
        for (int j = 0; j < 3; ++j) worst = std::max(worst, std::fabs(static_cast<double>(Bz[i * 3 + j]) - B_zoh(i, j)));
    }
    CHECK(worst <= 1e-6);                      // float rounding of entries of size <= 1
    CHECK(Az[3 * 6 + 3] != A[3 * 6 + 3]);      // and it is not the Euler model

    float sentinel[36];
    std::memset(sentinel, 0x5A, sizeof sentinel);
    std::memcpy(A, sentinel, sizeof A);
    CHECK(dpc_heli_model(nullptr, 0.01f, 0, A, B, Md) == DPC_ERR_NULL_POINTER);
    CHECK(dpc_heli_model(&p, 0.01f, 0, nullptr, B, Md) == DPC_ERR_NULL_POINTER);
    CHECK(dpc_heli_model(&p, 0.01f, 0, A, nullptr, Md) == DPC_ERR_NULL_POINTER);
    CHECK(dpc_heli_model(&p, 0.01f, 0, A, B, nullptr) == DPC_ERR_NULL_POINTER);
    CHECK(dpc_heli_model(&p, 0.0f, 0, A, B, Md) == DPC_ERR_SAMPLE_PERIOD);
    CHECK(dpc_heli_model(&p, NAN, 1, A, B, Md) == DPC_ERR_SAMPLE_PERIOD);
    dpc_heli_params_t bad = p;
    bad.Izz = -1;
    CHECK(dpc_heli_model(&bad, 0.01f, 0, A, B, Md) == DPC_ERR_MODEL_PARAMS);
    bad = p;
    bad.gamma_beta = NAN;
    CHECK(dpc_heli_model(&bad, 0.01f, 1, A, B, Md) == DPC_ERR_MODEL_PARAMS);
    // Parameters that are finite but whose model overflows float, or a sample period
    // that overflows the discretization: a documented error, nothing written.
    bad = p;
    bad.mass = 1e38f;  // kappa = Inf
    CHECK(dpc_heli_model(&bad, 0.01f, 0, A, B, Md) == DPC_ERR_MODEL_PARAMS);
    bad = p;
    bad.Ixx = 1e-38f;
    bad.Ixz = 0;  // I_H^-1 overflows
    CHECK(dpc_heli_model(&bad, 0.01f, 0, A, B, Md) == DPC_ERR_MODEL_PARAMS);
    bad = p;
    bad.C_mr = 3e38f;
    bad.l_T = 0.5f;  // Md = Inf
    CHECK(dpc_heli_model(&bad, 0.01f, 0, A, B, Md) == DPC_ERR_MODEL_PARAMS);
    CHECK(dpc_heli_model(&p, 1e38f, 0, A, B, Md) == DPC_ERR_PRECOMPUTE_OVERFLOW);
    CHECK(std::memcmp(A, sentinel, sizeof A) == 0);
    dpc_heli_params_paper(nullptr);
}

TEST_CASE("dpc_delay_steps: whole multiples only") {
    uint16_t h = 7;
    CHECK(dpc_delay_steps(0.3f, 0.01f, &h) == DPC_OK);
    CHECK(h == 30);
    CHECK(dpc_delay_steps(0.01f, 0.01f, &h) == DPC_OK);
    CHECK(h == 1);
    h = 7;
    CHECK(dpc_delay_steps(0.305f, 0.01f, &h) == DPC_ERR_DELAY_NOT_WHOLE);
    CHECK(dpc_delay_steps(0.3f, 0.0f, &h) == DPC_ERR_SAMPLE_PERIOD);
    CHECK(dpc_delay_steps(0.0f, 0.01f, &h) == DPC_ERR_DELAY_RANGE);
    CHECK(dpc_delay_steps(-0.3f, 0.01f, &h) == DPC_ERR_DELAY_RANGE);
    CHECK(dpc_delay_steps(NAN, 0.01f, &h) == DPC_ERR_DELAY_RANGE);
    CHECK(dpc_delay_steps(0.004f, 0.01f, &h) == DPC_ERR_DELAY_RANGE);  // under half a sample: rounds to 0
    CHECK(dpc_delay_steps(0.015f, 0.01f, &h) == DPC_ERR_DELAY_NOT_WHOLE);
    CHECK(dpc_delay_steps(1000.0f, 0.01f, &h) == DPC_ERR_DELAY_RANGE);  // 100000 samples > uint16
    CHECK(h == 7);
    CHECK(dpc_delay_steps(0.3f, 0.01f, nullptr) == DPC_ERR_NULL_POINTER);
}

TEST_CASE("a C99 caller runs the paper configuration") {
    float u[3] = {0, 0, 0};
    CHECK(run_paper_steps_from_c(100, u) == DPC_OK);
    CHECK(u[2] == doctest::Approx(-4.76).epsilon(0.05));
}

TEST_CASE("the controller object fits the documented storage") {
    CHECK(dpc_storage_size() <= sizeof(dpc_t));
    CHECK(sizeof(dpc_t) == DPC_STORAGE_BYTES);
}
