// A scenario's design schedule: at given times the running controller switches to another
// design (dpc_switch_config, design_switch.hpp) without a bump. Each entry names a design
// file, a study-format file like sim_host/design/designs/robust.json, whose model and
// controller section, with L placed from its design section's observer_eigenvalues, give
// the new configuration. Host only.
#pragma once

#include <string>
#include <vector>

#include "sim/study.hpp"

namespace dpc::sim {

struct ScheduledDesign {
    double time_s = 0;    ///< [s] the switch happens before the step at sample ceil(time_s / T)
    long sample = 0;      ///< that sample
    std::string path;     ///< the design file, absolute
    Study<double> design; ///< the design file as a study, L placed
};
using DesignSchedule = std::vector<ScheduledDesign>;

/// Reads design file `path` into `design`: the study it spells (over the paper defaults), with
/// controller.L from design.observer_eigenvalues where given. "" on success, else the reader's
/// message naming the file and the key. A design section's search settings and required margins
/// are dpc_design's and not read here; a design that makes K by LQR is refused (give K).
std::string read_scheduled_design(const std::string &path, Study<double> &design);

}  // namespace dpc::sim
