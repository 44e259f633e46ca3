// The Cortex-M VFP form of the horizon kernel (VLDM block loads) against the portable C++
// form, on the target: over tables and inputs of every sign and scale and every run
// length up to 64, both must produce the same bits. Exits 0 if they do.
#include <cstdint>
#include <cstring>

#include "dpc/horizon_kernel.hpp"
#include "hal/fmt.h"
#include "hal/hal.h"

namespace {

uint32_t g_seed = 12345u;
float next_value() {  // xorshift32, mapped to a float of varied magnitude and sign
    g_seed ^= g_seed << 13;
    g_seed ^= g_seed >> 17;
    g_seed ^= g_seed << 5;
    const float unit = static_cast<float>(g_seed & 0xFFFFFFu) / 16777216.0f - 0.5f;
    const int scale = static_cast<int>((g_seed >> 24) % 7u) - 3;  // 1e-3 .. 1e3
    float v = unit;
    for (int i = 0; i < (scale < 0 ? -scale : scale); ++i) v = scale < 0 ? v * 0.1f : v * 10.0f;
    return v;
}

Eigen::Matrix<float, 6, 3> g_table[64];
Eigen::Matrix<float, 3, 1> g_inputs[64];

}  // namespace

int main() {
#if !DPC_ARMV7EM_SP_KERNEL
    hal_log("kernel_check: no VFP kernel in this build (portable only); nothing to compare");
    return 0;
#else
    uint32_t compared = 0, mismatches = 0;
    for (int trial = 0; trial < 20; ++trial) {
        for (auto &t : g_table)
            for (int i = 0; i < 18; ++i) t.data()[i] = next_value();
        for (auto &w : g_inputs)
            for (int i = 0; i < 3; ++i) w(i) = next_value();
        for (int count = 0; count <= 64; ++count) {
            float a[6], b[6];
            for (int r = 0; r < 6; ++r) a[r] = b[r] = next_value();
            dpc::horizon_accumulate_portable<float, 6, 3>(a, g_table, g_inputs, count);
            dpc::horizon_accumulate_vfp(b, g_table, g_inputs, count);
            // The kernels must agree bit for bit, -0 and NaN payloads included: the object
            // representation is exactly what is compared.
            mismatches += std::memcmp(a, b, sizeof a) != 0 ? 1u : 0u;  // NOLINT(bugprone-suspicious-memory-comparison,cert-exp42-c,cert-flp37-c)
            ++compared;
        }
    }
    char line[96];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "kernel_check: runs ");
    fmt_u32(&f, compared);
    fmt_str(&f, " mismatches ");
    fmt_u32(&f, mismatches);
    hal_log(line);
    return mismatches == 0 ? 0 : 1;
#endif
}
