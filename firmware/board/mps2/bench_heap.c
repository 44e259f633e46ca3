/* A heap for the benchmark image's dynamic-size Eigen baseline, and for nothing else:
 * newlib's malloc grows through _sbrk, here over a fixed static arena. Product images
 * never link this (they link mps2_heap_ban instead). */
#include <errno.h>
#include <stddef.h>
#include <stdint.h>

#define BENCH_HEAP_BYTES (512u * 1024u)

static uint8_t g_arena[BENCH_HEAP_BYTES] __attribute__((aligned(8)));
static size_t g_used;

void *_sbrk(ptrdiff_t increment);
void *_sbrk(ptrdiff_t increment) {
    if (increment < 0 || (size_t)increment > BENCH_HEAP_BYTES - g_used) {
        errno = ENOMEM;
        return (void *)-1;
    }
    void *block = &g_arena[g_used];
    g_used += (size_t)increment;
    return block;
}
