// The C header dpc_design writes: one `static const dpc_config_t` initializer that compiles
// into firmware as it is (plain C99, -pedantic clean, no include but dpc.h). Every float is
// written with 9 significant digits, which reads back to the same bits.
#pragma once

#include <string>

#include "dpc/dpc.h"

namespace dpc::design {

/// The name of the initialized configuration in the header.
constexpr const char *kHeaderConfigName = "dpc_design_config";

/// The header text; `source` and `description` go into its opening comment.
std::string config_header(const dpc_config_t &cfg, const std::string &source, const std::string &description);

}  // namespace dpc::design
