/*
 * Faults on purpose, to prove that a fault ends in the board's report and a nonzero exit
 * status (BOARD_EXIT_FAULT) rather than a hung emulator. Built once per FAULT_KIND:
 *   FAULT_DIV0      integer division by zero with CCR.DIV_0_TRP set: UsageFault DIVBYZERO
 *   FAULT_BAD_CALL  a call through a pointer without the Thumb bit: UsageFault INVSTATE
 */
#include <stdint.h>

#include "hal/hal.h"
#include "hal_mps2/cortex_m.h"

#define FAULT_DIV0 1
#define FAULT_BAD_CALL 2

#ifndef FAULT_KIND
#error "define FAULT_KIND as FAULT_DIV0 or FAULT_BAD_CALL"
#endif

int main(void)
{
#if FAULT_KIND == FAULT_DIV0
    hal_log("fault image: integer division by zero with DIV_0_TRP set");
    CM_SCB_CCR |= CM_CCR_DIV_0_TRP;
    CM_DSB_ISB();
    /* volatile: the compiler must neither fold the division nor drop it. */
    volatile int32_t numerator = 1;
    volatile int32_t denominator = 0;
    /* cppcheck-suppress zerodiv ; the fault this image exists to take */
    volatile int32_t quotient = numerator / denominator;
    (void)quotient;
#elif FAULT_KIND == FAULT_BAD_CALL
    hal_log("fault image: call through an invalid function pointer (0x100, no Thumb bit)");
    void (*volatile target)(void) = (void (*)(void))(uintptr_t)0x100u;
    target();
#else
#error "unknown FAULT_KIND"
#endif
    hal_log("ERROR: no fault was taken");
    return 1;
}
