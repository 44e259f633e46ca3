// Study files: the shipped paper.json is the built-in paper study bit for bit (every
// controller, float and double); a file written by study_to_json reads back to the same
// study; a reference and a disturbance given as CSV tables run exactly as the same given as
// terms; and every way a file can be wrong gives one message naming the key (or the CSV
// line) and what was expected, with nothing read.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sim/paper_study.hpp"
#include "simulation.hpp"
#include "study_file.hpp"
#include "support/shipped_files.hpp"
#include "support/temp_files.hpp"

using namespace dpc;
using namespace dpc::sim;
namespace fs = std::filesystem;
using dpc::test::fresh_temp_dir;
using dpc::test::kScenarios;
using dpc::test::write_text;

namespace {

long first_difference(const SimResult &a, const SimResult &b) {
    if (a.samples.size() != b.samples.size()) return -2;
    for (size_t k = 0; k < a.samples.size(); ++k) {
        const Sample &x = a.samples[k], &y = b.samples[k];
        if (x.x != y.x || x.x_d != y.x_d || x.u != y.u || x.d != y.d || x.dhat != y.dhat || x.dpred != y.dpred ||
            x.chi != y.chi || x.xp != y.xp)
            return static_cast<long>(k);
    }
    return -1;
}

}  // namespace

TEST_CASE("sim_host/scenarios/paper.json is the built-in paper study, bit for bit, for every controller") {
    LoadedStudy file;
    REQUIRE(read_study_file((kScenarios / "paper.json").string(), file) == "");
    const LoadedStudy builtin{paper_study<double>(), {}, "", ""};
    CHECK(study_to_json(file) == study_to_json(builtin));  // every field, written out exactly
    for (Precision precision : {Precision::Float, Precision::Double}) {
        for (int m = 0; m <= 4; ++m) {
            CAPTURE(m);
            CAPTURE(precision_name(precision));
            Study<double> a = builtin.study, b = file.study;
            a.controller.mode = b.controller.mode = static_cast<Mode>(m);
            const SimResult ra = run_simulation(a, precision), rb = run_simulation(b, precision);
            CHECK(ra.samples.size() > 2000);
            CHECK(first_difference(ra, rb) == -1);
        }
    }
}

TEST_CASE("a study written by study_to_json reads back to the same study") {
    LoadedStudy s{paper_study<double>(), {}, "", ""};
    s.study.plant.heli.mass = 12.5;
    s.study.plant.delay_s = 0.305;
    s.study.plant.kind = PlantKind::Continuous;
    s.study.controller.u_min(1) = -0.25;
    s.study.controller.feedforward = true;
    SignalTerm<double> ramp;
    ramp.kind = TermKind::Ramp;
    ramp.time_s = 3;
    ramp.value = 0.01;
    s.study.reference.rate[2].add(ramp);
    s.study.reference.rate_given[2] = true;
    const std::string text = study_to_json(s);
    LoadedStudy back;
    REQUIRE(read_study_json(text, "written", "", back) == "");
    CHECK(study_to_json(back) == text);
    CHECK(back.study.plant.heli.mass == 12.5);
    CHECK(back.study.controller.u_min(1) == -0.25);
    CHECK(std::isinf(back.study.controller.u_max(1)));
    CHECK(back.study.reference.rate_given[2]);
}

TEST_CASE("a reference and a disturbance read from CSV run exactly as the same signals given as terms") {
    const fs::path dir = fresh_temp_dir("study_file_csv");
    const Study<double> terms = paper_study<double>();
    const Reference<double> ref(terms.reference, terms.sample_period_s);
    const Disturbance<double> dist(terms.disturbance, terms.sample_period_s);
    const long rows = 3000 + 31;  // the run plus the reference lead
    {
        std::ofstream r(dir / "reference.csv"), d(dir / "disturbance.csv");
        r << "phi,theta,psi,p,q,r\n";
        d << "d1,d2,d3\n";
        char line[400];
        for (long k = 0; k < rows; ++k) {
            const auto x = ref.at_sample(k);
            std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", x(0), x(1), x(2), x(3), x(4), x(5));
            r << line;
            const auto u = dist.at_sample(k);
            std::snprintf(line, sizeof line, "%.17g, %.17g ,%.17g\r\n", u(0), u(1), u(2));  // spaces and CRLF are fine
            d << line;
        }
    }
    write_text(dir / "study.json", R"({"steps": 3000, "reference": {"csv": "reference.csv"}, "disturbance": {"csv": "disturbance.csv"}})");
    LoadedStudy csv;
    REQUIRE(read_study_file((dir / "study.json").string(), csv) == "");
    for (int m : {0, 1, 2}) {
        CAPTURE(m);
        Study<double> a = terms, b = csv.study;
        a.steps = 3000;
        a.controller.mode = b.controller.mode = static_cast<Mode>(m);
        CHECK(first_difference(run_simulation(a, Precision::Double), run_simulation(b, Precision::Double)) == -1);
    }
    // angles only: the rates are central differences, within O(T^2) of the derivative
    {
        std::ofstream r(dir / "angles.csv");
        r << "phi,theta,psi\n";
        char line[200];
        for (long k = 0; k < rows; ++k) {
            const auto x = ref.at_sample(k);
            std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g\n", x(0), x(1), x(2));
            r << line;
        }
    }
    LoadedStudy angles;
    REQUIRE(read_study_json(R"({"reference": {"csv": "angles.csv"}})", "text", dir.string(), angles) == "");
    const Reference<double> derived(angles.study.reference, 0.01);
    double worst = 0;
    for (long k = 1; k < rows - 1; ++k) worst = std::max(worst, (derived.at_sample(k) - ref.at_sample(k)).cwiseAbs().maxCoeff());
    CHECK(worst > 0);
    CHECK(worst < 2e-6);  // (2 pi f)^3 A T^2 / 6 with f = 0.05 Hz, A = 10 deg: 1.8e-6 rad/s at most
}

namespace {

struct BadFile {
    const char *name;
    const char *json;                       ///< the study file's text
    std::vector<std::string> must_mention;  ///< pieces of the one-line message
};

const BadFile kBadFiles[] = {
    {"not JSON", R"({"steps": 10,})", {"not valid JSON", "line 1"}},
    {"unknown top-level key", R"({"stesp": 10})", {"stesp: unknown key", "steps"}},
    {"unknown nested key", R"({"plant": {"heli": {"mas_kg": 12}}})", {"plant.heli.mas_kg: unknown key", "mass_kg"}},
    {"duplicate key", R"({"steps": 10, "steps": 20})", {"steps: duplicate key"}},
    {"wrong type", R"({"sample_period_s": "0.01"})", {"sample_period_s: expected a number", "a string"}},
    {"not an integer", R"({"steps": 10.5})", {"steps: expected an integer in 1..1000000", "10.5"}},
    {"out of range", R"({"steps": 0})", {"steps: expected an integer in 1..1000000", "got 0"}},
    {"negative period", R"({"sample_period_s": -0.01})", {"sample_period_s: expected a number > 0"}},
    {"delay not whole", R"({"delay_s": 0.305})", {"delay_s: expected a whole number of samples"}},
    {"bad mode", R"({"controller": {"mode": "pid"}})", {"controller.mode: expected one of proposed", "\"pid\""}},
    {"matrix rows", R"({"controller": {"K": [[1,2,3,4,5,6],[1,2,3,4,5,6]]}})", {"controller.K: expected a 3x6 matrix", "2 rows"}},
    {"matrix columns", R"({"controller": {"L": [[1,2,3,4,5,6],[1,2,3,4,5],[1,2,3,4,5,6]]}})",
     {"controller.L[1]: expected a 3x6 matrix", "a row of 5 entries"}},
    {"matrix entry", R"({"controller": {"K": [[1,2,3,4,5,6],[1,2,"x",4,5,6],[1,2,3,4,5,6]]}})",
     {"controller.K[1][2]: expected a number"}},
    {"limits shape", R"({"controller": {"u_min": [0, 0]}})", {"controller.u_min: expected 3 limits", "2 entries"}},
    {"limits order", R"({"controller": {"u_min": [0, 0, 1], "u_max": [1, 1, 0]}})", {"controller.u_min[2]: expected u_min <= u_max"}},
    {"non-physical heli", R"({"model": {"heli": {"mass_kg": -3}}})", {"model.heli.mass_kg: expected a number > 0", "-3"}},
    {"inertia not positive definite", R"({"plant": {"heli": {"Ixz_kg_m2": 1.0}}})",
     {"plant.heli.Ixz_kg_m2: expected a product of inertia", "positive definite"}},
    {"blade count", R"({"model": {"heli": {"n_blades": 2.5}}})", {"model.heli.n_blades: expected a whole number"}},
    {"plant kind", R"({"plant": {"kind": "wind tunnel"}})", {"plant.kind: expected one of discrete, continuous"}},
    {"plant delay", R"({"plant": {"delay_s": -1}})", {"plant.delay_s: expected a delay >= 0"}},
    {"term without kind", R"({"reference": {"phi": [{"value": 1}]}})", {"reference.phi[0]: missing required key 'kind'"}},
    {"step without time", R"({"reference": {"theta": [{"kind": "step", "value": 0.1}]}})",
     {"reference.theta[0]: missing required key 'time_s'", "a step needs time_s and value"}},
    {"sine with two frequencies", R"({"disturbance": {"d2": [{"kind": "sine", "amplitude": 1, "frequency_Hz": 1, "cycles_per_sample": 0.1}]}})",
     {"disturbance.d2[0]: a sine needs exactly one of frequency_Hz and cycles_per_sample"}},
    {"unknown term key", R"({"disturbance": {"all": [{"kind": "constant", "value": 1, "phase_rad": 0}]}})",
     {"disturbance.all[0].phase_rad: unknown key"}},
    {"all and a channel", R"({"disturbance": {"all": [], "d1": []}})", {"disturbance.all: give the terms of every channel"}},
    {"terms not an array", R"({"reference": {"psi": {"kind": "constant", "value": 1}}})", {"reference.psi: expected an array of terms"}},
    {"csv and terms", R"({"reference": {"csv": "r.csv", "phi": []}})", {"reference.phi: a reference is either a csv table or terms"}},
    {"missing csv", R"({"disturbance": {"csv": "no_such_file.csv"}})", {"disturbance.csv: cannot read", "no_such_file.csv"}},
    {"csv header", R"({"disturbance": {"csv": "bad_header.csv"}})", {"bad_header.csv:1: expected the header 'd1,d2,d3'"}},
    {"csv row length", R"({"disturbance": {"csv": "short_row.csv"}})", {"short_row.csv:3: expected 3 numbers", "got 2 fields"}},
    {"csv number", R"({"reference": {"csv": "bad_number.csv"}})", {"bad_number.csv:2: column theta: expected a finite number", "'abc'"}},
    {"csv empty", R"({"disturbance": {"csv": "header_only.csv"}})", {"header_only.csv:1: expected at least one row"}},
    {"too many terms", R"({"reference": {"phi": [{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1},{"kind":"constant","value":1}]}})",
     {"reference.phi: expected at most 16 terms, got 17"}},
};

}  // namespace

TEST_CASE("every malformed study file is one message naming the key or CSV line, and nothing is read") {
    const fs::path dir = fresh_temp_dir("study_file_bad");
    write_text(dir / "bad_header.csv", "d1,d2\n1,2\n");
    write_text(dir / "short_row.csv", "d1,d2,d3\n1,2,3\n1,2\n");
    write_text(dir / "bad_number.csv", "phi,theta,psi\n0.1,abc,0.3\n");
    write_text(dir / "header_only.csv", "d1,d2,d3\n");
    CHECK(std::size(kBadFiles) >= 15);
    for (const BadFile &bad : kBadFiles) {
        CAPTURE(bad.name);
        const fs::path file = dir / "study.json";
        write_text(file, bad.json);
        LoadedStudy out{paper_study<double>(), {}, "", ""};
        out.study.steps = 4321;  // must survive a failed read
        const std::string message = read_study_file(file.string(), out);
        CAPTURE(message);
        REQUIRE(!message.empty());
        CHECK(message.find('\n') == std::string::npos);
        for (const std::string &piece : bad.must_mention) CHECK(message.find(piece) != std::string::npos);
        CHECK(out.study.steps == 4321);
    }
    LoadedStudy unread;
    const std::string missing = read_study_file((dir / "absent.json").string(), unread);
    CHECK(missing.find("absent.json: cannot read the study file") != std::string::npos);
}
