// Command line of dpc_sim. Parsing is strict: an unknown flag or a malformed value is a
// one-line error (the caller exits with 2).
#pragma once

#include <string>
#include <vector>

#include "simulation.hpp"

namespace dpc::sim {

struct CliOptions {
    SimOptions sim;
    std::string out_dir;
    bool compare = false;
    bool plots = true;
    bool help = false;
};

/// Returns an empty string on success, else the error message (one line).
std::string parse_cli(const std::vector<std::string> &args, CliOptions &out);

extern const char *const kUsage;

}  // namespace dpc::sim
