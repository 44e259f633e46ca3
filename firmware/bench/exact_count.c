/* See exact_count.h. */
#include "exact_count.h"

#include "hal_mps2/cortex_m.h"

/* 1 + 3 (j + 1) instructions: mov, then j + 1 rounds of (nop, subs, bne). */
static inline void delay_3j(uint32_t j) {
    uint32_t n = j + 1u;
    __asm__ volatile(
        "1:\n\t"
        "nop\n\t"
        "subs %0, %0, #1\n\t"
        "bne 1b\n"
        : "+r"(n)
        :
        : "cc");
}

__attribute__((noinline)) static void nothing(void *context) { (void)context; }

void bench_exact_count_begin(void) {
    CM_SYST_CSR = 0;
    CM_SCB_ICSR = CM_ICSR_PENDSTCLR; /* a tick the HAL's counter left pending would land in a window */
    CM_SYST_RVR = CM_SYST_MAX_RELOAD;
    CM_SYST_CSR = CM_SYST_CSR_ENABLE | CM_SYST_CSR_CLKSOURCE; /* no exception: nothing interrupts */
    CM_DSB_ISB();
}

/* noinline: the call must stay an indirect call, the same for every function measured. */
__attribute__((noinline)) uint32_t bench_exact_window(bench_call_t call, bench_call_t restore, void *context) {
    uint32_t ticks = 0;
    for (uint32_t j = 0; j < 40u; ++j) {
        restore(context);
        CM_SYST_CVR = 0; /* restart the tick grid here */
        delay_3j(j);
        __asm__ volatile("" ::: "memory");
        const uint32_t t0 = CM_SYST_CVR;
        call(context);
        const uint32_t t1 = CM_SYST_CVR;
        __asm__ volatile("" ::: "memory");
        ticks += (t0 - t1) & CM_SYST_MAX_RELOAD; /* down counter */
    }
    return ticks;
}

uint32_t bench_exact_instructions(bench_call_t call, bench_call_t restore, void *context) {
    return bench_exact_window(call, restore, context) - bench_exact_window(nothing, nothing, 0);
}

#define NOP_CALL(n)                                                          \
    __attribute__((noinline)) static void nops_##n(void *context) {          \
        (void)context;                                                       \
        __asm__ volatile(".rept " #n "\n\tnop\n\t.endr" ::: "memory");       \
    }
NOP_CALL(1)
NOP_CALL(7)
NOP_CALL(39)
NOP_CALL(40)
NOP_CALL(41)
NOP_CALL(1000)

int bench_exact_count_self_check(void) {
    const struct {
        bench_call_t call;
        uint32_t nops;
    } cases[] = {{nothing, 0}, {nops_1, 1}, {nops_7, 7}, {nops_39, 39}, {nops_40, 40}, {nops_41, 41}, {nops_1000, 1000}};
    const uint32_t base = bench_exact_window(nothing, nothing, 0);
    int ok = 1;
    for (unsigned i = 0; i < sizeof cases / sizeof cases[0]; ++i)
        ok &= bench_exact_window(cases[i].call, nothing, 0) - base == cases[i].nops;
    return ok;
}
