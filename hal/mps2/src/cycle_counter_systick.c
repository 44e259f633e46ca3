/* hal_cycle_counter() from SysTick (the default; see cycle_counter.h). */
#include "hal_mps2/cycle_counter.h"

#if !defined(HAL_MPS2_USE_DWT)

#include "hal/hal.h"
#include "hal_mps2/cortex_m.h"

/* Completed 2^24-tick periods of the down counter. */
static volatile uint32_t s_wraps;

void SysTick_Handler(void)
{
    s_wraps = s_wraps + 1u;
}

void hal_mps2_cycle_counter_start(void)
{
    CM_SYST_CSR = 0u;
    CM_SYST_RVR = CM_SYST_MAX_RELOAD; /* period 2^24 ticks: as few interrupts as possible */
    CM_SYST_CVR = 0u;                 /* reloads on the next tick */
    s_wraps = 0u;
    CM_SYST_CSR = CM_SYST_CSR_CLKSOURCE | CM_SYST_CSR_TICKINT | CM_SYST_CSR_ENABLE;
}

uint32_t hal_mps2_systick_ticks(void)
{
    /* The wrap count and the down counter cannot be read together. Retry if the handler
     * ran in between; if a wrap is pending but not yet handled (QEMU delivers interrupts
     * only between translation blocks; or interrupts are masked), count it ourselves and
     * re-read the counter so that it is surely a post-wrap value. */
    uint32_t wraps = 0u;
    uint32_t value = 0u;
    uint32_t pending = 0u;
    do {
        wraps = s_wraps;
        value = CM_SYST_CVR;
        pending = CM_SCB_ICSR & CM_ICSR_PENDSTSET;
        if (pending != 0u) value = CM_SYST_CVR;
    } while (wraps != s_wraps);
    if (pending != 0u) wraps += 1u;
    /* A period runs 0xFFFFFF down to 0; the exception pends on 1 -> 0 and the reload
     * follows one tick later, so 0 is the last tick of the period that `wraps` already
     * counts as complete. 0 is also the state after start, before the first load (which
     * does not pend). Reading 0 as 2^24 puts both one tick before the next period. */
    const uint32_t below_reload = value == 0u ? CM_SYST_MAX_RELOAD + 1u : value;
    /* Modulo 2^32 on purpose: differences stay right across the wrap. */
    return (wraps << 24) + (CM_SYST_MAX_RELOAD - below_reload);
}

uint32_t hal_cycle_counter(void)
{
    /* Still exact modulo 2^32 when taking differences: (a - b) * 40 = a * 40 - b * 40. */
    return hal_mps2_systick_ticks() * HAL_MPS2_INSTRUCTIONS_PER_TICK;
}

const char *hal_cycle_unit(void)
{
    return "instructions (x40 resolution, QEMU -icount shift=0)";
}

#endif /* !HAL_MPS2_USE_DWT */
