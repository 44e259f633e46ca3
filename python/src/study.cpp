// Studies and their runs (host side, double): a study file or its JSON text read by the
// study library exactly as dpc_sim --config reads it, its controller as a Config, and
// dpc.simulate's closed-loop run, whose samples are the numbers dpc_sim writes to
// trajectory.csv and prediction.csv.
#include <array>
#include <vector>

#include <pybind11/numpy.h>

#include "bindings.hpp"
#include "errors.hpp"
#include "rejection.hpp"
#include "sim/paper_study.hpp"
#include "sim/study_controller.hpp"
#include "simulation.hpp"
#include "study_file.hpp"

namespace dpc::python {

namespace {

using sim::LoadedStudy;

template <std::size_t N>
py::array_t<double> column(const std::vector<sim::Sample> &samples, std::array<double, N> sim::Sample::*field) {
    py::array_t<double> a({static_cast<py::ssize_t>(samples.size()), static_cast<py::ssize_t>(N)});
    double *out = a.mutable_data();
    for (const sim::Sample &s : samples)
        for (std::size_t i = 0; i < N; ++i) *out++ = (s.*field)[i];
    return a;
}

sim::Precision precision_from_name(const std::string &p) {
    if (p == "float") return sim::Precision::Float;
    if (p == "double") return sim::Precision::Double;
    throw py::value_error("precision: expected float or double, got '" + p + "'");
}

py::dict run(const LoadedStudy &loaded, py::object controller, const std::string &precision) {
    LoadedStudy s = loaded;
    if (!controller.is_none())
        s.study.controller.mode =
            static_cast<Mode>(mode_from_name(controller.cast<std::string>(), "controller"));
    const sim::Precision p = precision_from_name(precision);
    sim::SimResult r;
    {
        py::gil_scoped_release unlocked;
        r = sim::run_simulation(s.study, p, s.schedule);
    }
    if (!ok(r.init_status))
        raise_status(static_cast<dpc_status_t>(r.init_status), "simulate", nullptr, sim::rejection_message(r));
    const auto n = static_cast<py::ssize_t>(r.samples.size());
    py::array_t<std::int64_t> k(n);
    py::array_t<double> t(n);
    for (py::ssize_t i = 0; i < n; ++i) {
        k.mutable_data()[i] = r.samples[static_cast<std::size_t>(i)].k;
        t.mutable_data()[i] = r.samples[static_cast<std::size_t>(i)].t_s;
    }
    py::dict d;
    d["k"] = k;
    d["t"] = t;
    d["x"] = column(r.samples, &sim::Sample::x);
    d["x_d"] = column(r.samples, &sim::Sample::x_d);
    d["u"] = column(r.samples, &sim::Sample::u);
    d["d"] = column(r.samples, &sim::Sample::d);
    d["dhat"] = column(r.samples, &sim::Sample::dhat);
    d["dpred"] = column(r.samples, &sim::Sample::dpred);
    d["chi"] = column(r.samples, &sim::Sample::chi);
    d["xp"] = column(r.samples, &sim::Sample::xp);
    d["controller"] = mode_name(s.study.controller.mode);
    d["precision"] = sim::precision_name(p);
    d["delay_steps"] = r.delay_steps;
    d["stop_status"] = static_cast<int>(r.stop_status);
    d["stopped_at"] = r.stopped_at;
    d["stop_reason"] = r.stop_reason;
    d["dropout_rejections"] = r.dropout_rejections;
    return d;
}

LoadedStudy checked(const std::string &error, const LoadedStudy &s) {
    if (!error.empty()) raise_study_error(error);
    return s;
}

}  // namespace

void bind_study(py::module_ &m) {
    py::class_<LoadedStudy>(m, "Study", "A study: controller, plant, reference, disturbance, length (double)")
        .def(
            "config",
            [](const LoadedStudy &s) {
                dpc_config_t cfg{};
                const Status st = sim::study_controller_config(s.study, cfg);
                if (!ok(st)) raise_status(static_cast<dpc_status_t>(st), "Study.config");
                return cfg;
            },
            "The study's controller as the C API's configuration (float), as dpc_sim's float runs use it")
        .def("to_json", &sim::study_to_json, "The study as a complete study file")
        .def_property_readonly("controller", [](const LoadedStudy &s) { return mode_name(s.study.controller.mode); })
        .def_property_readonly("steps", [](const LoadedStudy &s) { return s.study.steps; })
        .def_property_readonly("sample_period_s", [](const LoadedStudy &s) { return s.study.sample_period_s; });
    m.def(
        "load_study",
        [](const std::string &path) {
            LoadedStudy s;
            return checked(sim::read_study_file(path, s), s);
        },
        py::arg("path"), "Reads a study file as dpc_sim --config does");
    m.def(
        "study_from_json",
        [](const std::string &text, const std::string &source, const std::string &base_dir) {
            LoadedStudy s;
            return checked(sim::read_study_json(text, source, base_dir, s), s);
        },
        py::arg("text"), py::arg("source"), py::arg("base_dir"));
    m.def("paper_study", []() { return LoadedStudy{sim::paper_study<double>(), {}, "", ""}; },
          "The paper's Sec. IV study (dpc_sim's default)");
    m.def("simulate", &run, py::arg("study"), py::arg("controller") = py::none(), py::arg("precision") = "float");
}

}  // namespace dpc::python
