/*
 * The few ARMv7-M system registers the board code touches (ARMv7-M ARM, chapter B3),
 * as plain volatile addresses: no vendor CMSIS headers needed for two boards. C99.
 */
#ifndef HAL_MPS2_CORTEX_M_H
#define HAL_MPS2_CORTEX_M_H

#include <stdint.h>

#define CM_REG(addr) (*(volatile uint32_t *)(uintptr_t)(addr))

/* System control block */
#define CM_SCB_ICSR CM_REG(0xE000ED04u)  /* interrupt control and state */
#define CM_SCB_CCR CM_REG(0xE000ED14u)   /* configuration and control */
#define CM_SCB_SHCSR CM_REG(0xE000ED24u) /* system handler control and state */
#define CM_SCB_CFSR CM_REG(0xE000ED28u)  /* configurable fault status (MMFSR|BFSR|UFSR) */
#define CM_SCB_HFSR CM_REG(0xE000ED2Cu)  /* hard fault status */
#define CM_SCB_MMFAR CM_REG(0xE000ED34u) /* MemManage fault address */
#define CM_SCB_BFAR CM_REG(0xE000ED38u)  /* BusFault address */
#define CM_SCB_CPACR CM_REG(0xE000ED88u) /* coprocessor access control */

#define CM_ICSR_PENDSTSET (1u << 26)      /* SysTick exception is pending */
#define CM_ICSR_PENDSTCLR (1u << 25)      /* clears a pending SysTick exception */
#define CM_CCR_DIV_0_TRP (1u << 4)        /* integer divide by zero faults */
#define CM_SHCSR_MEMFAULTENA (1u << 16)   /* MemManage handler instead of HardFault */
#define CM_SHCSR_BUSFAULTENA (1u << 17)   /* BusFault handler instead of HardFault */
#define CM_SHCSR_USGFAULTENA (1u << 18)   /* UsageFault handler instead of HardFault */
#define CM_CPACR_CP10_CP11_FULL (0xFu << 20) /* FPU (CP10, CP11) usable at any privilege */

/* NVIC: external interrupts 0..31 */
#define CM_NVIC_ISER0 CM_REG(0xE000E100u) /* set-enable */
#define CM_NVIC_ICER0 CM_REG(0xE000E180u) /* clear-enable */
#define CM_NVIC_ICPR0 CM_REG(0xE000E280u) /* clear-pending */

/* SysTick: 24-bit down counter */
#define CM_SYST_CSR CM_REG(0xE000E010u) /* control and status */
#define CM_SYST_RVR CM_REG(0xE000E014u) /* reload value */
#define CM_SYST_CVR CM_REG(0xE000E018u) /* current value (any write clears it) */

#define CM_SYST_CSR_ENABLE (1u << 0)
#define CM_SYST_CSR_TICKINT (1u << 1)   /* raise the SysTick exception on 1 -> 0 */
#define CM_SYST_CSR_CLKSOURCE (1u << 2) /* 1: processor clock, 0: external reference */
#define CM_SYST_MAX_RELOAD 0x00FFFFFFu

/* Debug and trace: DWT cycle counter (not modelled by QEMU: reads as 0 there) */
#define CM_DEMCR CM_REG(0xE000EDFCu)    /* debug exception and monitor control */
#define CM_DWT_CTRL CM_REG(0xE0001000u)
#define CM_DWT_CYCCNT CM_REG(0xE0001004u)
#define CM_DWT_LAR CM_REG(0xE0001FB0u)  /* lock access (CoreSight), present on the M7 */

#define CM_DEMCR_TRCENA (1u << 24)      /* powers DWT and ITM */
#define CM_DWT_CTRL_CYCCNTENA (1u << 0)
#define CM_DWT_LAR_UNLOCK 0xC5ACCE55u

/* Data and instruction barriers: after CPACR or other system-register writes that must
 * take effect before the next instruction. */
#define CM_DSB_ISB() __asm__ volatile("dsb sy\n\tisb sy" ::: "memory")

#endif /* HAL_MPS2_CORTEX_M_H */
