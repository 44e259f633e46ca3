// The five controllers of the study (MODEL.md section 4), all run by the same code.
#pragma once

namespace dpc {

enum class Mode : int {
    Proposed = 0,   ///< DOB + disturbance predictor + corrected prediction (section 3 in full)
    DobHold = 1,    ///< DOB estimate held over the horizon, no disturbance prediction
    Corrected = 2,  ///< prediction corrected by its own past error, no disturbance term
    Classic = 3,    ///< eq. (5) without disturbance
    None = 4,       ///< no prediction: u = -K (x(k) - x_d(k)) - M_d; diverges at h = 30
};

constexpr bool is_valid_mode(int m) { return m >= 0 && m <= 4; }

/// Does the mode correct the prediction with its own past error (eq. (29))?
constexpr bool uses_prediction_correction(Mode m) { return m == Mode::Proposed || m == Mode::Corrected; }

/// [samples] How far ahead the reference the law acts on must be: the law wants x_d(k + h),
/// the state the prediction is about; mode None predicts nothing and wants x_d(k)
/// (MODEL.md section 7, correction 7, and section 4). The one home of this rule.
constexpr int reference_lead(Mode m, int delay_steps) { return m == Mode::None ? 0 : delay_steps; }

constexpr const char *mode_name(Mode m) {
    switch (m) {
        case Mode::Proposed: return "proposed";
        case Mode::DobHold: return "dob-hold";
        case Mode::Corrected: return "corrected";
        case Mode::Classic: return "classic";
        case Mode::None: return "none";
    }
    return "unknown";
}

}  // namespace dpc
