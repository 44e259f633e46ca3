/*
 * The report for faults and unexpected exceptions: which exception, the fault status and
 * address registers, and the stacked frame, printed through semihosting; then a nonzero
 * exit so that a faulting test fails at once instead of hanging QEMU until a timeout.
 */
#include <stdint.h>

#include "board/board.h"
#include "hal/hal.h"
#include "hal_mps2/cortex_m.h"
#include "hal/fmt.h"

extern uint32_t __stack_bottom[], __stack_top[];

static const char *exception_name(uint32_t number)
{
    switch (number) {
    case 2: return "NMI";
    case 3: return "HardFault";
    case 4: return "MemManage";
    case 5: return "BusFault";
    case 6: return "UsageFault";
    case 11: return "SVCall";
    case 12: return "DebugMonitor";
    case 14: return "PendSV";
    case 15: return "SysTick";
    default: return number >= 16 ? "IRQ" : "reserved exception";
    }
}

/* CFSR bit names (ARMv7-M ARM B3.2.15), so the report reads without the manual. */
static const char *const cfsr_bits[32] = {
    "IACCVIOL", "DACCVIOL", 0, "MUNSTKERR", "MSTKERR", "MLSPERR", 0, "MMARVALID",
    "IBUSERR", "PRECISERR", "IMPRECISERR", "UNSTKERR", "STKERR", "LSPERR", 0, "BFARVALID",
    "UNDEFINSTR", "INVSTATE", "INVPC", "NOCP", 0, 0, 0, 0,
    "UNALIGNED", "DIVBYZERO", 0, 0, 0, 0, 0, 0,
};

static void field(fmt_t *f, const char *name, uint32_t value)
{
    fmt_str(f, name);
    fmt_str(f, "=0x");
    fmt_hex32(f, value);
}

/* The frame is only read where a stack can be: a fault while stacking (MSTKERR, STKERR)
 * leaves SP outside it, and a second fault in here would lock the core up. */
static int frame_readable(const uint32_t *frame)
{
    return frame >= __stack_bottom && frame + 8 <= __stack_top;
}

void board_exception_report(const uint32_t *frame, uint32_t exc_return)
{
    uint32_t ipsr = 0u;
    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    const uint32_t number = ipsr & 0x1FFu;
    const uint32_t cfsr = CM_SCB_CFSR;
    char line[112];
    fmt_t f;

    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "FAULT: ");
    fmt_str(&f, exception_name(number));
    fmt_str(&f, " (exception ");
    fmt_u32(&f, number);
    fmt_str(&f, ")");
    hal_log(line);

    fmt_init(&f, line, sizeof line);
    field(&f, "  CFSR", cfsr);
    field(&f, " HFSR", CM_SCB_HFSR);
    field(&f, " MMFAR", CM_SCB_MMFAR);
    field(&f, " BFAR", CM_SCB_BFAR);
    hal_log(line);

    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "  CFSR bits:");
    for (uint32_t bit = 0; bit < 32u; ++bit) {
        if ((cfsr >> bit) & 1u && cfsr_bits[bit] != 0) {
            fmt_char(&f, ' ');
            fmt_str(&f, cfsr_bits[bit]);
        }
    }
    hal_log(line);

    fmt_init(&f, line, sizeof line);
    if (frame_readable(frame)) {
        /* Basic frame: r0 r1 r2 r3 r12 lr pc xpsr. */
        field(&f, "  PC", frame[6]);
        field(&f, " LR", frame[5]);
        field(&f, " xPSR", frame[7]);
        field(&f, " SP", (uint32_t)(uintptr_t)frame);
    } else {
        field(&f, "  stacked frame unreadable, SP", (uint32_t)(uintptr_t)frame);
    }
    field(&f, " EXC_RETURN", exc_return);
    hal_log(line);

    hal_exit(BOARD_EXIT_FAULT);
    for (;;) {
    }
}
