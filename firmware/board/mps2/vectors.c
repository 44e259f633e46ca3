/*
 * The vector table, placed at 0x0 by the linker script (VTOR resets to 0 on mps2), and
 * the common entry for every exception nobody else handles.
 */
#include <stdint.h>

#include "board/board.h"

void Reset_Handler(void);
void board_exception_entry(void);

/* Weak: an application or HAL may define its own handler; the rest report and exit.
 * SysTick_Handler comes from hal_mps2's cycle counter. */
#define BOARD_WEAK_ALIAS __attribute__((weak, alias("board_exception_entry")))
void NMI_Handler(void) BOARD_WEAK_ALIAS;
void HardFault_Handler(void) BOARD_WEAK_ALIAS;
void MemManage_Handler(void) BOARD_WEAK_ALIAS;
void BusFault_Handler(void) BOARD_WEAK_ALIAS;
void UsageFault_Handler(void) BOARD_WEAK_ALIAS;
void SVC_Handler(void) BOARD_WEAK_ALIAS;
void DebugMon_Handler(void) BOARD_WEAK_ALIAS;
void PendSV_Handler(void) BOARD_WEAK_ALIAS;
void SysTick_Handler(void) BOARD_WEAK_ALIAS;
void Irq_Handler(void) BOARD_WEAK_ALIAS;
void CMSDK_TIMER0_Handler(void) BOARD_WEAK_ALIAS;

/* The report runs on a stack of its own: the faulting one may be overflowed or corrupt,
 * and the report never returns to it. */
#define BOARD_FAULT_STACK_BYTES 1024
#define BOARD_STR(x) #x
#define BOARD_XSTR(x) BOARD_STR(x)
__attribute__((used, aligned(8))) uint8_t board_fault_stack[BOARD_FAULT_STACK_BYTES];

/* Hands the stacked exception frame (from MSP or PSP, per EXC_RETURN bit 2) and
 * EXC_RETURN to the C report, on the fault stack. Naked: no prologue may touch the stack
 * that faulted. */
__attribute__((naked)) void board_exception_entry(void)
{
    __asm__ volatile(
        "tst lr, #4\n\t"
        "ite eq\n\t"
        "mrseq r0, msp\n\t"
        "mrsne r0, psp\n\t"
        "mov r1, lr\n\t"
        "movw r2, #:lower16:board_fault_stack + " BOARD_XSTR(BOARD_FAULT_STACK_BYTES) "\n\t"
        "movt r2, #:upper16:board_fault_stack + " BOARD_XSTR(BOARD_FAULT_STACK_BYTES) "\n\t"
        "mov sp, r2\n\t"
        "b board_exception_report\n\t");
}

/* The linker script's initial main stack pointer (top of the stack region). */
extern char __stack_top[];

/* Entry 0 is a data address, the others are code: a union keeps both types honest. */
typedef union {
    void (*handler)(void);
    void *stack_top;
} board_vector_t;

/* 16 system entries, then the 32 external interrupts QEMU's mps2 NVIC has. Only TIMER0's
 * (8) is ever enabled, by the timed images; a stray one lands in the report rather than
 * in garbage. */
#define IRQ4 {Irq_Handler}, {Irq_Handler}, {Irq_Handler}, {Irq_Handler}
#define IRQ32 IRQ4, IRQ4, {CMSDK_TIMER0_Handler}, {Irq_Handler}, {Irq_Handler}, {Irq_Handler}, IRQ4, IRQ4, IRQ4, IRQ4, IRQ4

__attribute__((section(".isr_vector"), used)) const board_vector_t board_vectors[16 + 32] = {
    {.stack_top = __stack_top},
    {Reset_Handler},
    {NMI_Handler},
    {HardFault_Handler},
    {MemManage_Handler},
    {BusFault_Handler},
    {UsageFault_Handler},
    {0}, {0}, {0}, {0}, /* reserved */
    {SVC_Handler},
    {DebugMon_Handler},
    {0}, /* reserved */
    {PendSV_Handler},
    {SysTick_Handler},
    IRQ32,
};
