// The split API with its constants in flash: a `const dpc_constants_t` initialized from the
// header the constants_dump image generated at build time (dpc_flash_constants.h), so the
// linker puts it in the code region, and a dpc_state_t in RAM. The image checks that
//   - the constants sit in flash (board_in_code_region);
//   - their bytes are those dpc_constants_init computes here at run time;
//   - over the paper scenario, dpc_state_step on them gives the commands and statuses of
//     dpc_step on a dpc_t, bit for bit, at every step.
// Exits 0 if all three hold, 1 otherwise; prints the RAM each form needs.
#include <cstdint>
#include <cstring>

#include "board/board.h"
#include "dpc/dpc.h"
#include "dpc_flash_constants.h"
#include "hal/fmt.h"
#include "hal/hal.h"
#include "hal_sim/airframe.hpp"
#include "sim/paper_study.hpp"
#include "sim/study_controller.hpp"

#ifndef FC_STEPS
#define FC_STEPS 2000
#endif

namespace {

static_assert(DPC_FLASH_CONSTANTS_BYTES == sizeof(dpc_constants_t),
              "dpc_flash_constants.h was generated for another build of libdpc");
const dpc_constants_t kFlashConstants = DPC_FLASH_CONSTANTS_INITIALIZER;

dpc_constants_t g_ram_constants;  // what dpc_constants_init computes here, to compare with
dpc_state_t g_state;
dpc_t g_controller;
// Static: a few KiB, off the stack; cannot throw on the target (built without exceptions).
const dpc::sim::Study<float> g_study = dpc::sim::paper_study<float>();  // NOLINT(cert-err58-cpp)

void log_kv(const char *text, uint32_t value) {
    char line[96];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, text);
    fmt_u32(&f, value);
    hal_log(line);
}

}  // namespace

int main() {
    dpc_config_t cfg;
    if (!dpc::ok(dpc::sim::study_controller_config(g_study, cfg)) || dpc_init(&g_controller, &cfg) != DPC_OK ||
        dpc_constants_init(&g_ram_constants, &cfg) != DPC_OK || hal_sim_airframe_init(g_study) != 0) {
        hal_log("fc_flash_constants: the paper study did not set up");
        return 1;
    }
    const bool in_flash = board_in_code_region(&kFlashConstants) != 0;
    const bool bytes_equal = std::memcmp(&kFlashConstants, &g_ram_constants, sizeof kFlashConstants) == 0;
    const dpc_status_t reset = dpc_state_reset(&g_state, &kFlashConstants);
    uint16_t lead = 0;
    if (reset != DPC_OK || dpc_reference_lead(cfg.mode, cfg.delay_steps, &lead) != DPC_OK) {
        hal_log("fc_flash_constants: dpc_state_reset refused the flash constants:");
        hal_log(dpc_status_str(reset));
        return 1;
    }
    const dpc::sim::Reference<float> reference(g_study.reference, g_study.sample_period_s);
    uint32_t mismatches = 0;
    for (uint32_t k = 0; k < FC_STEPS; ++k) {
        float x[6], x_ref[6], u_object[3], u_split[3];
        hal_read_state(x);
        const Eigen::Matrix<float, 6, 1> xd = reference.at_sample(static_cast<long>(k) + lead);
        for (int i = 0; i < 6; ++i) x_ref[i] = xd(i);
        const dpc_status_t s_object = dpc_step(&g_controller, x, x_ref, nullptr, u_object);
        const dpc_status_t s_split = dpc_state_step(&kFlashConstants, &g_state, x, x_ref, nullptr, u_split);
        // Bit for bit, signed zeros included: the property, not a comparison of values.
        // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison,cert-exp42-c,cert-flp37-c)
        if (s_object != s_split || std::memcmp(u_object, u_split, sizeof u_object) != 0) ++mismatches;
        hal_write_actuators(u_object);
        hal_wait_tick();
    }
    char line[96];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "flash constants: in_flash ");
    fmt_u32(&f, in_flash ? 1u : 0u);
    fmt_str(&f, " bytes_equal ");
    fmt_u32(&f, bytes_equal ? 1u : 0u);
    fmt_str(&f, " steps ");
    fmt_u32(&f, FC_STEPS);
    fmt_str(&f, " mismatches ");
    fmt_u32(&f, mismatches);
    hal_log(line);
    log_kv("flash constants: dpc_constants_t bytes (flash) ", static_cast<uint32_t>(sizeof(dpc_constants_t)));
    log_kv("flash constants: dpc_state_t bytes (RAM) ", static_cast<uint32_t>(sizeof(dpc_state_t)));
    log_kv("flash constants: dpc_t bytes (RAM, for comparison) ", static_cast<uint32_t>(sizeof(dpc_t)));
    return in_flash && bytes_equal && mismatches == 0 ? 0 : 1;
}
