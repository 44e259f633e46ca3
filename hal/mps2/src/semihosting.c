/* Raw semihosting calls (see semihosting.h). */
#include "hal_mps2/semihosting.h"

uint32_t semihosting_call(uint32_t operation, const void *argument)
{
    /* The ABI of the trap: operation in r0, argument in r1, result back in r0. "memory":
     * the host reads (and may write) the block r1 points to. */
    register uint32_t r0 __asm__("r0") = operation;
    register const void *r1 __asm__("r1") = argument;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void semihosting_write0(const char *text)
{
    (void)semihosting_call(SEMIHOSTING_SYS_WRITE0, text);
}

void semihosting_exit(int status)
{
    /* SYS_EXIT_EXTENDED carries the status on AArch32 too; plain SYS_EXIT cannot. */
    const uint32_t block[2] = {SEMIHOSTING_ADP_STOPPED_APPLICATION_EXIT, (uint32_t)status};
    (void)semihosting_call(SEMIHOSTING_SYS_EXIT_EXTENDED, block);

    /* A host without SYS_EXIT_EXTENDED returns here: keep at least success vs failure. */
    const uint32_t reason =
        status == 0 ? SEMIHOSTING_ADP_STOPPED_APPLICATION_EXIT : SEMIHOSTING_ADP_STOPPED_RUN_TIME_ERROR;
    (void)semihosting_call(SEMIHOSTING_SYS_EXIT, (const void *)(uintptr_t)reason);

    for (;;) {
        /* no host at all: stop here rather than run into whatever follows */
    }
}
