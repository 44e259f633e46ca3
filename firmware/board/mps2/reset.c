/*
 * The reset handler: everything between power-on and main(). Compiled with
 * -fno-tree-loop-distribute-patterns so the copy loops do not become memcpy/memset calls
 * (harmless here, but startup should not depend on libc).
 */
#include <stdint.h>

#include "board/board.h"
#include "hal/hal.h"
#include "hal_mps2/cortex_m.h"
#include "hal_mps2/cycle_counter.h"

int main(void);
void Reset_Handler(void);

/* Linker-script symbols: only their addresses mean something. */
extern uint32_t __data_load[], __data_start[], __data_end[];
extern uint32_t __bss_start[], __bss_end[];
typedef void (*board_ctor_t)(void);
extern board_ctor_t __preinit_array_start[], __preinit_array_end[];
extern board_ctor_t __init_array_start[], __init_array_end[];

static void run_all(board_ctor_t *first, board_ctor_t *last)
{
    for (board_ctor_t *f = first; f < last; ++f) (*f)();
}

void Reset_Handler(void)
{
    /* First: any floating-point instruction before this is a NOCP UsageFault. */
    CM_SCB_CPACR |= CM_CPACR_CP10_CP11_FULL;
    CM_DSB_ISB();

    /* Report faults as what they are instead of all escalating to HardFault. */
    CM_SCB_SHCSR |= CM_SHCSR_MEMFAULTENA | CM_SHCSR_BUSFAULTENA | CM_SHCSR_USGFAULTENA;

    board_stack_paint();

    for (uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) *dst++ = *src++;
    /* The bounds are the linker script's, of one region: comparable by construction. */
    /* cppcheck-suppress comparePointers */
    for (uint32_t *dst = __bss_start; dst < __bss_end;) *dst++ = 0u;

    hal_mps2_cycle_counter_start();

    run_all(__preinit_array_start, __preinit_array_end);
    run_all(__init_array_start, __init_array_end);

    /* Static destructors are never run: the emulation ends here. */
    hal_exit(main());
    for (;;) {
    }
}
