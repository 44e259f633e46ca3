// Runs one of the project's plotting scripts (matplotlib) as a child process, without a
// shell: the interpreter is $DPC_PYTHON if set, else the python3 found at configure time
// (Debian's, which carries python3-matplotlib). Host tools only.
#pragma once

#include <string>
#include <vector>

namespace dpc::sim {

/// python script args...; true when it ran and exited 0. `command` is set to the command
/// line, for the caller's error message.
bool run_plot_script(const std::string &script, const std::vector<std::string> &args, std::string &command);

}  // namespace dpc::sim
