// The few dense kernels a step needs, written out for small fixed sizes: each output is a
// sum taken in column order (sum_c M(r, c) v(c), c = 0, 1, ...), so that the NR partial
// sums live in registers and every term is one fused multiply-add where the target has it.
#pragma once

#include <Eigen/Core>

#include "dpc/compiler.hpp"

namespace dpc {

/// out = M v for a column-major fixed-size M and any vector expression v.
template <typename Scalar, int NR, int NC, typename Vec>
DPC_ALWAYS_INLINE void mat_vec(const Eigen::Matrix<Scalar, NR, NC> &M, const Vec &v, Scalar (&out)[NR]) {
    const Scalar *m = M.data();
    const Scalar v0 = v(0);
    DPC_UNROLL
    for (int r = 0; r < NR; ++r) out[r] = m[r] * v0;
    DPC_UNROLL
    for (int c = 1; c < NC; ++c) {
        const Scalar vc = v(c);
        DPC_UNROLL
        for (int r = 0; r < NR; ++r) out[r] += m[c * NR + r] * vc;
    }
}

/// out_a = M a and out_b = M b, each sum in mat_vec's order (so the same bits as two
/// mat_vec calls), with every coefficient of M loaded once for both.
template <typename Scalar, int NR, int NC, typename VecA, typename VecB>
DPC_ALWAYS_INLINE void mat_vec_pair(const Eigen::Matrix<Scalar, NR, NC> &M, const VecA &a, const VecB &b,
                                    Scalar (&out_a)[NR], Scalar (&out_b)[NR]) {
    const Scalar *m = M.data();
    const Scalar a0 = a(0), b0 = b(0);
    DPC_UNROLL
    for (int r = 0; r < NR; ++r) {
        out_a[r] = m[r] * a0;
        out_b[r] = m[r] * b0;
    }
    DPC_UNROLL
    for (int c = 1; c < NC; ++c) {
        const Scalar ac = a(c), bc = b(c);
        DPC_UNROLL
        for (int r = 0; r < NR; ++r) {
            out_a[r] += m[c * NR + r] * ac;
            out_b[r] += m[c * NR + r] * bc;
        }
    }
}

}  // namespace dpc
