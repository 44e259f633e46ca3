#include "study_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "csv_table.hpp"
#include "strict_json.hpp"
#include "sim/mode_names.hpp"
#include "sim/paper_study.hpp"
#include "sim/study_controller.hpp"
#include "simulation.hpp"

namespace dpc::sim {

namespace {

using namespace strict_json;
using ordered = nlohmann::ordered_json;  // the writer keeps the schema's key order
namespace fs = std::filesystem;

// ----- the helicopter ------------------------------------------------------------------

struct HeliKey {
    const char *key;       ///< as the file spells it
    const char *field;     ///< as HeliParams (and validate_heli_params) spell it
    double HeliParams<double>::*member;
};
const HeliKey kHeliKeys[] = {
    {"Ixx_kg_m2", "Ixx", &HeliParams<double>::Ixx},
    {"Iyy_kg_m2", "Iyy", &HeliParams<double>::Iyy},
    {"Izz_kg_m2", "Izz", &HeliParams<double>::Izz},
    {"Ixz_kg_m2", "Ixz", &HeliParams<double>::Ixz},
    {"K_beta_N_m_rad", "K_beta", &HeliParams<double>::K_beta},
    {"I_beta_kg_m2", "I_beta", &HeliParams<double>::I_beta},
    {"gamma_beta", "gamma_beta", &HeliParams<double>::gamma_beta},
    {"S_beta", "S_beta", &HeliParams<double>::S_beta},
    {"h_R_m", "h_R", &HeliParams<double>::h_R},
    {"l_T_m", "l_T", &HeliParams<double>::l_T},
    {"n_blades", "n_blades", &HeliParams<double>::n_blades},
    {"mass_kg", "mass", &HeliParams<double>::mass},
    {"gravity_m_s2", "gravity", &HeliParams<double>::gravity},
    {"C_mr_N_m", "C_mr", &HeliParams<double>::C_mr},
};

const char *heli_expectation(const std::string &field) {
    if (field == "Ixz") return "a product of inertia with Ixx Izz > Ixz^2 (a positive definite inertia tensor)";
    if (field == "K_beta") return "a hub stiffness > 0 with a positive net flapping stiffness (N_b/2) K_beta + m g h_R";
    if (field == "n_blades") return "a whole number >= 1";
    if (field == "gravity") return "a number >= 0";
    return "a number > 0";
}

/// Reads the keys present over `h` (the defaults), then validates the whole helicopter
/// with the core's own rule, naming the key of the first field it rejects.
void read_heli(const json &j, const std::string &path, HeliParams<double> &h) {
    Object o(j, path);
    for (const HeliKey &k : kHeliKeys)
        if (const json *v = o.find(k.key)) h.*k.member = number(*v, o.key_path(k.key));
    o.finish();
    const char *culprit = nullptr;
    if (!ok(validate_heli_params(h, &culprit)))
        for (const HeliKey &k : kHeliKeys)
            if (culprit != nullptr && std::strcmp(k.field, culprit) == 0)
                fail(o.key_path(k.key), std::string("expected ") + heli_expectation(k.field) + ", got " +
                                            json(h.*k.member).dump());
}

ordered heli_to_json(const HeliParams<double> &h) {
    ordered j = ordered::object();
    for (const HeliKey &k : kHeliKeys) j[k.key] = h.*k.member;
    return j;
}

// ----- matrices and vectors ------------------------------------------------------------

template <int R, int C>
ordered matrix_to_json(const Eigen::Matrix<double, R, C> &m) {
    ordered rows = ordered::array();
    for (int r = 0; r < R; ++r) {
        ordered row = ordered::array();
        for (int c = 0; c < C; ++c) row.push_back(m(r, c));
        rows.push_back(row);
    }
    return rows;
}

/// Three input limits; null is "no limit" (the infinity of that side).
Eigen::Vector3d limits(const json &j, const std::string &where, bool upper) {
    if (!j.is_array() || j.size() != 3)
        fail(where, "expected 3 limits (numbers, or null for none), got " +
                        (j.is_array() ? std::to_string(j.size()) + " entries" : type_name(j)));
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
        const json &e = j[static_cast<size_t>(i)];
        v(i) = e.is_null() ? (upper ? HUGE_VAL : -HUGE_VAL) : number(e, where + "[" + std::to_string(i) + "]");
    }
    return v;
}
ordered limits_to_json(const Eigen::Vector3d &v) {
    ordered a = ordered::array();
    for (int i = 0; i < 3; ++i) a.push_back(std::isfinite(v(i)) ? ordered(v(i)) : ordered(nullptr));
    return a;
}

// ----- signals -------------------------------------------------------------------------

const std::vector<std::string> kTermKinds = {"constant", "step", "ramp", "sine"};

SignalTerm<double> read_term(const json &j, const std::string &where) {
    Object o(j, where);
    const std::string kind = one_of(o.require("kind", "a term's kind"), o.key_path("kind"), kTermKinds);
    SignalTerm<double> t;
    if (kind == "constant") {
        t.kind = TermKind::Constant;
        t.value = number(o.require("value", "a constant needs value"), o.key_path("value"));
    } else if (kind == "step") {
        t.kind = TermKind::Step;
        t.time_s = number(o.require("time_s", "a step needs time_s and value"), o.key_path("time_s"));
        t.value = number(o.require("value", "a step needs time_s and value"), o.key_path("value"));
    } else if (kind == "ramp") {
        t.kind = TermKind::Ramp;
        t.time_s = number(o.require("time_s", "a ramp needs time_s and slope_per_s"), o.key_path("time_s"));
        t.value = number(o.require("slope_per_s", "a ramp needs time_s and slope_per_s"), o.key_path("slope_per_s"));
    } else {
        t.kind = TermKind::Sine;
        t.value = number(o.require("amplitude", "a sine needs amplitude and frequency_Hz or cycles_per_sample"),
                         o.key_path("amplitude"));
        const json *hz = o.find("frequency_Hz");
        const json *per_sample = o.find("cycles_per_sample");
        if ((hz == nullptr) == (per_sample == nullptr))
            fail(where, "a sine needs exactly one of frequency_Hz and cycles_per_sample");
        t.per_sample = per_sample != nullptr;
        t.frequency = t.per_sample ? number(*per_sample, o.key_path("cycles_per_sample"))
                                   : number(*hz, o.key_path("frequency_Hz"));
        if (const json *phase = o.find("phase_rad")) t.phase_rad = number(*phase, o.key_path("phase_rad"));
    }
    o.finish();
    return t;
}

ordered term_to_json(const SignalTerm<double> &t) {
    switch (t.kind) {
        case TermKind::Constant: return {{"kind", "constant"}, {"value", t.value}};
        case TermKind::Step: return {{"kind", "step"}, {"time_s", t.time_s}, {"value", t.value}};
        case TermKind::Ramp: return {{"kind", "ramp"}, {"time_s", t.time_s}, {"slope_per_s", t.value}};
        case TermKind::Sine: break;
    }
    ordered j = {{"kind", "sine"}, {"amplitude", t.value}};
    j[t.per_sample ? "cycles_per_sample" : "frequency_Hz"] = t.frequency;
    j["phase_rad"] = t.phase_rad;
    return j;
}

Signal<double> read_terms(const json &j, const std::string &where) {
    if (!j.is_array()) fail(where, "expected an array of terms, got " + type_name(j));
    if (j.size() > static_cast<size_t>(Signal<double>::kMaxTerms))
        fail(where, "expected at most " + std::to_string(Signal<double>::kMaxTerms) + " terms, got " +
                        std::to_string(j.size()));
    Signal<double> s;
    for (size_t i = 0; i < j.size(); ++i) s.add(read_term(j[i], where + "[" + std::to_string(i) + "]"));
    return s;
}

ordered terms_to_json(const Signal<double> &s) {
    ordered a = ordered::array();
    for (int i = 0; i < s.term_count(); ++i) a.push_back(term_to_json(s.term(i)));
    return a;
}

const char *const kAngleKeys[3] = {"phi", "theta", "psi"};
const char *const kRateKeys[3] = {"p", "q", "r"};
const char *const kChannelKeys[3] = {"d1", "d2", "d3"};

/// A CSV table into the study's storage; `where` is the key, for an unreadable file.
std::shared_ptr<const std::vector<double>> load_table(const json &path_json, const std::string &where,
                                                      const std::string &base_dir,
                                                      const std::vector<std::vector<std::string>> &headers,
                                                      std::string &path, size_t &columns, long &rows) {
    if (!path_json.is_string() || path_json.get<std::string>().empty())
        fail(where, "expected the path of a CSV file, got " + type_name(path_json));
    const fs::path p = path_json.get<std::string>();
    // absolute, so that a study file written elsewhere (dpc_sim's DIR/study.json) still finds it
    path = fs::absolute(p.is_absolute() || base_dir.empty() ? p : fs::path(base_dir) / p).lexically_normal().string();
    CsvTable table;
    const std::string error = read_csv_table(path, headers, table);
    if (!error.empty()) {
        if (error.rfind(path, 0) == 0) throw FileError{"", error};  // names the CSV file and line itself
        fail(where, error);
    }
    columns = table.columns;
    rows = table.rows;
    return std::make_shared<const std::vector<double>>(std::move(table.values));
}

void read_reference(const json &j, const std::string &base_dir, LoadedStudy &out) {
    Object o(j, "reference");
    ReferenceSignals<double> r;
    if (const json *csv = o.find("csv")) {
        for (const char *k : kAngleKeys)
            if (o.has(k)) fail(o.key_path(k), "a reference is either a csv table or terms, not both");
        for (const char *k : kRateKeys)
            if (o.has(k)) fail(o.key_path(k), "a reference is either a csv table or terms, not both");
        size_t columns = 0;
        long rows = 0;
        auto data = load_table(*csv, o.key_path("csv"), base_dir,
                               {{"phi", "theta", "psi"}, {"phi", "theta", "psi", "p", "q", "r"}},
                               out.reference_csv, columns, rows);
        for (int a = 0; a < 3; ++a) {
            r.angle[a].set_table({data->data() + a, rows, static_cast<int>(columns)});
            r.rate_given[a] = columns == 6;
            if (r.rate_given[a]) r.rate[a].set_table({data->data() + 3 + a, rows, 6});
        }
        out.tables.push_back(data);
    } else {
        out.reference_csv.clear();
        for (int a = 0; a < 3; ++a)
            if (const json *t = o.find(kAngleKeys[a])) r.angle[a] = read_terms(*t, o.key_path(kAngleKeys[a]));
        for (int a = 0; a < 3; ++a) {
            if (const json *t = o.find(kRateKeys[a])) {
                r.rate[a] = read_terms(*t, o.key_path(kRateKeys[a]));
                r.rate_given[a] = true;
            }
        }
    }
    o.finish();
    out.study.reference = r;
}

void read_disturbance(const json &j, const std::string &base_dir, LoadedStudy &out) {
    Object o(j, "disturbance");
    DisturbanceSignals<double> d;
    const bool any_channel = o.has("d1") || o.has("d2") || o.has("d3");
    if (const json *csv = o.find("csv")) {
        if (any_channel || o.has("all")) fail(o.key_path("csv"), "a disturbance is either a csv table or terms, not both");
        size_t columns = 0;
        long rows = 0;
        auto data = load_table(*csv, o.key_path("csv"), base_dir, {{"d1", "d2", "d3"}}, out.disturbance_csv, columns, rows);
        for (int c = 0; c < 3; ++c) d.channel[c].set_table({data->data() + c, rows, 3});
        out.tables.push_back(data);
    } else {
        out.disturbance_csv.clear();
        if (const json *all = o.find("all")) {
            if (any_channel) fail(o.key_path("all"), "give the terms of every channel (all) or per channel (d1, d2, d3), not both");
            const Signal<double> s = read_terms(*all, o.key_path("all"));
            for (Signal<double> &c : d.channel) c = s;
        }
        for (int c = 0; c < 3; ++c)
            if (const json *t = o.find(kChannelKeys[c])) d.channel[c] = read_terms(*t, o.key_path(kChannelKeys[c]));
    }
    o.finish();
    out.study.disturbance = d;
}

// ----- the whole study -----------------------------------------------------------------

const std::vector<std::string> kDiscretizations = {"euler", "zoh"};
std::vector<std::string> plant_kind_names() {
    std::vector<std::string> names;
    for (PlantKind k : kPlantKinds) names.push_back(plant_kind_name(k));
    return names;
}

Discretization discretization_from(const std::string &name) {
    return name == "euler" ? Discretization::Euler : Discretization::ZeroOrderHold;
}

/// The schedule's design path as the file wrote it, for messages.
std::string quoted(const json &path) { return path.dump(); }

/// Where a design may differ from the scenario's controller: not in what a switch keeps.
void check_switchable(const Study<double> &scenario, const Study<double> &design, const json &path,
                      const std::string &where) {
    const auto differs = [&](const char *key, double theirs, double ours, const char *why) {
        if (!(theirs == ours))
            fail(where, "design file " + quoted(path) + " has " + key + " " + json(theirs).dump() + ", the scenario " +
                            json(ours).dump() + ": " + why);
    };
    differs("sample_period_s", design.sample_period_s, scenario.sample_period_s,
            "a switch keeps the sample period (a new loop rate is a new controller)");
    differs("delay_s", design.delay_s, scenario.delay_s, "a switch keeps the delay (the plant's, not the design's)");
    if (design.controller.mode != scenario.controller.mode)
        fail(where, "design file " + quoted(path) + " has controller.mode \"" + mode_name(design.controller.mode) +
                        "\", the scenario \"" + mode_name(scenario.controller.mode) +
                        "\": a switch keeps the mode (another mode is another controller)");
}

/// controller.schedule: [{"time_s": t, "design": "file.json"}, ...], times increasing (at
/// least a sample apart) within the run, design paths relative to base_dir.
void read_schedule(const json &j, const std::string &where, const std::string &base_dir, const Study<double> &s,
                   DesignSchedule &out) {
    if (!j.is_array()) fail(where, "expected an array of {\"time_s\": t, \"design\": \"file.json\"}, got " + type_name(j));
    const double T = s.sample_period_s, run_s = T * static_cast<double>(s.steps);
    DesignSchedule schedule;
    for (size_t i = 0; i < j.size(); ++i) {
        Object entry(j[i], where + "[" + std::to_string(i) + "]");
        const std::string why = "an entry needs time_s and design";
        const json &time = entry.require("time_s", why);
        const json &path = entry.require("design", why);
        entry.finish();
        ScheduledDesign d;
        d.time_s = number(time, entry.key_path("time_s"));
        if (!(d.time_s >= 0 && d.time_s < run_s))
            fail(entry.key_path("time_s"), "expected a time within the run, 0 <= t < " + json(run_s).dump() +
                                               " s (steps * sample_period_s), got " + time.dump());
        const double samples = d.time_s / T;
        d.sample = std::lround(samples);
        if (std::fabs(samples - static_cast<double>(d.sample)) > 1e-9 * std::max(1.0, samples))
            d.sample = static_cast<long>(std::ceil(samples));
        if (!schedule.empty() && !(d.sample > schedule.back().sample))
            fail(entry.key_path("time_s"), "expected a time after the previous entry's " +
                                               json(schedule.back().time_s).dump() +
                                               " s (at least one sample later), got " + time.dump());
        if (!path.is_string() || path.get<std::string>().empty())
            fail(entry.key_path("design"), "expected the path of a design file, got " + type_name(path));
        const fs::path p = path.get<std::string>();
        d.path = fs::absolute(p.is_absolute() || base_dir.empty() ? p : fs::path(base_dir) / p).lexically_normal().string();
        std::error_code ec;
        if (!fs::is_regular_file(d.path, ec))
            fail(entry.key_path("design"), "no design file " + quoted(path) + " (looked for " + d.path + ")");
        const std::string error = read_scheduled_design(d.path, d.design);
        if (!error.empty()) fail(entry.key_path("design"), "design file " + quoted(path) + " refused: " + error);
        check_switchable(s, d.design, path, entry.key_path("design"));
        schedule.push_back(std::move(d));
    }
    out = std::move(schedule);
}

void read_controller(const json &j, const std::string &base_dir, LoadedStudy &out) {
    Study<double> &s = out.study;
    Object o(j, "controller");
    ControllerSettings<double> &c = s.controller;
    if (const json *v = o.find("mode")) {
        mode_from_name(one_of(*v, o.key_path("mode"), mode_names()), c.mode);
    }
    if (const json *v = o.find("K")) c.K = matrix<3, 6>(*v, o.key_path("K"));
    if (const json *v = o.find("L")) c.L = matrix<3, 6>(*v, o.key_path("L"));
    if (const json *v = o.find("predictor_order"))
        c.predictor_order = static_cast<int>(integer_in(*v, o.key_path("predictor_order"), 0, 255));
    if (const json *v = o.find("omega0_rad_s")) c.omega0_rad_s = positive(*v, o.key_path("omega0_rad_s"));
    if (const json *v = o.find("u_min")) c.u_min = limits(*v, o.key_path("u_min"), false);
    if (const json *v = o.find("u_max")) c.u_max = limits(*v, o.key_path("u_max"), true);
    if (const json *v = o.find("feedforward")) c.feedforward = boolean(*v, o.key_path("feedforward"));
    if (const json *v = o.find("filter_pole"))
        c.filter_pole = number_in(*v, o.key_path("filter_pole"), 0, 1, false, true, "a pole p with 0 <= p < 1");
    if (const json *v = o.find("max_dropouts"))
        c.max_dropouts = static_cast<std::uint32_t>(integer_in(*v, o.key_path("max_dropouts"), 0, 65535));
    if (const json *v = o.find("schedule")) read_schedule(*v, o.key_path("schedule"), base_dir, s, out.schedule);
    o.finish();
    for (int i = 0; i < 3; ++i)
        if (!(c.u_min(i) <= c.u_max(i)))
            fail(o.key_path("u_min") + "[" + std::to_string(i) + "]", "expected u_min <= u_max");
}

void read_plant(const json &j, Study<double> &s) {
    Object o(j, "plant");
    PlantSettings<double> &p = s.plant;
    if (const json *v = o.find("kind")) {
        const std::string name = one_of(*v, o.key_path("kind"), plant_kind_names());
        for (PlantKind k : kPlantKinds)
            if (name == plant_kind_name(k)) p.kind = k;
    }
    if (const json *v = o.find("heli")) read_heli(*v, o.key_path("heli"), p.heli);
    if (const json *v = o.find("delay_s"))
        p.delay_s = number_in(*v, o.key_path("delay_s"), 0, HUGE_VAL, false, true, "a delay >= 0 [s]");
    if (const json *v = o.find("discretization"))
        p.discretization = discretization_from(one_of(*v, o.key_path("discretization"), kDiscretizations));
    if (const json *v = o.find("input_gain")) p.input_gain = positive(*v, o.key_path("input_gain"));
    if (const json *v = o.find("servo_tau_s"))
        p.servo_tau_s = number_in(*v, o.key_path("servo_tau_s"), 0, HUGE_VAL, false, true, "a time constant >= 0 [s]");
    o.finish();
}

void read_measurement(const json &j, Study<double> &s) {
    Object o(j, "measurement");
    MeasurementSettings<double> &m = s.measurement;
    if (const json *v = o.find("noise_angle_rad"))
        m.noise_angle_rad = number_in(*v, o.key_path("noise_angle_rad"), 0, HUGE_VAL, false, true, "a standard deviation >= 0 [rad]");
    if (const json *v = o.find("noise_rate_rad_s"))
        m.noise_rate_rad_s = number_in(*v, o.key_path("noise_rate_rad_s"), 0, HUGE_VAL, false, true, "a standard deviation >= 0 [rad/s]");
    if (const json *v = o.find("noise_seed")) {
        if (!v->is_number_unsigned()) fail(o.key_path("noise_seed"), "expected an integer in 0..2^64-1, got " + v->dump());
        m.noise_seed = v->get<std::uint64_t>();
    }
    if (const json *v = o.find("dropouts")) {
        const std::string where = o.key_path("dropouts");
        if (!v->is_array()) fail(where, "expected an array of gaps {\"first_sample\": K, \"samples\": G}, got " + type_name(*v));
        if (v->size() > static_cast<size_t>(MeasurementSettings<double>::kMaxGaps))
            fail(where, "expected at most " + std::to_string(MeasurementSettings<double>::kMaxGaps) + " gaps, got " +
                            std::to_string(v->size()));
        m.gap_count = 0;
        for (size_t i = 0; i < v->size(); ++i) {
            Object gap((*v)[i], where + "[" + std::to_string(i) + "]");
            m.gap_start[m.gap_count] = integer_in(gap.require("first_sample", "a gap needs first_sample and samples"),
                                                  gap.key_path("first_sample"), 0, 1000000);
            m.gap_length[m.gap_count] = integer_in(gap.require("samples", "a gap needs first_sample and samples"),
                                                   gap.key_path("samples"), 1, 1000000);
            gap.finish();
            ++m.gap_count;
        }
    }
    if (const json *v = o.find("dropout_handling"))
        m.dropout_handling = one_of(*v, o.key_path("dropout_handling"), {"bridge", "hold"}) == "bridge"
                                 ? DropoutHandling::Bridge
                                 : DropoutHandling::HoldLast;
    o.finish();
}

/// The whole file over the paper defaults. The model's keys are read before the plant's,
/// so that the plant's defaults are the model as the file gives it.
void read_study(const json &root, const std::string &base_dir, LoadedStudy &out) {
    Object o(root, "");
    Study<double> &s = out.study;
    if (const json *v = o.find("description"))
        if (!v->is_string()) fail("description", "expected a string, got " + type_name(*v));
    if (const json *v = o.find("sample_period_s")) s.sample_period_s = positive(*v, "sample_period_s");
    if (const json *v = o.find("delay_s")) s.delay_s = positive(*v, "delay_s");
    if (const json *v = o.find("steps")) s.steps = integer_in(*v, "steps", 1, 1000000);
    const json *plant = o.find("plant");
    const bool plant_delay_given = plant != nullptr && plant->is_object() && plant->contains("delay_s");
    const bool plant_discretization_given = plant != nullptr && plant->is_object() && plant->contains("discretization");
    if (const json *model = o.find("model")) {
        Object m(*model, "model");
        if (const json *v = m.find("heli")) read_heli(*v, "model.heli", s.model);
        if (const json *v = m.find("discretization"))
            s.discretization = discretization_from(one_of(*v, "model.discretization", kDiscretizations));
        m.finish();
    }
    s.plant.heli = s.model;  // the plant's defaults: the model as given
    if (!plant_delay_given) s.plant.delay_s = s.delay_s;
    if (!plant_discretization_given) s.plant.discretization = s.discretization;
    if (plant != nullptr) read_plant(*plant, s);
    if (const json *v = o.find("controller")) read_controller(*v, base_dir, out);
    if (const json *v = o.find("reference")) read_reference(*v, base_dir, out);
    if (const json *v = o.find("disturbance")) read_disturbance(*v, base_dir, out);
    if (const json *v = o.find("measurement")) read_measurement(*v, s);
    o.finish();
    int h = 0;
    const Status delay = study_delay_steps<double>(s, h);
    if (!ok(delay)) fail("delay_s", "expected a whole number of samples of sample_period_s (" + std::string(status_string(delay)) + ")");
}

}  // namespace

std::string read_study_json_with_section(const std::string &text, const std::string &source,
                                        const std::string &base_dir, const std::string &section, LoadedStudy &out,
                                        std::string &section_json) {
    LoadedStudy read{paper_study<double>(), {}, "", ""};
    std::string extra;
    try {
        json root = parse_strict(text);
        if (!section.empty() && root.is_object() && root.contains(section)) {
            extra = root[section].dump();
            root.erase(section);
        }
        read_study(root, base_dir, read);
    } catch (const FileError &e) {
        return e.where.empty() ? e.what : source + ": " + e.where + ": " + e.what;
    } catch (const json::parse_error &e) {
        std::string what = e.what();  // "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
        const size_t at = what.find("parse error");
        return source + ": not valid JSON: " + (at == std::string::npos ? what : what.substr(at));
    }
    out = std::move(read);
    section_json = std::move(extra);
    return "";
}

std::string read_study_json(const std::string &text, const std::string &source, const std::string &base_dir,
                            LoadedStudy &out) {
    std::string no_section;
    return read_study_json_with_section(text, source, base_dir, "", out, no_section);
}

std::string read_study_file_with_section(const std::string &path, const std::string &section, LoadedStudy &out,
                                         std::string &section_json) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return path + ": cannot read the study file (" + std::strerror(errno) + ")";
    std::stringstream text;
    text << in.rdbuf();
    return read_study_json_with_section(text.str(), path, fs::path(path).parent_path().string(), section, out,
                                        section_json);
}

std::string read_study_file(const std::string &path, LoadedStudy &out) {
    std::string no_section;
    return read_study_file_with_section(path, "", out, no_section);
}

namespace {

/// One line: `[a, b, c]` or `{"k": v, ...}` for primitives.
std::string one_line(const ordered &j) {
    if (j.is_primitive() || j.empty()) return j.dump();
    std::string out = j.is_array() ? "[" : "{";
    size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
        if (i > 0) out += ", ";
        if (j.is_object()) out += ordered(it.key()).dump() + ": ";
        out += one_line(*it);
    }
    return out + (j.is_array() ? "]" : "}");
}

/// Indented JSON with arrays of numbers (a matrix row, the limits) and the terms of a
/// signal on one line each, so that a study file reads like the schema table.
void write_pretty(const ordered &j, int indent, bool in_array, std::string &out) {
    const auto primitive = [](const ordered &e) { return e.is_primitive(); };
    const bool flat = j.is_primitive() || j.empty() || (j.is_array() && std::all_of(j.begin(), j.end(), primitive)) ||
                      (in_array && j.is_object() && std::all_of(j.begin(), j.end(), primitive));
    if (flat) {
        out += one_line(j);
        return;
    }
    const std::string pad(static_cast<size_t>(indent), ' '), inner(static_cast<size_t>(indent + 2), ' ');
    out += j.is_array() ? "[\n" : "{\n";
    size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
        out += inner;
        if (j.is_object()) out += ordered(it.key()).dump() + ": ";
        write_pretty(*it, indent + 2, j.is_array(), out);
        out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += pad + (j.is_array() ? "]" : "}");
}

}  // namespace

std::string study_to_json(const LoadedStudy &loaded) {
    const Study<double> &s = loaded.study;
    ordered j;
    j["sample_period_s"] = s.sample_period_s;
    j["delay_s"] = s.delay_s;
    j["steps"] = s.steps;
    j["model"] = {{"heli", heli_to_json(s.model)}, {"discretization", discretization_name(s.discretization)}};
    const ControllerSettings<double> &c = s.controller;
    j["controller"] = {{"mode", mode_name(c.mode)},
                       {"K", matrix_to_json<3, 6>(c.K)},
                       {"L", matrix_to_json<3, 6>(c.L)},
                       {"predictor_order", c.predictor_order},
                       {"omega0_rad_s", c.omega0_rad_s},
                       {"u_min", limits_to_json(c.u_min)},
                       {"u_max", limits_to_json(c.u_max)},
                       {"feedforward", c.feedforward},
                       {"filter_pole", c.filter_pole},
                       {"max_dropouts", c.max_dropouts}};
    if (!loaded.schedule.empty()) {
        ordered schedule = ordered::array();
        for (const ScheduledDesign &d : loaded.schedule) schedule.push_back({{"time_s", d.time_s}, {"design", d.path}});
        j["controller"]["schedule"] = schedule;
    }
    const PlantSettings<double> &p = s.plant;
    j["plant"] = {{"kind", plant_kind_name(p.kind)},
                  {"heli", heli_to_json(p.heli)},
                  {"delay_s", p.delay_s},
                  {"discretization", discretization_name(p.discretization)},
                  {"input_gain", p.input_gain},
                  {"servo_tau_s", p.servo_tau_s}};
    ordered ref = ordered::object();
    if (!loaded.reference_csv.empty()) {
        ref["csv"] = loaded.reference_csv;
    } else {
        for (int a = 0; a < 3; ++a) ref[kAngleKeys[a]] = terms_to_json(s.reference.angle[a]);
        for (int a = 0; a < 3; ++a)
            if (s.reference.rate_given[a]) ref[kRateKeys[a]] = terms_to_json(s.reference.rate[a]);
    }
    j["reference"] = ref;
    ordered dist = ordered::object();
    if (!loaded.disturbance_csv.empty()) {
        dist["csv"] = loaded.disturbance_csv;
    } else {
        for (int i = 0; i < 3; ++i) dist[kChannelKeys[i]] = terms_to_json(s.disturbance.channel[i]);
    }
    j["disturbance"] = dist;
    const MeasurementSettings<double> &m = s.measurement;
    ordered gaps = ordered::array();
    for (int i = 0; i < m.gap_count; ++i) gaps.push_back({{"first_sample", m.gap_start[i]}, {"samples", m.gap_length[i]}});
    j["measurement"] = {{"noise_angle_rad", m.noise_angle_rad},
                        {"noise_rate_rad_s", m.noise_rate_rad_s},
                        {"noise_seed", m.noise_seed},
                        {"dropouts", gaps},
                        {"dropout_handling", dropout_handling_name(m.dropout_handling)}};
    std::string out;
    write_pretty(j, 0, false, out);
    return out + "\n";
}

}  // namespace dpc::sim
