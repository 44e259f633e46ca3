/* Test-only entry points implemented in C99 (c_api_from_c.c). */
#ifndef DPC_TESTS_C_API_FROM_C_H
#define DPC_TESTS_C_API_FROM_C_H

#ifdef __cplusplus
extern "C" {
#endif

const char *status_str_from_int(int code);
const char *mode_str_from_int(int mode);
int init_paper_with_mode(int mode);
int run_paper_steps_from_c(int steps, float u_last[3]);

#ifdef __cplusplus
}
#endif

#endif
