// The Cortex-M VFP forms of the horizon kernels (VLDM block loads) against the portable C++
// forms, on the target: the direct horizon's table walk over tables and inputs of every
// sign and scale and every run length up to 64, and the constant-time horizon's prediction
// and advance (keep 0 and 1) over matrices and vectors of every sign and scale, Inf and NaN
// among them; each pair must produce the same bits. Exits 0 if they do.
#include <algorithm>
#include <cstdint>
#include <iterator>
#include <cstring>

#include "dpc/constant_time_kernel.hpp"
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

/// Mostly next_value(), now and then an Inf or a NaN: the probes must agree on those too.
float next_entry() {
    const float v = next_value();
    const uint32_t pick = g_seed % 251u;
    return pick == 0u ? __builtin_inff() : (pick == 1u ? __builtin_nanf("") : v);
}

template <int N>
void fill(float (&a)[N]) {
    std::generate(std::begin(a), std::end(a), next_entry);
}

/// Bitwise equality, -0 and NaN payloads included: the object representation is compared.
template <typename T>
bool same_bits(const T &a, const T &b) {
    return std::memcmp(&a, &b, sizeof a) == 0;  // NOLINT(bugprone-suspicious-memory-comparison,cert-exp42-c,cert-flp37-c)
}

/// The constant-time horizon's two kernels, VFP against portable: mismatches over `trials`.
uint32_t constant_time_mismatches(int trials, uint32_t &compared) {
    uint32_t mismatches = 0;
    Eigen::Matrix<float, 6, 6> A_h, A;
    Eigen::Matrix<float, 6, 3> A_h_B, B;
    for (int trial = 0; trial < trials; ++trial) {
        for (int i = 0; i < 36; ++i) A_h.data()[i] = next_entry(), A.data()[i] = next_entry();
        for (int i = 0; i < 18; ++i) A_h_B.data()[i] = next_entry(), B.data()[i] = next_entry();
        float x[6], b0[6], b1[6], leaving[3], entering[3];
        fill(x), fill(b0), fill(b1), fill(leaving), fill(entering);
        float xp_portable[6], xp_vfp[6];
        dpc::horizon_predict_portable<float, 6>(A_h, Eigen::Map<const Eigen::Matrix<float, 6, 1>>(x), b0, b1, xp_portable);
        dpc::horizon_predict_vfp(A_h.data(), x, b0, b1, xp_vfp);
        mismatches += same_bits(xp_portable, xp_vfp) ? 0u : 1u;
        ++compared;
        for (float keep : {0.0f, 1.0f}) {
            float c_portable[6], f_portable[6], c_vfp[6], f_vfp[6];
            const float p_portable = dpc::horizon_advance_portable<float, 6, 3>(A, A_h_B, B, b0, b1, keep, leaving,
                                                                              entering, c_portable, f_portable);
            const float p_vfp = dpc::horizon_advance_vfp(A.data(), A_h_B.data(), B.data(), b0, b1, keep, leaving,
                                                         entering, c_vfp, f_vfp);
            // The probes need only agree on what they say (zero or not), not on their bits.
            const bool agree = same_bits(c_portable, c_vfp) && same_bits(f_portable, f_vfp) &&
                               ((p_portable == 0.0f) == (p_vfp == 0.0f));
            mismatches += agree ? 0u : 1u;
            ++compared;
        }
    }
    return mismatches;
}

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
            mismatches += same_bits(a, b) ? 0u : 1u;
            ++compared;
        }
    }
    mismatches += constant_time_mismatches(500, compared);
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
