#include "errors.hpp"

#include "float_input.hpp"

namespace dpc::python {

void raise_status(dpc_status_t status, const std::string &where, const float *safe_command,
                  const std::string &message) {
    const char *sentence = dpc_status_str(status);
    const std::string text = message.empty() ? where + ": " + sentence : message;
    py::object u = safe_command == nullptr ? py::none() : py::object(float_array(safe_command, {3}));
    const py::object error =
        py::module_::import("dpc._errors").attr("error_for")(static_cast<int>(status), sentence, text, u);
    PyErr_SetObject(py::type::handle_of(error).ptr(), error.ptr());
    throw py::error_already_set();
}

namespace {

[[noreturn]] void raise_named(const char *exception, const std::string &message) {
    const py::object error = py::module_::import("dpc._errors").attr(exception)(message);
    PyErr_SetObject(py::type::handle_of(error).ptr(), error.ptr());
    throw py::error_already_set();
}

}  // namespace

void raise_study_error(const std::string &message) { raise_named("StudyError", message); }

void raise_design_error(const std::string &message) { raise_named("DesignError", message); }

}  // namespace dpc::python
