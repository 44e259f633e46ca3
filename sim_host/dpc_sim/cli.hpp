// Command line of dpc_sim. Parsing is strict: an unknown flag, a malformed value or a bad
// study file is a one-line error (the caller exits with 2).
#pragma once

#include <string>
#include <vector>

#include "simulation.hpp"
#include "study_file.hpp"

namespace dpc::sim {

struct CliOptions {
    LoadedStudy study;  ///< the paper study, or --config's, with the flags applied
    Precision precision = Precision::Float;
    std::string out_dir;
    bool compare = false;
    bool plots = true;
    bool help = false;
    bool list_modes = false;  ///< --list-modes: the mode names, one per line (for scripts)
};

/// Returns an empty string on success, else the error message (one line).
std::string parse_cli(const std::vector<std::string> &args, CliOptions &out);

/// The --help text.
std::string usage();

}  // namespace dpc::sim
