// The design engine (host side, double), as dpc_design runs it on a design file: the made
// design as a Study (what --study writes) and its exact margins and flying qualities as the
// dict of --report. Refusals are dpc.DesignError with dpc_design's own message.
#include <string>

#include "bindings.hpp"
#include "design_build.hpp"
#include "design_file.hpp"
#include "design_report.hpp"
#include "errors.hpp"
#include "flying_qualities.hpp"
#include "margins.hpp"

namespace dpc::python {

namespace {

using design::BuiltDesign;
using design::DesignFile;

/// Reads and makes the design of `path`, as dpc_design does before it reports.
void make_design(const std::string &path, DesignFile &f, BuiltDesign &built) {
    std::string error = design::read_design_file(path, f);
    if (error.empty()) error = design::build_design(f, built);
    if (!error.empty()) raise_design_error(error);
}

std::string margins_report(const std::string &path) {
    DesignFile f;
    BuiltDesign built;
    make_design(path, f, built);
    std::string report, error;
    {
        py::gil_scoped_release unlocked;
        const design::PlantFamily family{f.study.study.model, f.study.study.discretization};
        const design::Margins margins = design::margins_all_modes(built.design, family);
        if (margins.error.empty())
            report = design::margins_json(margins, design::flying_qualities_all_modes(built.design, family, f.required));
        else
            error = path + ": margins: " + margins.error;
    }
    if (!error.empty()) raise_design_error(error);
    return report;
}

}  // namespace

void bind_design(py::module_ &m) {
    m.def(
        "design",
        [](const std::string &path) {
            DesignFile f;
            BuiltDesign built;
            make_design(path, f, built);
            return f.study;
        },
        py::arg("path"), "The design file's made design, as the study dpc_design --study writes");
    m.def("margins_json", &margins_report, py::arg("path"), "dpc_design --report's JSON text");
}

}  // namespace dpc::python
