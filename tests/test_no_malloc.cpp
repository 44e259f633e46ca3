// Runtime proof that init and step never touch the heap, in the build type CI ships
// (Release, NDEBUG): Eigen's allocation hook is armed with EIGEN_RUNTIME_NO_MALLOC, and
// its eigen_assert is redefined to throw, since under NDEBUG the stock one is a no-op.
// Independently of Eigen, malloc and operator new are counted for the whole process.
// This file is its own executable: the macros must be the same in every unit that
// instantiates Eigen, including the C API source compiled in here.
#include <cstdlib>
#include <new>
#include <stdexcept>

#include "no_malloc_guard.hpp"  // must come before any Eigen header

#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "dpc/controller.hpp"
#include "dpc/dpc.h"
#include "dpc/paper_config.hpp"
#include "sim/paper_study.hpp"
#include "sim/plant/discrete_plant.hpp"
#include "sim/study_controller.hpp"

namespace {

long g_allocations = 0;

}  // namespace

// Under AddressSanitizer the allocator belongs to the sanitizer: only Eigen's hook is used.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCountingAllocations = false;
#else
constexpr bool kCountingAllocations = true;

void *operator new(std::size_t n) {
    ++g_allocations;
    if (void *p = std::malloc(n)) return p;
    throw std::bad_alloc();
}
void operator delete(void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }

extern "C" void *__libc_malloc(std::size_t);
extern "C" void *malloc(std::size_t n) noexcept {
    ++g_allocations;
    return __libc_malloc(n);
}
#endif

namespace {

struct HeapBan {
    long before = g_allocations;
    HeapBan() { Eigen::internal::set_is_malloc_allowed(false); }
    ~HeapBan() { Eigen::internal::set_is_malloc_allowed(true); }
    long allocations() const { return g_allocations - before; }
};

}  // namespace

TEST_CASE("the guard works: a dynamic-size Eigen product under the ban throws, and malloc is counted") {
    Eigen::MatrixXd m = Eigen::MatrixXd::Ones(4, 4);
    bool threw = false;
    {
        HeapBan ban;
        try {
            (void)Eigen::MatrixXd(m * m);
        } catch (const EigenCheckFailed &) {
            threw = true;
        }
    }
    CHECK(threw);
    if (kCountingAllocations) {
        long counted = -1;
        {
            HeapBan ban;
            void *volatile p = std::malloc(16);
            counted = ban.allocations();
            std::free(p);
        }
        CHECK(counted == 1);
    }
}

// No doctest assertion runs inside a ban: statuses are collected and checked afterwards.
TEST_CASE("C API init and 2000 steps (measured and bridged) in every mode perform no allocation") {
    static dpc_t ctl;
    dpc_config_t cfg;
    dpc_config_paper(&cfg);
    using Plant = dpc::sim::DiscretePlant<double, 64>;
    dpc::ControllerParams<double, 6, 3> p;
    REQUIRE(dpc::sim::study_controller_params<double>(dpc::sim::paper_study<double>(), p) == dpc::Status::Ok);
    const dpc::sim::Study<double> study = dpc::sim::paper_study<double>();
    const dpc::sim::Reference<double> reference(study.reference, study.sample_period_s);
    const dpc::sim::Disturbance<double> disturbance(study.disturbance, study.sample_period_s);
    for (int mode = 0; mode <= 4; ++mode) {
        CAPTURE(mode);
        cfg.mode = static_cast<dpc_mode_t>(mode);
        Plant plant;
        REQUIRE(plant.configure(p.A, p.B, p.trim_input, p.delay_steps, Plant::VecX::Zero()));
        uint16_t lead = 0;
        REQUIRE(dpc_reference_lead(cfg.mode, cfg.delay_steps, &lead) == DPC_OK);
        bool all_ok = true;
        long allocations = -1;
        {
            HeapBan ban;
            all_ok &= dpc_init(&ctl, &cfg) == DPC_OK;
            float x[6], ref[6], ff[3] = {0}, u[3];
            for (long k = 0; k < 2000; ++k) {
                const Plant::VecX xd = reference.at_sample(k + lead);
                for (int i = 0; i < 6; ++i) {
                    x[i] = static_cast<float>(plant.state()(i));
                    ref[i] = static_cast<float>(xd(i));
                }
                const bool dropped = k % 97 >= 90;  // a 7-sample gap every 97 samples, bridged
                all_ok &= (dropped ? dpc_step_dropout(&ctl, ref, (k % 2) ? ff : nullptr, u)
                                   : dpc_step(&ctl, x, ref, (k % 2) ? ff : nullptr, u)) == DPC_OK;
                plant.advance(Plant::VecU(u[0], u[1], u[2]), disturbance);
            }
            dpc_telemetry_t t;
            all_ok &= dpc_telemetry(&ctl, &t) == DPC_OK;
            dpc_reset(&ctl);
            float A[36], B[18], Md[3];
            dpc_heli_params_t heli;
            dpc_heli_params_paper(&heli);
            all_ok &= dpc_heli_model(&heli, 0.01f, 1, A, B, Md) == DPC_OK;  // ZOH: matrix exponential
            allocations = ban.allocations();
        }
        CHECK(all_ok);
        CHECK(allocations == 0);
    }
}

TEST_CASE("the double-precision C++ core at capacity 250 and order 4 performs no allocation") {
    using Ctl = dpc::Controller<double, 6, 3, 250, 4>;
    static Ctl ctl;
    dpc::ControllerParams<double, 6, 3> p;
    REQUIRE(dpc::paper_controller_params(dpc::paper_heli_params<double>(), dpc::Discretization::ZeroOrderHold, p) ==
            dpc::Status::Ok);
    p.delay_steps = 250;
    p.predictor_order = 4;
    bool all_ok = true;
    long allocations = -1;
    {
        HeapBan ban;
        all_ok &= ctl.init(p) == dpc::Status::Ok;
        const Ctl::VecX x = Ctl::VecX::Constant(0.01), ref = Ctl::VecX::Zero();
        Ctl::VecU u;
        for (int k = 0; k < 600; ++k) all_ok &= ctl.step(x, ref, nullptr, u) == dpc::Status::Ok;
        allocations = ban.allocations();
    }
    CHECK(all_ok);
    CHECK(allocations == 0);
}

TEST_CASE("design switches, object and split API, accepted and refused, perform no allocation") {
    static dpc_t ctl;
    static dpc_constants_t from, to;
    static dpc_state_t state;
    dpc_config_t paper, next;
    dpc_config_paper(&paper);
    next = paper;
    for (float &k : next.K) k *= 1.2f;
    next.filter_pole = 0.5f;
    next.predictor_order = 1;
    dpc_config_t other_delay = next;
    other_delay.delay_steps = 20;
    bool all_ok = true;
    long allocations = -1;
    {
        HeapBan ban;
        all_ok &= dpc_init(&ctl, &paper) == DPC_OK;
        all_ok &= dpc_constants_init(&from, &paper) == DPC_OK && dpc_constants_init(&to, &next) == DPC_OK;
        all_ok &= dpc_state_reset(&state, &from) == DPC_OK;
        float x[6], ref[6] = {0}, u[3];
        for (long k = 0; k < 200; ++k) {
            for (int i = 0; i < 6; ++i) x[i] = 0.01f * static_cast<float>((k + i) % 7);
            all_ok &= dpc_step(&ctl, x, ref, nullptr, u) == DPC_OK;
            all_ok &= dpc_state_step(&from, &state, x, ref, nullptr, u) == DPC_OK;
        }
        all_ok &= dpc_switch_config(&ctl, &next) == DPC_OK;
        all_ok &= dpc_switch_config(&ctl, &other_delay) == DPC_ERR_SWITCH_DELAY;
        all_ok &= dpc_state_switch(&state, &from, &to) == DPC_OK;
        all_ok &= dpc_step(&ctl, x, ref, nullptr, u) == DPC_OK;
        all_ok &= dpc_state_step(&to, &state, x, ref, nullptr, u) == DPC_OK;
        allocations = ban.allocations();
    }
    CHECK(all_ok);
    CHECK(allocations == 0);
}
