/*
 * A failing assert() must end in the board's report and BOARD_EXIT_ABORT, heap-free:
 * newlib's own __assert_func prints with fiprintf (stdio, malloc). NDEBUG is undefined
 * here so that the assert is live in every build type, as in a Debug build of libdpc.
 */
#undef NDEBUG
#include <assert.h>

#include "hal/hal.h"

int main(void)
{
    hal_log("assert image: a failing assert()");
    volatile int zero = 0;
    assert(zero == 1);
    hal_log("ERROR: the assert did not stop the image");
    return 1;
}
