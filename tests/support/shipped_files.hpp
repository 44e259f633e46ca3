// Where the tests find the files dpc ships: the scenario files and the design files of the
// source tree the tests were built from (DPC_SOURCE_DIR, set by tests/CMakeLists.txt).
#pragma once

#include <filesystem>
#include <string>

namespace dpc::test {

inline const std::filesystem::path kScenarios = std::filesystem::path(DPC_SOURCE_DIR) / "sim_host" / "scenarios";
inline const std::filesystem::path kDesigns =
    std::filesystem::path(DPC_SOURCE_DIR) / "sim_host" / "design" / "designs";

/// A shipped design file's path, as the readers take it: design_file("paper.json").
inline std::string design_file(const std::string &name) { return (kDesigns / name).string(); }

}  // namespace dpc::test
