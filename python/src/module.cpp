// _dpc: the compiled half of the dpc package (python/dpc/__init__.py is the other).
#include "bindings.hpp"

PYBIND11_MODULE(_dpc, m) {
    m.doc() = "dpc over its C API (float) and its study engine (double); import dpc, not _dpc";
    m.attr("NX") = DPC_NX;
    m.attr("NU") = DPC_NU;
    m.attr("MAX_DELAY") = DPC_MAX_DELAY;
    m.attr("MAX_ORDER") = DPC_MAX_ORDER;
    m.def("status_str", [](int status) { return dpc_status_str(static_cast<dpc_status_t>(status)); },
          "dpc_status_str: the sentence of a status code");
    dpc::python::bind_config(m);
    dpc::python::bind_controller(m);
    dpc::python::bind_study(m);
    dpc::python::bind_design(m);
    dpc::python::bind_campaign(m);
}
