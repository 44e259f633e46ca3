// The parts of the module _dpc, one concept a file: Config (config.cpp), Controller
// (controller.cpp), studies and runs (study.cpp), the design engine (design.cpp), the
// Monte Carlo campaign (campaign.cpp).
#pragma once

#include <string>

#include <pybind11/pybind11.h>

#include "dpc/dpc.h"

namespace dpc::python {

namespace py = pybind11;

void bind_config(py::module_ &m);
void bind_controller(py::module_ &m);
void bind_study(py::module_ &m);
void bind_design(py::module_ &m);
void bind_campaign(py::module_ &m);

/// The dpc_mode_t of a name "proposed", "dob-hold", ...; ValueError naming `name` otherwise.
dpc_mode_t mode_from_name(const std::string &mode, const char *name);

}  // namespace dpc::python
