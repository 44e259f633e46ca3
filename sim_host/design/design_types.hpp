// The types the design engine speaks: the paper's fixed dimensions in double, and the
// controller configuration itself (ControllerParams), so that a design is exactly what
// dpc::Controller::init accepts. Host-side code: it may allocate.
#pragma once

#include <string>

#include "dpc/controller_params.hpp"
#include "dpc/dims.hpp"

namespace dpc::design {

using D = HeliDims<double>;
using VecX = D::VecX;
using VecU = D::VecU;
using MatXX = D::MatXX;
using MatXU = D::MatXU;
using MatUX = D::MatUX;
using MatUU = D::MatUU;

/// A complete controller configuration (gains, predictor, filter, mode, delay, model).
using Design = ControllerParams<double, 6, 3>;

}  // namespace dpc::design
