/*
 * Switch-cost image: what a design switch costs on the target (docs/switching.md). The
 * paper's controller runs 200 steps; then dpc_switch_config to a variant (K x 1.2, the
 * robustness filter at 0.5, predictor order 1) and back, each timed with hal_cycle_counter()
 * and with the stack painted; the same for dpc_state_switch between two constants objects,
 * and for dpc_step and dpc_init for scale. Exit status 0 iff every call succeeded.
 */
#include <stdint.h>

#include "board/board.h"
#include "dpc/dpc.h"
#include "hal/fmt.h"
#include "hal/hal.h"

/* Static: the controller, constants and state are meant for static storage. */
static dpc_t s_controller;
static dpc_constants_t s_constants[2];
static dpc_state_t s_state;
static dpc_config_t s_config[2];

static uint32_t s_failures;

/* "label: <cost> <unit>, stack <bytes> B". */
static void log_cost(const char *label, uint32_t cost, uint32_t stack)
{
    char line[128];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, label);
    fmt_str(&f, ": ");
    fmt_u32(&f, cost);
    fmt_char(&f, ' ');
    fmt_str(&f, hal_cycle_unit());
    fmt_str(&f, ", stack ");
    fmt_u32(&f, stack);
    fmt_str(&f, " B");
    hal_log(line);
}

static void expect(dpc_status_t status)
{
    if (status != DPC_OK) ++s_failures;
}

static void steps(uint32_t n)
{
    const float x_ref[DPC_NX] = {0};
    float x[DPC_NX], u[DPC_NU];
    for (uint32_t k = 0; k < n; ++k) {
        for (int i = 0; i < DPC_NX; ++i) x[i] = 0.001f * (float)((k + (uint32_t)i) % 17u);
        expect(dpc_step(&s_controller, x, x_ref, NULL, u));
        expect(dpc_state_step(&s_constants[0], &s_state, x, x_ref, NULL, u));
    }
}

int main(void)
{
    hal_log("dpc switch cost: libdpc " DPC_BOARD_NAME ", C API, paper configuration and a variant");
    dpc_config_paper(&s_config[0]);
    s_config[1] = s_config[0];
    for (int i = 0; i < 18; ++i) s_config[1].K[i] *= 1.2f;
    s_config[1].filter_pole = 0.5f;
    s_config[1].predictor_order = 1;

    board_stack_paint();
    uint32_t t0 = hal_cycle_counter();
    expect(dpc_init(&s_controller, &s_config[0]));
    uint32_t t1 = hal_cycle_counter();
    log_cost("dpc_init", t1 - t0, board_stack_high_water_bytes());
    expect(dpc_constants_init(&s_constants[0], &s_config[0]));
    expect(dpc_constants_init(&s_constants[1], &s_config[1]));
    expect(dpc_state_reset(&s_state, &s_constants[0]));
    steps(199);

    const float x[DPC_NX] = {0.01f, 0.02f, 0.03f, 0.04f, 0.05f, 0.06f}, x_ref[DPC_NX] = {0};
    float u[DPC_NU];
    board_stack_paint();
    t0 = hal_cycle_counter();
    expect(dpc_step(&s_controller, x, x_ref, NULL, u));
    t1 = hal_cycle_counter();
    log_cost("dpc_step", t1 - t0, board_stack_high_water_bytes());

    for (int pass = 0; pass < 2; ++pass) {
        board_stack_paint();
        t0 = hal_cycle_counter();
        expect(dpc_switch_config(&s_controller, &s_config[1 - pass]));
        t1 = hal_cycle_counter();
        log_cost(pass == 0 ? "dpc_switch_config, paper -> variant" : "dpc_switch_config, variant -> paper", t1 - t0,
                 board_stack_high_water_bytes());
    }
    board_stack_paint();
    t0 = hal_cycle_counter();
    expect(dpc_state_switch(&s_state, &s_constants[0], &s_constants[1]));
    t1 = hal_cycle_counter();
    log_cost("dpc_state_switch, paper -> variant", t1 - t0, board_stack_high_water_bytes());

    if (s_failures != 0) {
        hal_log("dpc switch cost: a call failed");
        return 1;
    }
    hal_log("dpc switch cost: done");
    return 0;
}
