// The one reading of a design section's observer_eigenvalues, shared by dpc_design's design
// files and the scenario schedule's designs (design_schedule.hpp). Host only.
#pragma once

#include <string>

#include <Eigen/Core>

#include "strict_json.hpp"

namespace dpc::sim {

/// The three eigenvalues of I - L B, one per axis, each real with |mu| < 1.
inline Eigen::Vector3d read_observer_eigenvalues(const strict_json::json &j, const std::string &where) {
    using namespace strict_json;
    if (!j.is_array() || j.size() != 3)
        fail(where, "expected 3 eigenvalues of I - L B (one per axis), got " +
                        (j.is_array() ? std::to_string(j.size()) + " entries" : type_name(j)));
    Eigen::Vector3d mu;
    for (int i = 0; i < 3; ++i)
        mu(i) = number_in(j[static_cast<size_t>(i)], where + "[" + std::to_string(i) + "]", -1, 1, true, true,
                          "a real eigenvalue mu with |mu| < 1");
    return mu;
}

}  // namespace dpc::sim
