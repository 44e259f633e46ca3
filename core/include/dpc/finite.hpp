// Finiteness test for fixed-size Eigen objects. Written as an explicit loop so that it
// costs the same for every input and stays correct without -ffast-math assumptions.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace dpc {

template <typename Derived>
bool all_finite(const Eigen::DenseBase<Derived> &m) {
    bool finite = true;
    for (Eigen::Index j = 0; j < m.cols(); ++j)
        for (Eigen::Index i = 0; i < m.rows(); ++i) finite &= static_cast<bool>(std::isfinite(m(i, j)));
    return finite;
}

}  // namespace dpc
