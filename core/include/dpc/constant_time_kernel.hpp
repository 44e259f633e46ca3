// The constant-time horizon's two products per step (constant_time_horizon.hpp), in two
// forms that compute the same bits, like horizon_kernel.hpp's:
//
//  - portable C++ (mat_vec, mat_vec_pair: each sum in column order);
//  - Cortex-M4/M7 single precision, NX = 6, NU = 3: the same multiply-adds in the same
//    order, but every column of a matrix and every vector arrives by one VLDM block load
//    and every result leaves by one VSTM, so that the 36 + 36 + 36 coefficient loads of
//    A^h, A, A^h B and B take 18 instructions instead of 108 (a step: about 100 fewer).
//
// The VFP form is checked against the portable one bit for bit on both boards
// (firmware/app/kernel_check_main.cpp).
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "dpc/compiler.hpp"
#include "dpc/finite.hpp"
#include "dpc/small_linalg.hpp"
#include "dpc/vfp_kernel.hpp"

namespace dpc {

/// xp = A_h x + (b0 + b1), each entry acc[r] + (b0[r] + b1[r]) with acc = mat_vec(A_h, x).
template <typename Scalar, int NX, typename StateVec>
DPC_ALWAYS_INLINE void horizon_predict_portable(const Eigen::Matrix<Scalar, NX, NX> &A_h, const StateVec &x,
                                                const Scalar *b0, const Scalar *b1, Scalar *xp) {
    Scalar acc[NX];
    mat_vec(A_h, x, acc);
    DPC_UNROLL
    for (int r = 0; r < NX; ++r) xp[r] = acc[r] + (b0[r] + b1[r]);
}

/// The accumulators of the next step (constant_time_horizon.hpp's advance):
///   carried' = A carried - A^h B leaving,   fresh' = keep (A fresh) + B entering,
/// each sum in mat_vec's column order, the input terms after the A terms. Returns the
/// nonfinite_probe of carried' + fresh'.
template <typename Scalar, int NX, int NU>
DPC_ALWAYS_INLINE Scalar horizon_advance_portable(const Eigen::Matrix<Scalar, NX, NX> &A,
                                                  const Eigen::Matrix<Scalar, NX, NU> &A_h_B,
                                                  const Eigen::Matrix<Scalar, NX, NU> &B, const Scalar *carried,
                                                  const Scalar *fresh, Scalar keep, const Scalar *leaving,
                                                  const Scalar *entering, Scalar *carried_next, Scalar *fresh_next) {
    using VecX = Eigen::Matrix<Scalar, NX, 1>;
    Scalar carried_acc[NX], fresh_acc[NX];
    mat_vec_pair(A, Eigen::Map<const VecX>(carried), Eigen::Map<const VecX>(fresh), carried_acc, fresh_acc);
    DPC_UNROLL
    for (int r = 0; r < NX; ++r) fresh_acc[r] *= keep;
    const Scalar *ahb = A_h_B.data();
    const Scalar *b = B.data();
    DPC_UNROLL
    for (int c = 0; c < NU; ++c) {
        const Scalar out = leaving[c], in = entering[c];
        DPC_UNROLL
        for (int r = 0; r < NX; ++r) {
            carried_acc[r] -= ahb[c * NX + r] * out;
            fresh_acc[r] += b[c * NX + r] * in;
        }
    }
    Scalar probe = Scalar(0);
    DPC_UNROLL
    for (int r = 0; r < NX; ++r) {
        carried_next[r] = carried_acc[r];
        fresh_next[r] = fresh_acc[r];
        probe += Scalar(0) * (carried_acc[r] + fresh_acc[r]);
    }
    return probe;
}

#if DPC_ARMV7EM_SP_KERNEL
/// VFP form of horizon_predict_portable for float, NX = 6, over contiguous x: the sums in
/// s0-s5, columns of A_h in s6-s17, x in s18-s23, then b0 and b1 in s6-s17 (s24-s31 stay
/// the compiler's). Each sum is formed as the compiler contracts mat_vec's: the product of
/// column 1 rounded, the product of column 0 fused into it, then columns 2..5 fused in turn.
DPC_ALWAYS_INLINE void horizon_predict_vfp(const float *A_h, const float *x, const float *b0, const float *b1,
                                           float *xp) {  // NOLINT(readability-non-const-parameter): the asm's VSTM writes it
    const float *m = A_h + 6;  // column 1 comes first: see below
    __asm__ volatile(
        "vldmia %[x], {s18-s23}\n\t"
        "vldmia %[m]!, {s12-s17}\n\t"
        "vldmia %[c0], {s6-s11}\n\t"
        "vmul.f32 s0, s12, s19\n\t"
        "vmul.f32 s1, s13, s19\n\t"
        "vmul.f32 s2, s14, s19\n\t"
        "vmul.f32 s3, s15, s19\n\t"
        "vmul.f32 s4, s16, s19\n\t"
        "vmul.f32 s5, s17, s19\n\t"
        "vfma.f32 s0, s6, s18\n\t"
        "vfma.f32 s1, s7, s18\n\t"
        "vfma.f32 s2, s8, s18\n\t"
        "vfma.f32 s3, s9, s18\n\t"
        "vfma.f32 s4, s10, s18\n\t"
        "vfma.f32 s5, s11, s18\n\t"
        "vldmia %[m]!, {s6-s11}\n\t"
        "vfma.f32 s0, s6, s20\n\t"
        "vfma.f32 s1, s7, s20\n\t"
        "vfma.f32 s2, s8, s20\n\t"
        "vfma.f32 s3, s9, s20\n\t"
        "vfma.f32 s4, s10, s20\n\t"
        "vfma.f32 s5, s11, s20\n\t"
        "vldmia %[m]!, {s6-s11}\n\t"
        "vfma.f32 s0, s6, s21\n\t"
        "vfma.f32 s1, s7, s21\n\t"
        "vfma.f32 s2, s8, s21\n\t"
        "vfma.f32 s3, s9, s21\n\t"
        "vfma.f32 s4, s10, s21\n\t"
        "vfma.f32 s5, s11, s21\n\t"
        "vldmia %[m]!, {s6-s11}\n\t"
        "vfma.f32 s0, s6, s22\n\t"
        "vfma.f32 s1, s7, s22\n\t"
        "vfma.f32 s2, s8, s22\n\t"
        "vfma.f32 s3, s9, s22\n\t"
        "vfma.f32 s4, s10, s22\n\t"
        "vfma.f32 s5, s11, s22\n\t"
        "vldmia %[m]!, {s6-s11}\n\t"
        "vfma.f32 s0, s6, s23\n\t"
        "vfma.f32 s1, s7, s23\n\t"
        "vfma.f32 s2, s8, s23\n\t"
        "vfma.f32 s3, s9, s23\n\t"
        "vfma.f32 s4, s10, s23\n\t"
        "vfma.f32 s5, s11, s23\n\t"
        "vldmia %[b0], {s6-s11}\n\t"
        "vldmia %[b1], {s12-s17}\n\t"
        "vadd.f32 s6, s6, s12\n\t"
        "vadd.f32 s7, s7, s13\n\t"
        "vadd.f32 s8, s8, s14\n\t"
        "vadd.f32 s9, s9, s15\n\t"
        "vadd.f32 s10, s10, s16\n\t"
        "vadd.f32 s11, s11, s17\n\t"
        "vadd.f32 s0, s0, s6\n\t"
        "vadd.f32 s1, s1, s7\n\t"
        "vadd.f32 s2, s2, s8\n\t"
        "vadd.f32 s3, s3, s9\n\t"
        "vadd.f32 s4, s4, s10\n\t"
        "vadd.f32 s5, s5, s11\n\t"
        "vstmia %[xp], {s0-s5}\n\t"
        : [m] "+r"(m)
        : [c0] "r"(A_h), [x] "r"(x), [b0] "r"(b0), [b1] "r"(b1), [xp] "r"(xp)
        : "memory", "s0", "s1", "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "s12", "s13",
          "s14", "s15", "s16", "s17", "s18", "s19", "s20", "s21", "s22", "s23");
}

/// VFP form of horizon_advance_portable for float, NX = 6, NU = 3. Four statements, because
/// one would need more core registers at once than a step can free: A carried and A fresh
/// (the carried sums in s0-s5, the fresh ones in s6-s11, a column in s12-s17, carried and
/// fresh in s18-s29), the leaving input's terms (in s18-s20), the entering input's terms
/// (in s21-s23, keep in s30; the fresh sums move to s24-s29), then the stores and the probe.
/// The sums stay in named registers between the statements (register variables). The
/// products are contracted as the compiler contracts the portable form's: mat_vec_pair's
/// sums as horizon_predict_vfp's, keep * fresh fused into the rounded product of B's first
/// column, every later input term fused in turn.
DPC_ALWAYS_INLINE float horizon_advance_vfp(const float *A, const float *A_h_B, const float *B, const float *carried,
                                            const float *fresh, float keep, const float *leaving,
                                            const float *entering,
                                            float *carried_next,  // NOLINT(readability-non-const-parameter): the asm's VSTM writes it
                                            float *fresh_next) {  // NOLINT(readability-non-const-parameter): the asm's VSTM writes it
    const float *m = A + 12, *ahb = A_h_B, *b = B;  // columns 1 and 0 of A are read first, downwards
    std::uint32_t keep_bits = 0u, probe_bits = 0u;  // through core registers
    std::memcpy(&keep_bits, &keep, sizeof keep);
    const std::uint32_t zero_bits = 0u;
    // NOLINTBEGIN(cppcoreguidelines-init-variables): bound to s registers, set by the first asm statement that names them
    register float a0 asm("s0");
    register float a1 asm("s1");
    register float a2 asm("s2");
    register float a3 asm("s3");
    register float a4 asm("s4");
    register float a5 asm("s5");
    register float a6 asm("s6");
    register float a7 asm("s7");
    register float a8 asm("s8");
    register float a9 asm("s9");
    register float a10 asm("s10");
    register float a11 asm("s11");
    register float f0 asm("s24");
    register float f1 asm("s25");
    register float f2 asm("s26");
    register float f3 asm("s27");
    register float f4 asm("s28");
    register float f5 asm("s29");
    // NOLINTEND(cppcoreguidelines-init-variables)
    __asm__ volatile(
        "vldmia %[cb], {s18-s23}\n\t"
        "vldmia %[fb], {s24-s29}\n\t"
        "vldmdb %[m]!, {s12-s17}\n\t"
        "vmul.f32 s0, s12, s19\n\t"
        "vmul.f32 s6, s12, s25\n\t"
        "vmul.f32 s1, s13, s19\n\t"
        "vmul.f32 s7, s13, s25\n\t"
        "vmul.f32 s2, s14, s19\n\t"
        "vmul.f32 s8, s14, s25\n\t"
        "vmul.f32 s3, s15, s19\n\t"
        "vmul.f32 s9, s15, s25\n\t"
        "vmul.f32 s4, s16, s19\n\t"
        "vmul.f32 s10, s16, s25\n\t"
        "vmul.f32 s5, s17, s19\n\t"
        "vmul.f32 s11, s17, s25\n\t"
        "vldmdb %[m]!, {s12-s17}\n\t"
        "vfma.f32 s0, s12, s18\n\t"
        "vfma.f32 s6, s12, s24\n\t"
        "vfma.f32 s1, s13, s18\n\t"
        "vfma.f32 s7, s13, s24\n\t"
        "vfma.f32 s2, s14, s18\n\t"
        "vfma.f32 s8, s14, s24\n\t"
        "vfma.f32 s3, s15, s18\n\t"
        "vfma.f32 s9, s15, s24\n\t"
        "vfma.f32 s4, s16, s18\n\t"
        "vfma.f32 s10, s16, s24\n\t"
        "vfma.f32 s5, s17, s18\n\t"
        "vfma.f32 s11, s17, s24\n\t"
        "add %[m], %[m], #48\n\t"
        "vldmia %[m]!, {s12-s17}\n\t"
        "vfma.f32 s0, s12, s20\n\t"
        "vfma.f32 s6, s12, s26\n\t"
        "vfma.f32 s1, s13, s20\n\t"
        "vfma.f32 s7, s13, s26\n\t"
        "vfma.f32 s2, s14, s20\n\t"
        "vfma.f32 s8, s14, s26\n\t"
        "vfma.f32 s3, s15, s20\n\t"
        "vfma.f32 s9, s15, s26\n\t"
        "vfma.f32 s4, s16, s20\n\t"
        "vfma.f32 s10, s16, s26\n\t"
        "vfma.f32 s5, s17, s20\n\t"
        "vfma.f32 s11, s17, s26\n\t"
        "vldmia %[m]!, {s12-s17}\n\t"
        "vfma.f32 s0, s12, s21\n\t"
        "vfma.f32 s6, s12, s27\n\t"
        "vfma.f32 s1, s13, s21\n\t"
        "vfma.f32 s7, s13, s27\n\t"
        "vfma.f32 s2, s14, s21\n\t"
        "vfma.f32 s8, s14, s27\n\t"
        "vfma.f32 s3, s15, s21\n\t"
        "vfma.f32 s9, s15, s27\n\t"
        "vfma.f32 s4, s16, s21\n\t"
        "vfma.f32 s10, s16, s27\n\t"
        "vfma.f32 s5, s17, s21\n\t"
        "vfma.f32 s11, s17, s27\n\t"
        "vldmia %[m]!, {s12-s17}\n\t"
        "vfma.f32 s0, s12, s22\n\t"
        "vfma.f32 s6, s12, s28\n\t"
        "vfma.f32 s1, s13, s22\n\t"
        "vfma.f32 s7, s13, s28\n\t"
        "vfma.f32 s2, s14, s22\n\t"
        "vfma.f32 s8, s14, s28\n\t"
        "vfma.f32 s3, s15, s22\n\t"
        "vfma.f32 s9, s15, s28\n\t"
        "vfma.f32 s4, s16, s22\n\t"
        "vfma.f32 s10, s16, s28\n\t"
        "vfma.f32 s5, s17, s22\n\t"
        "vfma.f32 s11, s17, s28\n\t"
        "vldmia %[m]!, {s12-s17}\n\t"
        "vfma.f32 s0, s12, s23\n\t"
        "vfma.f32 s6, s12, s29\n\t"
        "vfma.f32 s1, s13, s23\n\t"
        "vfma.f32 s7, s13, s29\n\t"
        "vfma.f32 s2, s14, s23\n\t"
        "vfma.f32 s8, s14, s29\n\t"
        "vfma.f32 s3, s15, s23\n\t"
        "vfma.f32 s9, s15, s29\n\t"
        "vfma.f32 s4, s16, s23\n\t"
        "vfma.f32 s10, s16, s29\n\t"
        "vfma.f32 s5, s17, s23\n\t"
        "vfma.f32 s11, s17, s29\n\t"
        : [m] "+r"(m), "=t"(a0), "=t"(a1), "=t"(a2), "=t"(a3), "=t"(a4), "=t"(a5), "=t"(a6), "=t"(a7),
          "=t"(a8), "=t"(a9), "=t"(a10), "=t"(a11)
        : [cb] "r"(carried), [fb] "r"(fresh)
        : "memory", "s12", "s13", "s14", "s15", "s16", "s17", "s18", "s19", "s20", "s21", "s22", "s23", "s24",
          "s25", "s26", "s27", "s28", "s29");
    __asm__ volatile(
        "vldmia %[lv], {s18-s20}\n\t"
        "vldmia %[ahb]!, {s12-s17}\n\t"
        "vfms.f32 s0, s18, s12\n\t"
        "vfms.f32 s1, s18, s13\n\t"
        "vfms.f32 s2, s18, s14\n\t"
        "vfms.f32 s3, s18, s15\n\t"
        "vfms.f32 s4, s18, s16\n\t"
        "vfms.f32 s5, s18, s17\n\t"
        "vldmia %[ahb]!, {s12-s17}\n\t"
        "vfms.f32 s0, s19, s12\n\t"
        "vfms.f32 s1, s19, s13\n\t"
        "vfms.f32 s2, s19, s14\n\t"
        "vfms.f32 s3, s19, s15\n\t"
        "vfms.f32 s4, s19, s16\n\t"
        "vfms.f32 s5, s19, s17\n\t"
        "vldmia %[ahb]!, {s12-s17}\n\t"
        "vfms.f32 s0, s20, s12\n\t"
        "vfms.f32 s1, s20, s13\n\t"
        "vfms.f32 s2, s20, s14\n\t"
        "vfms.f32 s3, s20, s15\n\t"
        "vfms.f32 s4, s20, s16\n\t"
        "vfms.f32 s5, s20, s17\n\t"
        : [ahb] "+r"(ahb), "+t"(a0), "+t"(a1), "+t"(a2), "+t"(a3), "+t"(a4), "+t"(a5)
        : [lv] "r"(leaving)
        : "memory", "s12", "s13", "s14", "s15", "s16", "s17", "s18", "s19", "s20");
    __asm__ volatile(
        "vmov s30, %[keep]\n\t"
        "vldmia %[en], {s21-s23}\n\t"
        "vldmia %[b]!, {s24-s29}\n\t"
        "vmul.f32 s24, s24, s21\n\t"
        "vmul.f32 s25, s25, s21\n\t"
        "vmul.f32 s26, s26, s21\n\t"
        "vmul.f32 s27, s27, s21\n\t"
        "vmul.f32 s28, s28, s21\n\t"
        "vmul.f32 s29, s29, s21\n\t"
        "vfma.f32 s24, s6, s30\n\t"
        "vfma.f32 s25, s7, s30\n\t"
        "vfma.f32 s26, s8, s30\n\t"
        "vfma.f32 s27, s9, s30\n\t"
        "vfma.f32 s28, s10, s30\n\t"
        "vfma.f32 s29, s11, s30\n\t"
        "vldmia %[b]!, {s6-s11}\n\t"
        "vfma.f32 s24, s6, s22\n\t"
        "vfma.f32 s25, s7, s22\n\t"
        "vfma.f32 s26, s8, s22\n\t"
        "vfma.f32 s27, s9, s22\n\t"
        "vfma.f32 s28, s10, s22\n\t"
        "vfma.f32 s29, s11, s22\n\t"
        "vldmia %[b]!, {s6-s11}\n\t"
        "vfma.f32 s24, s6, s23\n\t"
        "vfma.f32 s25, s7, s23\n\t"
        "vfma.f32 s26, s8, s23\n\t"
        "vfma.f32 s27, s9, s23\n\t"
        "vfma.f32 s28, s10, s23\n\t"
        "vfma.f32 s29, s11, s23\n\t"
        : [b] "+r"(b), "+t"(a6), "+t"(a7), "+t"(a8), "+t"(a9), "+t"(a10), "+t"(a11),
          "=t"(f0), "=t"(f1), "=t"(f2), "=t"(f3), "=t"(f4), "=t"(f5)
        : [en] "r"(entering), [keep] "r"(keep_bits)
        : "memory", "s21", "s22", "s23", "s30");
    __asm__ volatile(
        "vstmia %[nc], {s0-s5}\n\t"
        "vstmia %[nf], {s24-s29}\n\t"
        "vmov s31, %[zero]\n\t"
        "vmov.f32 s30, s31\n\t"
        "vadd.f32 s12, s0, s24\n\t"
        "vadd.f32 s13, s1, s25\n\t"
        "vadd.f32 s14, s2, s26\n\t"
        "vadd.f32 s15, s3, s27\n\t"
        "vadd.f32 s16, s4, s28\n\t"
        "vadd.f32 s17, s5, s29\n\t"
        "vfma.f32 s30, s12, s31\n\t"
        "vfma.f32 s30, s13, s31\n\t"
        "vfma.f32 s30, s14, s31\n\t"
        "vfma.f32 s30, s15, s31\n\t"
        "vfma.f32 s30, s16, s31\n\t"
        "vfma.f32 s30, s17, s31\n\t"
        "vmov %[probe], s30\n\t"
        : [probe] "=r"(probe_bits)
        : [nc] "r"(carried_next), [nf] "r"(fresh_next), [zero] "r"(zero_bits), "t"(a0), "t"(a1), "t"(a2), "t"(a3), "t"(a4), "t"(a5),
          "t"(f0), "t"(f1), "t"(f2), "t"(f3), "t"(f4), "t"(f5)
        : "memory", "s12", "s13", "s14", "s15", "s16", "s17", "s30", "s31");
    float probe = 0.0f;
    std::memcpy(&probe, &probe_bits, sizeof probe);
    return probe;
}
#endif

/// Whether an Eigen vector expression is stored contiguously (a Matrix or a plain Map), so
/// that a kernel may read it through data().
template <typename Vec>
constexpr bool is_contiguous_vector() {
    using D = std::decay_t<Vec>;
    return (int(Eigen::internal::traits<D>::Flags) & Eigen::DirectAccessBit) != 0 && D::InnerStrideAtCompileTime == 1;
}

/// xp = A_h x + (b0 + b1): the VFP form where there is one, else the portable one.
template <typename Scalar, int NX, typename StateVec>
DPC_ALWAYS_INLINE void horizon_predict(const Eigen::Matrix<Scalar, NX, NX> &A_h, const StateVec &x, const Scalar *b0,
                                       const Scalar *b1, Scalar *xp) {
#if DPC_ARMV7EM_SP_KERNEL
    if constexpr (std::is_same_v<Scalar, float> && NX == 6 && is_contiguous_vector<StateVec>()) {
        horizon_predict_vfp(A_h.data(), x.data(), b0, b1, xp);
        return;
    }
#endif
    horizon_predict_portable(A_h, x, b0, b1, xp);
}

/// The next accumulators and their probe: the VFP form where there is one, else the portable one.
template <typename Scalar, int NX, int NU>
DPC_ALWAYS_INLINE Scalar horizon_advance(const Eigen::Matrix<Scalar, NX, NX> &A, const Eigen::Matrix<Scalar, NX, NU> &A_h_B,
                                         const Eigen::Matrix<Scalar, NX, NU> &B, const Scalar *carried,
                                         const Scalar *fresh, Scalar keep, const Scalar *leaving,
                                         const Scalar *entering, Scalar *carried_next, Scalar *fresh_next) {
#if DPC_ARMV7EM_SP_KERNEL
    if constexpr (std::is_same_v<Scalar, float> && NX == 6 && NU == 3)
        return horizon_advance_vfp(A.data(), A_h_B.data(), B.data(), carried, fresh, keep, leaving, entering,
                                   carried_next, fresh_next);
#endif
    return horizon_advance_portable(A, A_h_B, B, carried, fresh, keep, leaving, entering, carried_next, fresh_next);
}

}  // namespace dpc
