/*
 * Where an object was placed: the linker script puts code, read-only data and the initial
 * values of .data in the CODE region (flash on a real board), .data's initial values last.
 */
#include <stdint.h>

#include "board/board.h"

extern const char __data_load[];

int board_in_code_region(const void *p)
{
    return (uintptr_t)p < (uintptr_t)__data_load;
}
