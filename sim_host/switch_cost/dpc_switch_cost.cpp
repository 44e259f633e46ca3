// dpc_switch_cost: what a design switch costs on this host, against a step and an init, as
// the Markdown table of docs/switching.md. Paper <-> robust designs (their files), the
// paper controller 500 steps into the paper scenario's kind of motion, float C API.
//   dpc_switch_cost SOURCE_DIR
// Each figure is the median over 15 batches of 200 calls, in ns per call.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "design_schedule.hpp"
#include "dpc/dpc.h"
#include "sim/study_controller.hpp"

namespace {

using Clock = std::chrono::steady_clock;

template <typename Call>
double median_ns(Call call) {
    constexpr int kBatches = 15, kCalls = 200;
    std::vector<double> per_call;
    for (int b = 0; b < kBatches; ++b) {
        const auto start = Clock::now();
        for (int i = 0; i < kCalls; ++i) call(i);
        const std::chrono::duration<double, std::nano> took = Clock::now() - start;
        per_call.push_back(took.count() / kCalls);
    }
    std::sort(per_call.begin(), per_call.end());
    return per_call[kBatches / 2];
}

bool design(const std::string &path, dpc_config_t &cfg) {
    dpc::sim::Study<double> s;
    const std::string error = dpc::sim::read_scheduled_design(path, s);
    if (!error.empty()) {
        std::fprintf(stderr, "dpc_switch_cost: error: %s\n", error.c_str());
        return false;
    }
    return dpc::ok(dpc::sim::study_controller_config(s, cfg));
}

void motion(long k, float x[6]) {
    for (int i = 0; i < 6; ++i) x[i] = 0.05f * std::sin(0.01f * static_cast<float>(k) + static_cast<float>(i));
}

}  // namespace

int main(int argc, char **argv) {
    if (argc != 2) {
        std::fputs("usage: dpc_switch_cost SOURCE_DIR\n", stderr);
        return 2;
    }
    const std::string designs = std::string(argv[1]) + "/sim_host/design/designs/";
    dpc_config_t cfg[2];
    if (!design(designs + "paper.json", cfg[0]) || !design(designs + "robust.json", cfg[1])) return 2;
    auto ctl = std::make_unique<dpc_t>();
    auto constants = std::make_unique<dpc_constants_t[]>(2);
    auto state = std::make_unique<dpc_state_t>();
    if (dpc_init(ctl.get(), &cfg[0]) != DPC_OK || dpc_constants_init(&constants[0], &cfg[0]) != DPC_OK ||
        dpc_constants_init(&constants[1], &cfg[1]) != DPC_OK || dpc_state_reset(state.get(), &constants[0]) != DPC_OK)
        return 2;
    const float x_ref[6] = {};
    float x[6], u[3];
    for (long k = 0; k < 500; ++k) {
        motion(k, x);
        dpc_step(ctl.get(), x, x_ref, nullptr, u);
        dpc_state_step(&constants[0], state.get(), x, x_ref, nullptr, u);
    }
    int running = 0, failures = 0;  // the design each one runs now
    const double step = median_ns([&](int i) {
        motion(500 + i, x);
        failures += dpc_step(ctl.get(), x, x_ref, nullptr, u) != DPC_OK;
    });
    const double object_switch = median_ns([&](int) {
        running = 1 - running;
        failures += dpc_switch_config(ctl.get(), &cfg[running]) != DPC_OK;
    });
    int split_running = 0;
    const double split_switch = median_ns([&](int) {
        failures += dpc_state_switch(state.get(), &constants[split_running], &constants[1 - split_running]) != DPC_OK;
        split_running = 1 - split_running;
    });
    auto fresh = std::make_unique<dpc_t>();
    const double init = median_ns([&](int i) { failures += dpc_init(fresh.get(), &cfg[i % 2]) != DPC_OK; });
    if (failures != 0) {
        std::fprintf(stderr, "dpc_switch_cost: error: %d calls failed\n", failures);
        return 1;
    }
    std::printf("| call (h = %u, DPC_MAX_DELAY = %d) | ns per call | in steps |\n|---|---:|---:|\n",
                static_cast<unsigned>(cfg[0].delay_steps), DPC_MAX_DELAY);
    const struct {
        const char *name;
        double ns;
    } rows[] = {{"dpc_step (for scale)", step},
                {"dpc_switch_config, paper <-> robust (validation and constants included)", object_switch},
                {"dpc_state_switch, two precomputed constants", split_switch},
                {"dpc_init (for scale)", init}};
    for (const auto &r : rows) std::printf("| %s | %.0f | %.1f |\n", r.name, r.ns, r.ns / step);
    return 0;
}
