// The hot loop of a step, acc += sum_n table[n] * inputs[n] over a run of the delay
// horizon (h iterations per step), in two forms that compute the same bits:
//
//  - portable C++: per iteration, NU column updates acc += table[n].col(c) * w(c), which
//    Eigen vectorizes where the target has SIMD (SSE on x86: 4 + 2 rows);
//  - Cortex-M4/M7 single precision, NX = 6, NU = 3: the same multiply-adds in the same
//    order, but the 18 table values and the 3 inputs arrive by two VLDM block loads, so an
//    iteration is 22 instructions instead of 43 (where it is used: vfp_kernel.hpp).
#pragma once

#include <type_traits>

#include "dpc/compiler.hpp"
#include "dpc/dims.hpp"
#include "dpc/vfp_kernel.hpp"

namespace dpc {

/// Portable form: for each n and column c (in that order), acc += table[n].col(c) * w(c).
template <typename Scalar, int NX, int NU>
DPC_ALWAYS_INLINE void horizon_accumulate_portable(Scalar (&acc)[NX], const Eigen::Matrix<Scalar, NX, NU> *table,
                                                   const Eigen::Matrix<Scalar, NU, 1> *inputs, int count) {
    Eigen::Matrix<Scalar, NX, 1> a = Eigen::Map<const Eigen::Matrix<Scalar, NX, 1>>(acc);
    for (int n = 0; n < count; ++n) {
        const Eigen::Matrix<Scalar, NX, NU> &T = table[n];
        const Eigen::Matrix<Scalar, NU, 1> &w = inputs[n];
        DPC_UNROLL
        for (int c = 0; c < NU; ++c) a += T.col(c) * w(c);
    }
    for (int r = 0; r < NX; ++r) acc[r] = a(r);
}

#if DPC_ARMV7EM_SP_KERNEL
/// VFP form for float, NX = 6, NU = 3: acc in s0-s5, a table entry in s6-s23 (column-major,
/// so column c is s(6 + 6c) .. s(11 + 6c)), the inputs in s24-s26.
inline void horizon_accumulate_vfp(float (&acc)[6], const Eigen::Matrix<float, 6, 3> *table,
                                   const Eigen::Matrix<float, 3, 1> *inputs, int count) {
    if (count <= 0) return;
    const float *t = table[0].data();
    const float *w = inputs[0].data();
    __asm__ volatile(
        "vldmia %[acc], {s0-s5}\n\t"
        "1:\n\t"
        "vldmia %[w]!, {s24-s26}\n\t"
        "vldmia %[t]!, {s6-s23}\n\t"
        "vfma.f32 s0, s6, s24\n\t"
        "vfma.f32 s1, s7, s24\n\t"
        "vfma.f32 s2, s8, s24\n\t"
        "vfma.f32 s3, s9, s24\n\t"
        "vfma.f32 s4, s10, s24\n\t"
        "vfma.f32 s5, s11, s24\n\t"
        "vfma.f32 s0, s12, s25\n\t"
        "vfma.f32 s1, s13, s25\n\t"
        "vfma.f32 s2, s14, s25\n\t"
        "vfma.f32 s3, s15, s25\n\t"
        "vfma.f32 s4, s16, s25\n\t"
        "vfma.f32 s5, s17, s25\n\t"
        "vfma.f32 s0, s18, s26\n\t"
        "vfma.f32 s1, s19, s26\n\t"
        "vfma.f32 s2, s20, s26\n\t"
        "vfma.f32 s3, s21, s26\n\t"
        "vfma.f32 s4, s22, s26\n\t"
        "vfma.f32 s5, s23, s26\n\t"
        "subs %[n], %[n], #1\n\t"
        "bne 1b\n\t"
        "vstmia %[acc], {s0-s5}"
        : [t] "+r"(t), [w] "+r"(w), [n] "+r"(count)
        : [acc] "r"(acc)
        : "cc", "memory", "s0", "s1", "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "s12", "s13",
          "s14", "s15", "s16", "s17", "s18", "s19", "s20", "s21", "s22", "s23", "s24", "s25", "s26");
}
#endif

template <typename Scalar, int NX, int NU>
DPC_ALWAYS_INLINE void horizon_accumulate(Scalar (&acc)[NX], const Eigen::Matrix<Scalar, NX, NU> *table,
                                          const Eigen::Matrix<Scalar, NU, 1> *inputs, int count) {
#if DPC_ARMV7EM_SP_KERNEL
    if constexpr (std::is_same_v<Scalar, float> && NX == 6 && NU == 3) {
        horizon_accumulate_vfp(acc, table, inputs, count);
        return;
    }
#endif
    horizon_accumulate_portable(acc, table, inputs, count);
}

}  // namespace dpc
