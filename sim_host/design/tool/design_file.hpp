// Design files: a study file (the format dpc_sim --config reads, read by the study module's
// own reader) plus a "design" section that says how the controller's gains are made and
// what the robust search must meet. Reading is strict: an unknown key, a wrong type or a
// bad value is a one-line message "<file>: <key>: <what was expected>". Host only.
//
//   "design": {
//     "description": "...",                       optional
//     "lqr": {"Q": 6x6 or [6], "R": 3x3 or [3]}, K by discrete LQR; else controller.K as given
//     "observer_eigenvalues": [mu1, mu2, mu3],    L with eig(I - L B) = mu; else controller.L
//     "required_margins": {                       what --robust must meet (requirements.hpp)
//       "delay_samples": [lo, hi],                [samples] true delay - h, fractional included
//       "plant_mass_kg": [lo, hi], "input_gain": [lo, hi],
//       "slowest_spectral_radius": 1,             damping: rho at most this at every check point
//       "disk_margin": 0,                         the multi-loop disk margin at the input, at least
//       "feedforward_too": false, "feedforward_not_worse": false, "no_cancellation": false},
//     "search": {"latin_hypercube_samples": N, "compass_max_evaluations": N, "seed": N,
//                "seeds": [{"angle_gain_scale": [3], "rate_gain_scale": [3],
//                           "observer_eigenvalues": [3], "omega0_rad_s": w, "predictor_order": r,
//                           "filter_pole": p}, ...]}     designs the search starts from too
//   }
// The predictor (controller.predictor_order, controller.omega0_rad_s) and the robustness
// filter (controller.filter_pole) are the study's own keys.
#pragma once

#include <string>

#include "design_types.hpp"
#include "robust_search.hpp"
#include "study_file.hpp"

namespace dpc::design {

struct LqrWeights {
    MatXX Q = MatXX::Zero();
    MatUU R = MatUU::Zero();
};

struct DesignFile {
    std::string path;
    sim::LoadedStudy study;      ///< the study part (its controller K, L are used unless made here)
    bool lqr = false;            ///< K from `weights`
    LqrWeights weights;
    bool place_observer = false;  ///< L from `observer_eigenvalues`
    VecU observer_eigenvalues = VecU::Zero();
    Requirements required;       ///< for --robust
    SearchSettings search;       ///< for --robust
};

/// Reads `path`. "" on success, else the one-line message naming the file and the key.
std::string read_design_file(const std::string &path, DesignFile &out);

}  // namespace dpc::design
