// What dpc_design tells: the text report on stdout (gains and how they were made, poles,
// the exact margins of every mode, its flying qualities, tracking) and the margins as JSON
// for other tools: under margins.<mode> (mode names as dpc_sim spells them) the spectral
// radius margins delay_samples, delay_fraction, plant_mass_kg, input_gain (each [lo, hi],
// [null, null] when the nominal loop is unstable) and spectral_radius, then the flying
// qualities' keys (qualities_report.hpp).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "design_build.hpp"
#include "design_file.hpp"
#include "flying_qualities.hpp"
#include "margins.hpp"

namespace dpc::design {

/// [deg] RMS over the evaluation window of the file's own study run with the design, per
/// axis, as dpc_sim computes it (float through libdpc, study/report.hpp's metrics).
struct StudyTracking {
    std::array<double, 3> rms_deg{};
    bool diverged = false;
};

StudyTracking study_tracking(const DesignFile &f);

std::string text_report(const DesignFile &f, const BuiltDesign &built, const Margins &margins,
                        const std::vector<FlyingQualities> &qualities, const StudyTracking &tracking);

std::string margins_json(const Margins &margins, const std::vector<FlyingQualities> &qualities);

}  // namespace dpc::design
