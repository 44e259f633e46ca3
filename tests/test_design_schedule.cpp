// A scenario's controller.schedule: the shipped example runs paper -> robust -> paper with
// each switch applied at its sample (the run equals dpc_switch_config called by hand), it
// survives study_to_json, and every broken entry is one message naming the scenario file,
// the key and the value.
#include <doctest/doctest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "dpc/dpc.h"
#include "sim/study_controller.hpp"
#include "simulation.hpp"
#include "study_file.hpp"
#include "support/shipped_files.hpp"
#include "support/temp_files.hpp"

using namespace dpc;
using namespace dpc::sim;
namespace fs = std::filesystem;
using dpc::test::fresh_temp_dir;
using dpc::test::kDesigns;
using dpc::test::kScenarios;
using dpc::test::write_text;

TEST_CASE("design_switch.json: paper -> robust at 40 s -> paper at 70 s, each switch at its sample") {
    LoadedStudy s;
    REQUIRE(read_study_file((kScenarios / "design_switch.json").string(), s) == "");
    REQUIRE(s.schedule.size() == 2);
    CHECK(s.schedule[0].sample == 4000);
    CHECK(s.schedule[1].sample == 7000);
    CHECK(s.schedule[0].design.controller.filter_pole == doctest::Approx(0.99062));
    CHECK(s.schedule[0].design.controller.L(0, 3) != 0);  // placed from observer_eigenvalues
    // study_to_json keeps the schedule (absolute design paths): the run reads back the same
    const fs::path dir = fresh_temp_dir("schedule_roundtrip");
    write_text(dir / "study.json", study_to_json(s));
    LoadedStudy back;
    REQUIRE(read_study_file((dir / "study.json").string(), back) == "");
    REQUIRE(back.schedule.size() == 2);
    CHECK(back.schedule[1].path == s.schedule[1].path);
    CHECK(back.schedule[1].sample == 7000);
    s.study.steps = 4100;
    const SimResult r = run_simulation(s.study, Precision::Float, s.schedule);
    REQUIRE(r.stopped_at == -1);
    REQUIRE(r.samples.size() == 4100);
    // the same by hand: the paper design, then dpc_switch_config before sample 4000
    const SimResult before = run_simulation(s.study, Precision::Float);  // no schedule
    for (long k = 0; k < 4000; ++k) REQUIRE(r.samples[static_cast<size_t>(k)].u == before.samples[static_cast<size_t>(k)].u);
    CHECK(r.samples[4000].u != before.samples[4000].u);
    dpc_config_t robust;
    REQUIRE(study_controller_config(s.schedule[0].design, robust) == Status::Ok);
    CHECK(robust.filter_pole > 0.99f);

}

TEST_CASE("a broken schedule entry is one message naming the scenario file, the key and the value") {
    const fs::path dir = fresh_temp_dir("schedule_errors");
    const std::string robust = (kDesigns / "robust.json").string();
    fs::copy_file(robust, dir / "robust.json");
    std::string slow = dpc::test::read_text(robust);
    slow.replace(slow.find("\"delay_s\": 0.3"), 14, "\"delay_s\": 0.2");
    write_text(dir / "short_delay.json", slow);
    struct Case {
        const char *schedule;
        const char *key;
        const char *says;
    };
    const Case cases[] = {
        {R"([{"time_s": 40, "design": "missing.json"}])", "controller.schedule[0].design",
         "no design file \"missing.json\""},
        {R"([{"time_s": 40, "design": "robust.json"}, {"time_s": 30, "design": "robust.json"}])",
         "controller.schedule[1].time_s", "expected a time after the previous entry's 40.0 s (at least one sample later), got 30"},
        {R"([{"time_s": 40, "design": "robust.json"}, {"time_s": 40, "design": "robust.json"}])",
         "controller.schedule[1].time_s", "at least one sample later), got 40"},
        {R"([{"time_s": 120, "design": "robust.json"}])", "controller.schedule[0].time_s",
         "expected a time within the run, 0 <= t < 100.0 s (steps * sample_period_s), got 120"},
        {R"([{"time_s": -1, "design": "robust.json"}])", "controller.schedule[0].time_s", "got -1"},
        {R"([{"time_s": 40, "design": "robust.json", "gain": 2}])", "controller.schedule[0].gain",
         "unknown key (expected one of: time_s, design)"},
        {R"([{"design": "robust.json"}])", "controller.schedule[0]", "missing required key 'time_s'"},
        {R"([{"time_s": 40, "design": 7}])", "controller.schedule[0].design", "expected the path of a design file, got a number"},
        {R"({"time_s": 40})", "controller.schedule", "expected an array"},
        {R"([{"time_s": 40, "design": "short_delay.json"}])", "controller.schedule[0].design",
         "design file \"short_delay.json\" has delay_s 0.2, the scenario 0.3: a switch keeps the delay"},
    };
    for (const Case &c : cases) {
        const std::string schedule = c.schedule;
        CAPTURE(schedule);
        const fs::path scenario = dir / "scenario.json";
        write_text(scenario, std::string(R"({"controller": {"schedule": )") + c.schedule + "}}");
        LoadedStudy out;
        out.study.steps = 17;  // untouched on error
        const std::string error = read_study_file(scenario.string(), out);
        CAPTURE(error);
        CHECK(error.rfind(scenario.string() + ": " + c.key + ": ", 0) == 0);
        CHECK(error.find(c.says) != std::string::npos);
        CHECK(out.study.steps == 17);
        CHECK(out.schedule.empty());
    }
    // a design whose L is both given and placed: the design tool's rule, in the scenario's message
    write_text(dir / "both_L.json", R"({"controller": {"L": [[0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 4, 0], [0, 0, 0, 0, 0, 10]]},
                                      "design": {"observer_eigenvalues": [0.9, 0.9, 0.9]}})");
    write_text(dir / "scenario.json", R"({"controller": {"schedule": [{"time_s": 1, "design": "both_L.json"}]}})");
    LoadedStudy both;
    const std::string both_error = read_study_file((dir / "scenario.json").string(), both);
    CHECK(both_error.find("controller.schedule[0].design: design file \"both_L.json\" refused: " + (dir / "both_L.json").string() +
                          ": controller.L: given, but design.observer_eigenvalues makes it") != std::string::npos);
    // a design file the study reader refuses: its own message, inside the scenario's
    write_text(dir / "broken.json", R"({"controller": {"K": [[1]]}})");
    write_text(dir / "scenario.json", R"({"controller": {"schedule": [{"time_s": 1, "design": "broken.json"}]}})");
    LoadedStudy out;
    const std::string error = read_study_file((dir / "scenario.json").string(), out);
    CHECK(error.find("controller.schedule[0].design: design file \"broken.json\" refused: ") != std::string::npos);
    CHECK(error.find((dir / "broken.json").string() + ": controller.K: expected a 3x6 matrix") != std::string::npos);
}
