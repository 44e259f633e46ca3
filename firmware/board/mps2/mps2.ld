/*
 * Memory layout for QEMU's mps2-an500 (Cortex-M7) and mps2-an386 (Cortex-M4): both have
 * 4 MiB of SSRAM at 0x00000000 and 4 MiB at 0x20000000 ("info mtree").
 *
 *   CODE  0x00000000  vector table (VTOR resets to 0), code, read-only data, the
 *                     constructor tables and the initial image of .data
 *   RAM   0x20000000  stack (lowest), .data, .bss; no heap region at all
 *
 * The stack sits at the bottom of RAM and grows down, so an overflow leaves RAM instead
 * of overwriting .data/.bss. (On QEMU's mps2 the space below 0x20000000 is a reserved
 * region that ignores writes and reads as 0: an overflow shows as a high-water mark equal
 * to the stack size, and usually as a fault soon after, from a zero return address.)
 * Its size: -Wl,--defsym=__stack_size=N (CMake option MPS2_STACK_SIZE), default 16 KiB.
 * There is deliberately no `end` symbol: newlib's _sbrk cannot link against this script.
 */
MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)

__stack_size = DEFINED(__stack_size) ? __stack_size : 16K;
ASSERT(__stack_size % 8 == 0, "__stack_size must be a multiple of 8 (AAPCS stack alignment)")

SECTIONS
{
    .text :
    {
        KEEP(*(.isr_vector))
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > CODE

    /* C++ unwind tables (only cantunwind stubs with -fno-exceptions, and from libgcc). */
    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
    .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > CODE

    /* Static constructors, run by the reset handler (-nostartfiles: no crt0/_init). */
    .preinit_array : ALIGN(4)
    {
        __preinit_array_start = .;
        KEEP(*(.preinit_array))
        __preinit_array_end = .;
    } > CODE
    .init_array : ALIGN(4)
    {
        __init_array_start = .;
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        __init_array_end = .;
    } > CODE
    /* Destructors are never run (the image ends by a semihosting exit). */
    .fini_array : ALIGN(4) { *(SORT(.fini_array.*)) *(.fini_array) } > CODE

    .stack (NOLOAD) : ALIGN(8)
    {
        __stack_bottom = .;
        . += __stack_size;
        __stack_top = .;
    } > RAM

    /* Runs from RAM, loaded after the code; the reset handler copies it word by word. */
    .data : ALIGN(4)
    {
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > CODE
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) : ALIGN(4)
    {
        __bss_start = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM
}
