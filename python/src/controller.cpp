// dpc.Controller: one dpc_t, driven through the C API as firmware drives it. A rejected
// call raises (errors.hpp) and leaves the dpc_t as the C API leaves it.
#include <memory>

#include "bindings.hpp"
#include "errors.hpp"
#include "float_input.hpp"

namespace dpc::python {

namespace {

struct Controller {
    dpc_t ctl;  // first member: dpc_t's own alignment, which aligned new honours
    dpc_config_t config;
};

std::unique_ptr<Controller> make_controller(const dpc_config_t &cfg) {
    auto c = std::make_unique<Controller>();
    const dpc_status_t s = dpc_init(&c->ctl, &cfg);
    if (s != DPC_OK) raise_status(s, "Controller");
    c->config = cfg;
    return c;
}

/// Reads the optional feedforward: nullptr when None.
const float *read_feedforward(py::handle u_ff, float (&buffer)[3]) {
    if (u_ff.is_none()) return nullptr;
    read_floats(u_ff, "u_ff", {3}, buffer);
    return buffer;
}

/// The command, or the raised status with the safe command and the argument it concerns.
py::array_t<float> result(dpc_status_t s, const char *where, const float (&u)[3]) {
    if (s == DPC_OK) return float_array(u, {3});
    const char *argument = s == DPC_ERR_NONFINITE_STATE       ? ": x"
                           : s == DPC_ERR_NONFINITE_REFERENCE   ? ": x_ref"
                           : s == DPC_ERR_NONFINITE_FEEDFORWARD ? ": u_ff"
                                                                : "";
    raise_status(s, std::string(where) + argument, u);
}

py::dict telemetry(const Controller &c) {
    dpc_telemetry_t t{};
    const dpc_status_t s = dpc_telemetry(&c.ctl, &t);
    if (s != DPC_OK) raise_status(s, "Controller.telemetry");
    py::dict d;
    d["dhat"] = float_array(t.dhat, {3});
    d["dpred"] = float_array(t.dpred, {3});
    d["chi"] = float_array(t.chi, {6});
    d["xp"] = float_array(t.xp, {6});
    d["u"] = float_array(t.u, {3});
    d["steps"] = t.steps;
    d["dropouts"] = t.dropouts;
    return d;
}

}  // namespace

void bind_controller(py::module_ &m) {
    py::class_<Controller>(m, "Controller", "One controller (dpc_t) over the C API")
        .def(py::init(&make_controller), py::arg("config"), "dpc_init: validates config and resets")
        .def(
            "step",
            [](Controller &c, py::handle x, py::handle x_ref, py::handle u_ff) {
                float xs[6], refs[6], ff[3], u[3];
                read_floats(x, "x", {6}, xs);
                read_floats(x_ref, "x_ref", {6}, refs);
                const float *ffp = read_feedforward(u_ff, ff);
                return result(dpc_step(&c.ctl, xs, refs, ffp, u), "Controller.step", u);
            },
            py::arg("x"), py::arg("x_ref"), py::arg("u_ff") = py::none(),
            "dpc_step: the command u(k) (float32 (3,)) for x(k) and x_ref = x_d(k + lead)")
        .def(
            "step_dropout",
            [](Controller &c, py::handle x_ref, py::handle u_ff) {
                float refs[6], ff[3], u[3];
                read_floats(x_ref, "x_ref", {6}, refs);
                const float *ffp = read_feedforward(u_ff, ff);
                return result(dpc_step_dropout(&c.ctl, refs, ffp, u), "Controller.step_dropout", u);
            },
            py::arg("x_ref"), py::arg("u_ff") = py::none(), "dpc_step_dropout: a sample without measurement")
        .def("reset", [](Controller &c) { dpc_reset(&c.ctl); }, "dpc_reset: back to sample 0")
        .def(
            "switch",
            [](Controller &c, const dpc_config_t &next) {
                const dpc_status_t s = dpc_switch_config(&c.ctl, &next);
                if (s != DPC_OK) raise_status(s, "Controller.switch");  // the controller runs on unchanged
                c.config = next;
            },
            py::arg("config"),
            "dpc_switch_config: another design from the next step on, without a bump (same mode, delay and T)")
        .def("telemetry", &telemetry, "dpc_telemetry: what the last accepted step computed (a dict)")
        .def(
            "safe_command",
            [](const Controller &c) {
                float u[3];
                const dpc_status_t s = dpc_safe_command(&c.ctl, u);
                if (s != DPC_OK) raise_status(s, "Controller.safe_command");
                return float_array(u, {3});
            },
            "dpc_safe_command: the command a rejected step returns")
        .def(
            "_native_steps",
            [](Controller &c, py::handle x, py::handle x_ref, long n) {
                // The benchmark's baseline: n steps with no Python in between.
                float xs[6], refs[6], u[3] = {0, 0, 0};
                read_floats(x, "x", {6}, xs);
                read_floats(x_ref, "x_ref", {6}, refs);
                dpc_status_t s = DPC_OK;
                for (long i = 0; i < n && s == DPC_OK; ++i) s = dpc_step(&c.ctl, xs, refs, nullptr, u);
                return result(s, "Controller._native_steps", u);
            },
            py::arg("x"), py::arg("x_ref"), py::arg("n"))
        .def_property_readonly("config", [](const Controller &c) { return c.config; }, "A copy of the configuration")
        .def_property_readonly(
            "reference_lead",
            [](const Controller &c) {
                std::uint16_t lead = 0;
                const dpc_status_t s = dpc_reference_lead(c.config.mode, c.config.delay_steps, &lead);
                if (s != DPC_OK) raise_status(s, "Controller.reference_lead");
                return lead;
            },
            "[samples] dpc_reference_lead: x_ref = x_d(k + lead)");
}

}  // namespace dpc::python
