// The bridge between the C API's dpc_config_t (float, row-major arrays) and the core's
// ControllerParams<float>, both ways: libdpc reads a caller's configuration with it, and
// the host tools and firmware images that derive a configuration in C++ (from a study or
// a design) hand it to dpc_init through it. Plain conversions, no validation.
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "dpc/controller_params.hpp"
#include "dpc/dpc.h"

namespace dpc {

using CParams = ControllerParams<float, DPC_NX, DPC_NU>;

/// The integer a C caller stored in an enum field or argument. Read through the object's
/// bytes: any int may arrive from C, and loading an out-of-range value as a C++ enum is
/// undefined behaviour.
template <typename Enum>
int raw_enum_value(const Enum &e) {
    std::underlying_type_t<Enum> v;
    std::memcpy(&v, &e, sizeof v);
    return static_cast<int>(v);
}

/// Any fixed-size matrix or vector into a row-major float array.
template <typename Derived>
void store_row_major(const Eigen::MatrixBase<Derived> &m, float *out) {  // NOLINT(readability-non-const-parameter): written below; clang-tidy 14 misses writes in a template
    for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (Eigen::Index j = 0; j < m.cols(); ++j) out[i * m.cols() + j] = m(i, j);
}

inline CParams params_from_config(const dpc_config_t &cfg) {
    using RowMajorXX = Eigen::Matrix<float, DPC_NX, DPC_NX, Eigen::RowMajor>;
    using RowMajorXU = Eigen::Matrix<float, DPC_NX, DPC_NU, Eigen::RowMajor>;
    using RowMajorUX = Eigen::Matrix<float, DPC_NU, DPC_NX, Eigen::RowMajor>;
    using VecU = Eigen::Matrix<float, DPC_NU, 1>;
    CParams p;
    p.sample_period_s = cfg.T;
    p.delay_steps = cfg.delay_steps;
    p.A = Eigen::Map<const RowMajorXX>(cfg.A);
    p.B = Eigen::Map<const RowMajorXU>(cfg.B);
    p.K = Eigen::Map<const RowMajorUX>(cfg.K);
    p.L = Eigen::Map<const RowMajorUX>(cfg.L);
    p.trim_input = Eigen::Map<const VecU>(cfg.Md);
    p.predictor_order = cfg.predictor_order;
    p.omega0_rad_s = cfg.omega0;
    // An out-of-range mode is carried as its integer (dpc::Mode has an int underlying type)
    // and rejected by the checks.
    p.mode = static_cast<Mode>(raw_enum_value(cfg.mode));
    p.u_min = Eigen::Map<const VecU>(cfg.u_min);
    p.u_max = Eigen::Map<const VecU>(cfg.u_max);
    p.max_dropouts = cfg.max_dropouts;
    p.filter_pole = cfg.filter_pole;
    return p;
}

/// A configuration for dpc_init. The delay and the order must fit its fields (the checks
/// at init reject what is out of range; the caller validates before converting).
inline dpc_config_t config_from_params(const CParams &p) {
    dpc_config_t c{};
    c.T = p.sample_period_s;
    c.delay_steps = static_cast<std::uint16_t>(p.delay_steps);
    store_row_major(p.A, c.A);
    store_row_major(p.B, c.B);
    store_row_major(p.K, c.K);
    store_row_major(p.L, c.L);
    store_row_major(p.trim_input, c.Md);
    c.predictor_order = static_cast<std::uint8_t>(p.predictor_order);
    c.omega0 = p.omega0_rad_s;
    c.mode = static_cast<dpc_mode_t>(static_cast<int>(p.mode));
    store_row_major(p.u_min, c.u_min);
    store_row_major(p.u_max, c.u_max);
    c.max_dropouts = static_cast<std::uint16_t>(p.max_dropouts > 65535u ? 65535u : p.max_dropouts);
    c.filter_pole = p.filter_pole;
    return c;
}

}  // namespace dpc
