#include "design_schedule.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "design_section.hpp"
#include "observer_design.hpp"
#include "sim/study_controller.hpp"
#include "strict_json.hpp"
#include "study_file.hpp"

namespace dpc::sim {

std::string read_scheduled_design(const std::string &path, Study<double> &design) {
    LoadedStudy read;
    std::string section;
    const std::string error = read_study_file_with_section(path, "design", read, section);
    if (!error.empty()) return error;
    Study<double> &s = read.study;
    if (section.empty()) {
        design = s;
        return "";
    }
    using namespace strict_json;
    try {
        const json j = json::parse(section);
        Object o(j, "design");
        if (o.find("lqr") != nullptr)
            fail("design.lqr", "a scheduled design needs its K given in controller.K (dpc_design --header prints it)");
        for (const char *tool_key : {"description", "required_margins", "search"}) o.find(tool_key);  // dpc_design's
        if (const json *v = o.find("observer_eigenvalues")) {
            std::ifstream in(path, std::ios::binary);
            std::stringstream text;
            text << in.rdbuf();
            check_not_given(json::parse(text.str(), nullptr, true, true), "L", "observer_eigenvalues");
            const design::VecU mu = read_observer_eigenvalues(*v, o.key_path("observer_eigenvalues"));
            ControllerParams<double, 6, 3> model;
            const Status st = study_controller_params<double>(s, model);
            if (!ok(st)) fail("model", status_string(st));
            const std::string why = design::observer_gain_from_eigenvalues(model.B, mu, s.controller.L);
            if (!why.empty()) fail(o.key_path("observer_eigenvalues"), why);
        }
        o.finish();
    } catch (const FileError &e) {
        return path + ": " + e.where + ": " + e.what;
    }
    design = s;
    return "";
}

}  // namespace dpc::sim
