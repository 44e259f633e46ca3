/* Word copy for restoring benchmark state between repetitions: 32 bytes per ldm/stm pair,
 * so a restore costs little next to the call being measured. Sizes in bytes, multiples
 * of 32; both pointers 4-byte aligned. */
#ifndef FIRMWARE_BENCH_COPY_WORDS_H
#define FIRMWARE_BENCH_COPY_WORDS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

void bench_copy_words(void *dst, const void *src, size_t bytes);

#ifdef __cplusplus
}
#endif

#endif
