/*
 * The two newlib exits, replaced: libnosys's _exit spins forever (a hung QEMU), and
 * newlib's abort() goes through raise(), whose signal table is allocated on the heap.
 * Both end the emulation through semihosting instead.
 */
#include "board/board.h"
#include "hal/hal.h"

/* Declared here, not via <unistd.h>/<stdlib.h>: hal_exit() is not marked noreturn. */
void _exit(int status);
void abort(void);

void _exit(int status)
{
    hal_exit(status);
    for (;;) {
    }
}

void abort(void)
{
    hal_log("abort() called");
    hal_exit(BOARD_EXIT_ABORT);
    for (;;) {
    }
}
