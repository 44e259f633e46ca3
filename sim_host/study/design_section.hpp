// What dpc_design's design files and the scenario schedule's designs (design_schedule.hpp)
// read alike in a design section: the observer's eigenvalues, and the rule that a gain the
// design makes is not also given. Host only.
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

/// A gain the design makes must not also be given in the controller section of the file's
/// root: one fact, one home.
inline void check_not_given(const strict_json::json &root, const char *key, const char *made_by) {
    const auto c = root.find("controller");
    if (c != root.end() && c->is_object() && c->contains(key))
        strict_json::fail(std::string("controller.") + key,
                          std::string("given, but design.") + made_by + " makes it: give one of the two");
}

}  // namespace dpc::sim
