// The delay-horizon prediction xp(k) = A^h x(k) + sum_{i<h} A^i B w(k-1-i) (MODEL.md 3c)
// that the controller runs, chosen at build time like the capacities (DPC_HORIZON, reaching
// dpc_build_config.h as DPC_HORIZON_DIRECT):
//   - constant-time (default): O(NX^2 + NX NU) per step whatever h, no table;
//   - direct: the literal sum over a table of A^i B, O(h NX NU) per step.
#pragma once

#include "dpc/constant_time_horizon.hpp"
#include "dpc/direct_horizon.hpp"
#include "dpc/dpc_build_config.h"

namespace dpc {

#if DPC_HORIZON_DIRECT
template <typename Scalar, int NX, int NU, int Capacity>
using DelayPredictor = DirectHorizon<Scalar, NX, NU, Capacity>;
#else
template <typename Scalar, int NX, int NU, int Capacity>
using DelayPredictor = ConstantTimeHorizon<Scalar, NX, NU, Capacity>;
#endif

/// Does this build run the constant-time form (and so check horizon_amplification at init)?
constexpr bool kConstantTimeHorizon = !DPC_HORIZON_DIRECT;

}  // namespace dpc
