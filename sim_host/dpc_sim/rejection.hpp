// Why dpc_sim refuses a study whose configuration the controller, the plant or the
// feedforward rejects: the status's sentence and, where the status has a few scalar
// culprits, their values under their study-file keys, so the message names what to change.
#pragma once

#include <string>

#include "simulation.hpp"

namespace dpc::sim {

/// "the study's <stage> configuration is rejected: <sentence>[ (<key> = <value>, ...)]".
std::string rejection_message(const SimResult &r);

}  // namespace dpc::sim
