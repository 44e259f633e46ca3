// The host half of hal.h: log lines to stdout, time in nanoseconds from the monotonic
// clock, exit through the C library. The airframe comes from hal/sim.
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "hal/hal.h"

extern "C" {

uint32_t hal_cycle_counter(void) {
    const auto now = std::chrono::steady_clock::now().time_since_epoch();
    return static_cast<uint32_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(now).count());
}

const char *hal_cycle_unit(void) { return "ns"; }

void hal_log(const char *line) {
    // A log line that cannot be written has nowhere else to go: the loop goes on.
    (void)std::fputs(line, stdout);
    (void)std::fputc('\n', stdout);
}

void hal_exit(int status) {
    (void)std::fflush(stdout);
    std::exit(status);
}

}  // extern "C"
