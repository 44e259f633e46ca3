// A rejected C API call as a Python exception: dpc.Error, or its subclass for the status
// (dpc/_errors.py names them), carrying the status code, dpc_status_str's sentence and,
// for a rejected step, the safe command the C API wrote.
#pragma once

#include <string>

#include <pybind11/pybind11.h>

#include "dpc/dpc.h"

namespace dpc::python {

namespace py = pybind11;

/// Raises the exception of `status` with the message "<where>: <sentence>" (or `message`
/// when given: a study's rejection names its keys). `safe_command` (3 floats) or nullptr.
[[noreturn]] void raise_status(dpc_status_t status, const std::string &where, const float *safe_command = nullptr,
                               const std::string &message = "");

/// Raises dpc.StudyError (a ValueError) with the study reader's message.
[[noreturn]] void raise_study_error(const std::string &message);

/// Raises dpc.DesignError (a ValueError) with dpc_design's message.
[[noreturn]] void raise_design_error(const std::string &message);

}  // namespace dpc::python
