/* The C API used from C99, as firmware does: proves dpc.h is plain C and exercises the
 * arguments only C can pass, such as any int in an enum. */
#include "c_api_from_c.h"

#include "dpc/dpc.h"

const char *status_str_from_int(int code) { return dpc_status_str((dpc_status_t)code); }

const char *mode_str_from_int(int mode) { return dpc_mode_str((dpc_mode_t)mode); }

int init_paper_with_mode(int mode) {
    static dpc_t ctl; /* static storage, as in firmware */
    dpc_config_t cfg;
    dpc_config_paper(&cfg);
    cfg.mode = (dpc_mode_t)mode;
    return (int)dpc_init(&ctl, &cfg);
}

int run_paper_steps_from_c(int steps, float u_last[3]) {
    static dpc_t ctl;
    dpc_config_t cfg;
    const float x[DPC_NX] = {0.01f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
    const float x_ref[DPC_NX] = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
    int k;
    dpc_status_t s;
    dpc_config_paper(&cfg);
    s = dpc_init(&ctl, &cfg);
    for (k = 0; k < steps && s == DPC_OK; ++k) s = dpc_step(&ctl, x, x_ref, NULL, u_last);
    return (int)s;
}
