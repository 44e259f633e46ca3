/* See copy_words.h. */
#include "copy_words.h"

#include <stdint.h>

void bench_copy_words(void *dst, const void *src, size_t bytes) {
    uint32_t *d = (uint32_t *)dst;
    const uint32_t *s = (const uint32_t *)src;
    size_t blocks = bytes / 32u;
    while (blocks--) {
        __asm__ volatile(
            "ldmia %1!, {r2, r3, r4, r5, r6, r7, r8, r9}\n\t"
            "stmia %0!, {r2, r3, r4, r5, r6, r7, r8, r9}"
            : "+r"(d), "+r"(s)
            :
            : "r2", "r3", "r4", "r5", "r6", "r7", "r8", "r9", "memory");
    }
    for (size_t i = 0; i < (bytes % 32u) / 4u; ++i) d[i] = s[i];
}
