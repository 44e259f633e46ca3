// The host tools' mode names (sim/mode_names.hpp): every valid mode by dpc::mode_name, in
// dpc::Mode order, and the parsers that take them.
#include <doctest/doctest.h>

#include "cli.hpp"
#include "sim/mode_names.hpp"

using namespace dpc;
using namespace dpc::sim;

TEST_CASE("every valid mode has its name, and each name parses back to its mode") {
    const std::vector<Mode> modes = all_modes();
    REQUIRE(modes.size() == 5);
    for (size_t i = 0; i < modes.size(); ++i) {
        CHECK(static_cast<int>(modes[i]) == static_cast<int>(i));
        Mode parsed = Mode::None;
        CHECK(mode_from_name(mode_name(modes[i]), parsed));
        CHECK(parsed == modes[i]);
    }
    CHECK_FALSE(is_valid_mode(static_cast<int>(modes.size())));
    CHECK(mode_list() == "proposed, dob-hold, corrected, classic, none");
    CHECK(mode_names() == std::vector<std::string>{"proposed", "dob-hold", "corrected", "classic", "none"});
    Mode untouched = Mode::Classic;
    CHECK_FALSE(mode_from_name("pid", untouched));
    CHECK_FALSE(mode_from_name("", untouched));
    CHECK(untouched == Mode::Classic);
}

TEST_CASE("dpc_sim's --controller takes every mode and names them all when it does not") {
    for (const std::string &name : mode_names()) {
        CliOptions o;
        REQUIRE(parse_cli({"--controller", name, "--out", "x"}, o) == "");
        CHECK(mode_name(o.study.study.controller.mode) == name);
    }
    CliOptions o;
    CHECK(parse_cli({"--controller", "pid", "--out", "x"}, o) == "--controller needs one of " + mode_list() + ", got 'pid'");
    CliOptions list;
    CHECK(parse_cli({"--list-modes"}, list) == "");  // no --out needed
    CHECK(list.list_modes);
    CHECK(usage().find("controller mode: " + mode_list() + "\n") != std::string::npos);
}
