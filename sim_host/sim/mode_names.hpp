// The controller modes by name, for the host tools' parsers and listings: the names are
// dpc::mode_name's and the modes are those is_valid_mode accepts, in dpc::Mode order.
#pragma once

#include <string>
#include <vector>

#include "dpc/mode.hpp"

namespace dpc::sim {

/// Every mode, in dpc::Mode order.
inline std::vector<Mode> all_modes() {
    std::vector<Mode> modes;
    for (int m = 0; is_valid_mode(m); ++m) modes.push_back(static_cast<Mode>(m));
    return modes;
}

/// Every mode's name, in dpc::Mode order.
inline std::vector<std::string> mode_names() {
    std::vector<std::string> names;
    for (Mode m : all_modes()) names.emplace_back(mode_name(m));
    return names;
}

/// "proposed, dob-hold, ..." (the names joined by `separator`).
inline std::string mode_list(const char *separator = ", ") {
    std::string list;
    for (Mode m : all_modes()) list += (list.empty() ? "" : separator) + std::string(mode_name(m));
    return list;
}

/// The mode called `name`; false (and `mode` untouched) if there is none.
inline bool mode_from_name(const std::string &name, Mode &mode) {
    for (Mode m : all_modes())
        if (name == mode_name(m)) {
            mode = m;
            return true;
        }
    return false;
}

}  // namespace dpc::sim
