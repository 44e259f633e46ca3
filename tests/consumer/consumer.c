/* A downstream firmware project: only dpc/dpc.h and libdpc.a, found through the installed
 * CMake package. */
#include <stdio.h>

#include "dpc/dpc.h"

static dpc_t controller; /* static storage */

static int run(void) {
    dpc_config_t cfg;
    const float x[DPC_NX] = {0.01f, -0.02f, 0.03f, 0.0f, 0.0f, 0.0f};
    const float x_ref[DPC_NX] = {0};
    float u[DPC_NU];
    int k;
    dpc_config_paper(&cfg);
    if (dpc_init(&controller, &cfg) != DPC_OK) return 1;
    for (k = 0; k < 100; ++k)
        if (dpc_step(&controller, x, x_ref, NULL, u) != DPC_OK) return 2;
    return (u[2] < -4.0f && u[2] > -6.0f) ? 0 : 3; /* trim -Md = -4.76 N plus a correction */
}

#if defined(CONSUMER_BARE_METAL)
void consumer_entry(void);
void consumer_entry(void) {
    volatile int status = run();
    (void)status;
    for (;;) {
    }
}
#else
int main(void) {
    const int status = run();
    printf("consumer: dpc %s, sizeof(dpc_t) = %u, status %d\n", dpc_status_str(DPC_OK), (unsigned)sizeof(dpc_t),
           status);
    return status;
}
#endif
