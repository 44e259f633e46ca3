/*
 * newlib's exits, replaced so that every way out ends the emulation through semihosting
 * and nothing reaches the heap:
 *   _exit          libnosys's spins forever (a hung QEMU);
 *   abort          newlib's goes through raise(), whose signal table is heap-allocated;
 *   __assert_func  assert() without NDEBUG (Debug builds, eigen_assert): newlib's prints
 *                  with fiprintf, which links stdio and malloc.
 */
#include "board/board.h"
#include "hal/hal.h"
#include "hal/fmt.h"

/* Declared here, not via <unistd.h>/<stdlib.h>/<assert.h>: hal_exit() is not marked
 * noreturn, so newlib's noreturn prototypes would not match these bodies. */
void _exit(int status);
void abort(void);
void __assert_func(const char *file, int line, const char *function, const char *expression);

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

void __assert_func(const char *file, int line, const char *function, const char *expression)
{
    char text[160];
    fmt_t f;
    fmt_init(&f, text, sizeof text);
    fmt_str(&f, "assertion failed: ");
    fmt_str(&f, expression != 0 ? expression : "?");
    fmt_str(&f, " (");
    fmt_str(&f, file != 0 ? file : "?");
    fmt_char(&f, ':');
    fmt_i32(&f, (int32_t)line);
    if (function != 0) {
        fmt_str(&f, ", ");
        fmt_str(&f, function);
    }
    fmt_char(&f, ')');
    hal_log(text);
    hal_exit(BOARD_EXIT_ABORT);
    for (;;) {
    }
}
