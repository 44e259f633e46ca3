/*
 * Raw ARM semihosting (the "Semihosting for AArch32 and AArch64" spec): a BKPT 0xAB
 * trap that the debugger, here QEMU with -semihosting-config enable=on, services.
 * Deliberately not newlib's librdimon, which links and uses the heap. C99.
 *
 * On silicon with no debugger attached BKPT escalates to HardFault (lockup): images that
 * use this are for QEMU or a debug probe only.
 */
#ifndef HAL_MPS2_SEMIHOSTING_H
#define HAL_MPS2_SEMIHOSTING_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SEMIHOSTING_SYS_WRITE0 0x04u        /* r1 = NUL-terminated string */
#define SEMIHOSTING_SYS_EXIT 0x18u          /* r1 = reason (AArch32: no status) */
#define SEMIHOSTING_SYS_EXIT_EXTENDED 0x20u /* r1 = {reason, status} */

#define SEMIHOSTING_ADP_STOPPED_APPLICATION_EXIT 0x20026u
#define SEMIHOSTING_ADP_STOPPED_RUN_TIME_ERROR 0x20023u

/** One semihosting call: operation in r0, argument in r1; returns r0. */
uint32_t semihosting_call(uint32_t operation, const void *argument);

/** Writes a NUL-terminated string to the host console (QEMU: its stderr). */
void semihosting_write0(const char *text);

/** Ends the emulation; the status becomes QEMU's exit code. Never returns. */
void semihosting_exit(int status) __attribute__((noreturn));

#ifdef __cplusplus
}
#endif

#endif /* HAL_MPS2_SEMIHOSTING_H */
