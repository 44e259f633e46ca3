// Two controllers in two contexts: controller A is stepped in TIMER0's interrupt handler,
// controller B in thread mode, the interrupt preempting B's steps at arbitrary points. Each
// must compute exactly what it computes alone: the same bits of every u(k) as a reference
// run of the same inputs with no interrupt at all. That holds because a dpc_t is all the
// state a step touches (libdpc has no static or global state: core_no_static_state) and the
// core stacks the FPU context of the preempted step (lazy stacking, the reset default).
// Exit 0 iff both match, no step is rejected and at least one of B's steps was preempted.
#include <cstdint>
#include <cstring>

#include "dpc/dpc.h"
#include "hal/fmt.h"
#include "hal/hal.h"
#include "hal_mps2/cmsdk_timer.h"

namespace {

constexpr uint32_t kSteps = 2000;
constexpr uint32_t kTimerPeriodTicks = 100;  // 4000 instructions: several ticks per step of B
constexpr uint32_t kSeedA = 0;
constexpr uint32_t kSeedB = 17;

/// A deterministic, bounded state sequence: triangle-like waves of a few milliradians.
void synthetic_state(uint32_t k, uint32_t seed, float x[6]) {
    for (uint32_t i = 0; i < 6; ++i) x[i] = 0.002f * static_cast<float>(static_cast<int>((k * (i + 3) + seed) % 41) - 20);
}

/// FNV-1a over the bits of u.
uint32_t hash_u(uint32_t hash, const float u[3]) {
    for (int i = 0; i < 3; ++i) {
        uint32_t b = 0;
        std::memcpy(&b, &u[i], sizeof b);
        for (int shift = 0; shift < 32; shift += 8) {
            hash ^= (b >> shift) & 0xFFu;
            hash *= 16777619u;
        }
    }
    return hash;
}

struct Run {
    dpc_t controller;
    uint32_t seed;
    volatile uint32_t steps;
    uint32_t hash;
    uint32_t rejected;
};

Run g_a;  // stepped in the interrupt handler
Run g_b;  // stepped in thread mode
volatile uint32_t g_b_in_step;    // nonzero while B is inside dpc_step
volatile uint32_t g_b_preempted;  // interrupts that came while B was inside dpc_step

void start(Run &run, const dpc_config_t &cfg, uint32_t seed) {
    (void)dpc_init(&run.controller, &cfg);
    run.seed = seed;
    run.steps = 0;
    run.hash = 2166136261u;
    run.rejected = 0;
}

void step(Run &run) {
    float x[6], u[3];
    const float x_ref[6] = {0, 0, 0, 0, 0, 0};
    synthetic_state(run.steps, run.seed, x);
    if (dpc_step(&run.controller, x, x_ref, nullptr, u) != DPC_OK) ++run.rejected;
    run.hash = hash_u(run.hash, u);
    run.steps = run.steps + 1u;
}

void log_result(uint32_t isr_match, uint32_t thread_match) {
    char line[160];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "isr_contexts: isr steps ");
    fmt_u32(&f, g_a.steps);
    fmt_str(&f, " match ");
    fmt_u32(&f, isr_match);
    fmt_str(&f, " thread steps ");
    fmt_u32(&f, g_b.steps);
    fmt_str(&f, " match ");
    fmt_u32(&f, thread_match);
    fmt_str(&f, " preempted ");
    fmt_u32(&f, g_b_preempted);
    fmt_str(&f, " rejected ");
    fmt_u32(&f, g_a.rejected + g_b.rejected);
    hal_log(line);
}

}  // namespace

extern "C" void CMSDK_TIMER0_Handler(void) {
    hal_mps2_timer0_clear();
    if (g_a.steps >= kSteps) return;
    if (g_b_in_step != 0u) g_b_preempted = g_b_preempted + 1u;
    step(g_a);
}

int main() {
    dpc_config_t cfg;
    dpc_config_paper(&cfg);

    // The reference: each controller alone, no interrupt.
    start(g_a, cfg, kSeedA);
    start(g_b, cfg, kSeedB);
    while (g_a.steps < kSteps) step(g_a);
    while (g_b.steps < kSteps) step(g_b);
    const uint32_t reference_a = g_a.hash;
    const uint32_t reference_b = g_b.hash;
    const uint32_t reference_rejected = g_a.rejected + g_b.rejected;

    // The same inputs again, A from the interrupt, B in thread mode under it.
    start(g_a, cfg, kSeedA);
    start(g_b, cfg, kSeedB);
    hal_mps2_timer0_start(kTimerPeriodTicks);
    while (g_b.steps < kSteps) {
        g_b_in_step = 1u;
        step(g_b);
        g_b_in_step = 0u;
    }
    while (g_a.steps < kSteps) __asm__ volatile("wfi" ::: "memory");
    hal_mps2_timer0_stop();

    const uint32_t isr_match = g_a.hash == reference_a ? 1u : 0u;
    const uint32_t thread_match = g_b.hash == reference_b ? 1u : 0u;
    log_result(isr_match, thread_match);
    const bool ok = isr_match != 0u && thread_match != 0u && g_b_preempted != 0u && reference_rejected == 0u &&
                    g_a.rejected + g_b.rejected == 0u;
    return ok ? 0 : 1;
}
