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

}  // namespace dpc
