/* TIMER0, the CMSDK APB timer (see cmsdk_timer.h; ARM DDI 0479 "Cortex-M System Design
 * Kit", APB timer). */
#include "hal_mps2/cmsdk_timer.h"

#include "hal_mps2/cortex_m.h"

#define TIMER_CTRL(base) CM_REG((base) + 0x00u)
#define TIMER_VALUE(base) CM_REG((base) + 0x04u)
#define TIMER_RELOAD(base) CM_REG((base) + 0x08u)
#define TIMER_INTCLEAR(base) CM_REG((base) + 0x0Cu)
#define TIMER0_BASE 0x40000000u
#define TIMER1_BASE 0x40001000u
#define TIMER0_CTRL TIMER_CTRL(TIMER0_BASE)
#define TIMER0_VALUE TIMER_VALUE(TIMER0_BASE)
#define TIMER0_INTCLEAR TIMER_INTCLEAR(TIMER0_BASE)
#define TIMER_CTRL_ENABLE (1u << 0)
#define TIMER_CTRL_IRQ_ENABLE (1u << 3)
#define TIMER0_IRQ 8u

/* The counter runs RELOAD, ..., 1, 0 and then reloads: RELOAD + 1 ticks a period. */
static uint32_t s_period_ticks;

/* Loads a stopped timer: its first tick after `first_ticks`, then every `period_ticks`. */
static void timer_load(uint32_t base, uint32_t period_ticks, uint32_t first_ticks)
{
    TIMER_CTRL(base) = 0u;
    TIMER_INTCLEAR(base) = 1u;
    TIMER_RELOAD(base) = period_ticks - 1u;
    TIMER_VALUE(base) = first_ticks - 1u;
}

void hal_mps2_timer0_start(uint32_t period_ticks)
{
    s_period_ticks = period_ticks;
    timer_load(TIMER0_BASE, period_ticks, period_ticks);
    /* The emulator's companion: TIMER1 with the same period, one tick behind TIMER0, and
     * no interrupt. Under -icount sleep=off QEMU 7.2 lets a WFI sleep through a tick when
     * no other timer event follows it before the next one (measured: every period came two
     * apart); TIMER1's event one tick later ends the warp there, and the core takes TIMER0's
     * interrupt at its tick. On silicon it is a timer counting unseen. */
    timer_load(TIMER1_BASE, period_ticks, period_ticks + 1u);
    CM_NVIC_ICPR0 = 1u << TIMER0_IRQ;
    CM_NVIC_ISER0 = 1u << TIMER0_IRQ;
    TIMER_CTRL(TIMER1_BASE) = TIMER_CTRL_ENABLE;
    TIMER0_CTRL = TIMER_CTRL_ENABLE | TIMER_CTRL_IRQ_ENABLE;
}

void hal_mps2_timer0_stop(void)
{
    TIMER_CTRL(TIMER1_BASE) = 0u;
    TIMER0_CTRL = 0u;
    CM_NVIC_ICER0 = 1u << TIMER0_IRQ;
    TIMER0_INTCLEAR = 1u;
    CM_NVIC_ICPR0 = 1u << TIMER0_IRQ;
}

uint32_t hal_mps2_timer0_ticks_since_tick(void)
{
    const uint32_t value = TIMER0_VALUE;
    /* 0 is the tick itself; after it the counter stands at RELOAD = period - 1. */
    return value == 0u ? 0u : s_period_ticks - value;
}

void hal_mps2_timer0_clear(void)
{
    TIMER0_INTCLEAR = 1u;
}
