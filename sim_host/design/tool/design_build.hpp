// From a design file to a design: K by LQR (or as given), L by eigenvalue placement (or as
// given), the predictor's admissibility, and the whole configuration checked by the core's
// own rule (what dpc_init would say). The made gains are written into the study, the one
// home from which the header, the study file and the margins all derive.
#pragma once

#include <string>

#include "design_file.hpp"
#include "riccati.hpp"

namespace dpc::design {

struct BuiltDesign {
    Design design;               ///< the configuration in double (study_controller_params)
    RiccatiSolution riccati;     ///< when K came from LQR
    RiccatiSolution riccati_check;  ///< Newton's iteration from the doubling K: a second method
    bool from_robust_search = false;  ///< K, L, predictor and filter are the robust search's choice
};

/// Fills f.study.controller.K / L as the design section asks, then derives and checks the
/// configuration. "" on success, else "<file>: <key>: <why>".
std::string build_design(DesignFile &f, BuiltDesign &out);

/// The configuration of the file's study as it stands (no gains made), checked the same way.
std::string study_design(const DesignFile &f, Design &out);

}  // namespace dpc::design
