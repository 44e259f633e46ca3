// dpc.Config: dpc_config_t field by field. Matrices and vectors are float32 numpy views of
// the struct (writable in place, shapes as the C API's row-major layout: A (6, 6), B (6, 3),
// K and L (3, 6), Md, u_min, u_max (3,)); assigning one goes through read_floats' rule.
#include <cstdint>

#include "bindings.hpp"
#include "errors.hpp"
#include "float_input.hpp"

namespace dpc::python {

namespace {

dpc_config_t &config_of(py::handle self) { return self.cast<dpc_config_t &>(); }

/// A matrix or vector field: read as a view, written by value.
template <std::size_t N>
void matrix_field(py::class_<dpc_config_t> &c, const char *name, float (dpc_config_t::*field)[N],
                  Shape shape, const char *doc) {
    const std::string arg = std::string("Config.") + name;
    c.def_property(
        name, [field, shape](py::object self) { return float_view(config_of(self).*field, shape, self); },
        [field, shape, arg](dpc_config_t &cfg, py::handle v) { read_floats(v, arg.c_str(), shape, cfg.*field); }, doc);
}

void float_field(py::class_<dpc_config_t> &c, const char *name, float dpc_config_t::*field, const char *doc) {
    const std::string arg = std::string("Config.") + name;
    c.def_property(
        name, [field](const dpc_config_t &cfg) { return cfg.*field; },
        [field, arg](dpc_config_t &cfg, py::handle v) { cfg.*field = read_float(v, arg.c_str()); }, doc);
}

template <typename Int>
void count_field(py::class_<dpc_config_t> &c, const char *name, Int dpc_config_t::*field, const char *doc) {
    const std::string arg = std::string("Config.") + name;
    c.def_property(
        name, [field](const dpc_config_t &cfg) { return static_cast<std::uint32_t>(cfg.*field); },
        [field, arg](dpc_config_t &cfg, py::handle v) {
            cfg.*field = static_cast<Int>(read_count(v, arg.c_str(), std::numeric_limits<Int>::max()));
        },
        doc);
}

}  // namespace

dpc_mode_t mode_from_name(const std::string &mode, const char *name) {
    for (int i = DPC_MODE_PROPOSED; i <= DPC_MODE_NONE; ++i)
        if (mode == dpc_mode_str(static_cast<dpc_mode_t>(i))) return static_cast<dpc_mode_t>(i);
    throw py::value_error(std::string(name) + ": expected proposed, dob-hold, corrected, classic or none, got '" + mode +
                          "'");
}

void bind_config(py::module_ &m) {
    py::class_<dpc_config_t> c(m, "Config", "dpc_config_t: the controller configuration (float, SI units)");
    c.def(py::init([]() { return dpc_config_t{}; }), "All zeros (mode proposed): set every field before use");
    c.def("copy", [](const dpc_config_t &cfg) { return cfg; }, "An independent copy");
    float_field(c, "T", &dpc_config_t::T, "[s] sample period");
    count_field(c, "delay_steps", &dpc_config_t::delay_steps, "[samples] input delay h");
    matrix_field(c, "A", &dpc_config_t::A, {6, 6}, "discrete state matrix (6, 6)");
    matrix_field(c, "B", &dpc_config_t::B, {6, 3}, "discrete input matrix (6, 3)");
    matrix_field(c, "K", &dpc_config_t::K, {3, 6}, "feedback gain (3, 6)");
    matrix_field(c, "L", &dpc_config_t::L, {3, 6}, "observer gain (3, 6)");
    matrix_field(c, "Md", &dpc_config_t::Md, {3}, "[input units] known constant disturbance (trim)");
    count_field(c, "predictor_order", &dpc_config_t::predictor_order, "r");
    float_field(c, "omega0", &dpc_config_t::omega0, "[rad/s] predictor pole");
    c.def_property(
        "mode", [](const dpc_config_t &cfg) { return std::string(dpc_mode_str(cfg.mode)); },
        [](dpc_config_t &cfg, const std::string &v) { cfg.mode = mode_from_name(v, "Config.mode"); },
        "proposed, dob-hold, corrected, classic or none");
    matrix_field(c, "u_min", &dpc_config_t::u_min, {3}, "[input units] lower input limits (-inf: none)");
    matrix_field(c, "u_max", &dpc_config_t::u_max, {3}, "[input units] upper input limits (+inf: none)");
    float_field(c, "filter_pole", &dpc_config_t::filter_pole, "[-] robustness filter pole, 0 <= p < 1");
    count_field(c, "max_dropouts", &dpc_config_t::max_dropouts, "[samples] dropouts bridged in a row");
    m.def(
        "paper_config",
        []() {
            dpc_config_t cfg{};
            dpc_config_paper(&cfg);
            return cfg;
        },
        "dpc_config_paper: the paper's Sec. IV configuration");
    m.def(
        "delay_steps",
        [](py::handle delay_s, py::handle T) {
            std::uint16_t h = 0;
            const dpc_status_t s = dpc_delay_steps(read_float(delay_s, "delay_s"), read_float(T, "T"), &h);
            if (s != DPC_OK) raise_status(s, "delay_steps");
            return h;
        },
        py::arg("delay_s"), py::arg("T"), "dpc_delay_steps: h = delay_s / T, whole within float rounding");
}

}  // namespace dpc::python
