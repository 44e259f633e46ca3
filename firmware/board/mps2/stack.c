/*
 * Stack high-water mark by painting: fill the free stack with a pattern, run the code,
 * then find the deepest word that changed. Exact for what ran (interrupt frames
 * included), unlike a static estimate; -fstack-usage gives the per-function view.
 */
#include <stdint.h>

#include "board/board.h"

extern uint32_t __stack_bottom[], __stack_top[];

/* Unlikely as data or as an address in this memory map. */
#define BOARD_STACK_PATTERN 0xA5C3A5C3u

__attribute__((noinline)) void board_stack_paint(void)
{
    uintptr_t sp = 0u;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    /* Only below our own frame; volatile so the loop stays a loop (no memset). */
    for (volatile uint32_t *p = __stack_bottom; (uintptr_t)p < sp; ++p) *p = BOARD_STACK_PATTERN;
}

uint32_t board_stack_high_water_bytes(void)
{
    const volatile uint32_t *p = __stack_bottom;
    /* Both bound the linker script's stack region: comparable by construction. */
    /* cppcheck-suppress comparePointers */
    while (p < __stack_top && *p == BOARD_STACK_PATTERN) ++p;
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)p);
}

uint32_t board_stack_size_bytes(void)
{
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)__stack_bottom);
}
