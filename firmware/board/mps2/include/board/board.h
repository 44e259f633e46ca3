/*
 * Board support for QEMU's mps2 boards (mps2-an500 Cortex-M7, mps2-an386 Cortex-M4):
 * what startup, fault handling and the stack measurement expose to applications. C99.
 *
 * Before main() the reset handler has enabled the FPU and the MemManage, BusFault and
 * UsageFault handlers, initialised .data/.bss, painted the stack, started the cycle
 * counter and run the static constructors. main()'s return value becomes QEMU's exit
 * status.
 */
#ifndef BOARD_BOARD_H
#define BOARD_BOARD_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Exit status of an image that took a fault or an unexpected exception. */
#define BOARD_EXIT_FAULT 3
/** Exit status of an image that called abort() or failed an assert(). */
#define BOARD_EXIT_ABORT 4

/** Fills the unused stack below the caller with a pattern (call before the code to
 *  measure; the reset handler does it once before main). */
void board_stack_paint(void);

/** Bytes of stack used since the last paint: from the top down to the deepest word that
 *  no longer holds the pattern (interrupt frames included). */
uint32_t board_stack_high_water_bytes(void);

/** Size of the stack region in bytes (linker script; CMake option MPS2_STACK_SIZE). */
uint32_t board_stack_size_bytes(void);

/** Nonzero if p lies in the code region, flash on a real board: where the linker puts code,
 *  const data and .data's initial values (everything below the load address of .data). */
int board_in_code_region(const void *p);

/** Common entry of every fault and unexpected exception: prints the fault registers and
 *  the stacked frame via semihosting and exits with BOARD_EXIT_FAULT. */
void board_exception_report(const uint32_t *frame, uint32_t exc_return) __attribute__((noreturn));

#ifdef __cplusplus
}
#endif

#endif /* BOARD_BOARD_H */
