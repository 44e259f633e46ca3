// Bit-for-bit equality of floating-point values, as the reproducibility and identity tests
// state it: the same IEEE representation, so -0 differs from +0 and a NaN matches only
// the same NaN. Compared as integers, element by element.
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

#include <Eigen/Core>

namespace dpc::test {

template <typename Float>
auto representation(Float value) {
    static_assert(std::is_floating_point_v<Float> && (sizeof(Float) == 4 || sizeof(Float) == 8), "float or double");
    std::conditional_t<sizeof(Float) == 8, std::uint64_t, std::uint32_t> bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

template <typename Float, typename = std::enable_if_t<std::is_floating_point_v<Float>>>
bool same_bits(Float a, Float b) {
    return representation(a) == representation(b);
}

template <typename A, typename B>
bool same_bits(const Eigen::DenseBase<A> &a, const Eigen::DenseBase<B> &b) {
    if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
    for (Eigen::Index j = 0; j < a.cols(); ++j)
        for (Eigen::Index i = 0; i < a.rows(); ++i)
            if (representation(a(i, j)) != representation(b(i, j))) return false;
    return true;
}

}  // namespace dpc::test
