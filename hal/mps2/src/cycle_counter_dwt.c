/* hal_cycle_counter() from the DWT cycle counter (-DHAL_MPS2_USE_DWT; for silicon). */
#include "hal_mps2/cycle_counter.h"

#if defined(HAL_MPS2_USE_DWT)

#include "hal/hal.h"
#include "hal_mps2/cortex_m.h"

void hal_mps2_cycle_counter_start(void)
{
    CM_DEMCR |= CM_DEMCR_TRCENA;    /* the DWT is unpowered until trace is enabled */
    CM_DWT_LAR = CM_DWT_LAR_UNLOCK; /* M7: DWT registers ignore writes while locked */
    CM_DWT_CYCCNT = 0u;
    CM_DWT_CTRL |= CM_DWT_CTRL_CYCCNTENA;
}

uint32_t hal_cycle_counter(void)
{
    return CM_DWT_CYCCNT;
}

const char *hal_cycle_unit(void)
{
    return "cycles (DWT CYCCNT)";
}

#endif /* HAL_MPS2_USE_DWT */
