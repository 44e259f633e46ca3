/* Compiled (C99, -pedantic -Werror) with a header dpc_design wrote, linked with libdpc:
 * dpc_init accepts the header's configuration and the controller steps. With the argument
 * "paper" the configuration must also be dpc_config_paper()'s, bit for bit, in every field
 * but the input limits (the header's +-FLT_MAX for none) and max_dropouts (the study's). */
#include <stdio.h>
#include <string.h>

#include "dpc/dpc.h"
#include "design.h"

static dpc_t controller;

static int same_floats(const float *a, const float *b, size_t n, const char *what) {
    if (memcmp(a, b, n * sizeof(float)) == 0) return 1;
    printf("%s differs from dpc_config_paper()\n", what);
    return 0;
}

int main(int argc, char **argv) {
    const dpc_status_t st = dpc_init(&controller, &dpc_design_config);
    float x[6] = {0.01f, 0, 0, 0, 0, 0}, x_ref[6] = {0}, u[3];
    if (st != DPC_OK) {
        printf("dpc_init: %s\n", dpc_status_str(st));
        return 1;
    }
    if (dpc_step(&controller, x, x_ref, NULL, u) != DPC_OK) {
        printf("dpc_step failed\n");
        return 1;
    }
    if (argc > 1 && strcmp(argv[1], "paper") == 0) {
        dpc_config_t paper;
        const dpc_config_t *c = &dpc_design_config;
        int same = 1;
        dpc_config_paper(&paper);
        same &= same_floats(&c->T, &paper.T, 1, "T");
        same &= same_floats(c->A, paper.A, 36, "A");
        same &= same_floats(c->B, paper.B, 18, "B");
        same &= same_floats(c->K, paper.K, 18, "K");
        same &= same_floats(c->L, paper.L, 18, "L");
        same &= same_floats(c->Md, paper.Md, 3, "Md");
        same &= same_floats(&c->omega0, &paper.omega0, 1, "omega0");
        same &= same_floats(&c->filter_pole, &paper.filter_pole, 1, "filter_pole");
        if (c->delay_steps != paper.delay_steps || c->predictor_order != paper.predictor_order || c->mode != paper.mode) {
            printf("h, r or the mode differs from dpc_config_paper()\n");
            same = 0;
        }
        if (!same) return 1;
    }
    printf("header accepted by dpc_init\n");
    return 0;
}
