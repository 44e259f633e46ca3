/*
 * Smoke image: libdpc's C API on the target. Configures the paper's controller, runs
 * 1000 steps on a fixed state, prints the final command (exact bits and decimal) and the
 * cost per step from hal_cycle_counter(). Exit status 0 iff every call succeeded.
 */
#include <stddef.h>
#include <stdint.h>

#include "board/board.h"
#include "dpc/dpc.h"
#include "hal/hal.h"
#include "hal/fmt.h"

#define SMOKE_STEPS 1000u

/* Static: a dpc_t is several KB, meant for static storage, not for the stack. */
static dpc_t s_controller;
static dpc_config_t s_config;

static void log_status(const char *what, dpc_status_t status)
{
    char line[128];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, what);
    fmt_str(&f, ": ");
    fmt_i32(&f, (int32_t)status);
    fmt_str(&f, " (");
    fmt_str(&f, dpc_status_str(status));
    fmt_str(&f, ")");
    hal_log(line);
}

/* "label[i] = <8 hex digits> = <9 significant digits>", one line per element. */
static void log_vector(const char *label, const float *v, uint32_t n)
{
    for (uint32_t i = 0; i < n; ++i) {
        char line[96];
        fmt_t f;
        fmt_init(&f, line, sizeof line);
        fmt_str(&f, label);
        fmt_char(&f, '[');
        fmt_u32(&f, i);
        fmt_str(&f, "] = 0x");
        fmt_f32_bits(&f, v[i]);
        fmt_str(&f, " = ");
        fmt_f32(&f, v[i]);
        hal_log(line);
    }
}

/* "label: value unit". */
static void log_u32(const char *label, uint32_t value, const char *unit)
{
    char line[128];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, label);
    fmt_str(&f, ": ");
    fmt_u32(&f, value);
    fmt_char(&f, ' ');
    fmt_str(&f, unit);
    hal_log(line);
}

int main(void)
{
    hal_log("dpc smoke: libdpc " DPC_BOARD_NAME ", C API, paper configuration");

    dpc_config_paper(&s_config);
    board_stack_paint();
    const dpc_status_t init = dpc_init(&s_controller, &s_config);
    const uint32_t init_stack = board_stack_high_water_bytes();
    log_status("dpc_init", init);
    if (init != DPC_OK) return 1;

    const float x[DPC_NX] = {0.01f, 0.02f, 0.03f, 0.04f, 0.05f, 0.06f};
    const float x_ref[DPC_NX] = {0};
    float u[DPC_NU] = {0};
    uint32_t failures = 0;

    board_stack_paint();
    const uint32_t t0 = hal_cycle_counter();
    for (uint32_t k = 0; k < SMOKE_STEPS; ++k) {
        if (dpc_step(&s_controller, x, x_ref, NULL, u) != DPC_OK) ++failures;
    }
    const uint32_t t1 = hal_cycle_counter();
    const uint32_t step_stack = board_stack_high_water_bytes();

    log_u32("dpc_step failures", failures, "of 1000");
    log_vector("u", u, DPC_NU);

    const uint32_t total = t1 - t0; /* modulo 2^32: right across a counter wrap */
    log_u32("dpc_step x1000", total, hal_cycle_unit());
    char line[128];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "per dpc_step (loop overhead included): ");
    fmt_u32(&f, total / SMOKE_STEPS);
    fmt_char(&f, '.');
    fmt_u32_width(&f, total % SMOKE_STEPS, 3);
    fmt_char(&f, ' ');
    fmt_str(&f, hal_cycle_unit());
    hal_log(line);

    log_u32("sizeof(dpc_t)", (uint32_t)sizeof(dpc_t), "bytes");
    log_u32("dpc_storage_size()", (uint32_t)dpc_storage_size(), "bytes");
    log_u32("stack high-water, dpc_init", init_stack, "bytes");
    log_u32("stack high-water, dpc_step loop", step_stack, "bytes");
    log_u32("stack size", board_stack_size_bytes(), "bytes");

    if (failures != 0) return 1;
    hal_log("dpc smoke: done");
    return 0;
}
