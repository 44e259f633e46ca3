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

constexpr bool is_valid_mode(int m) { return m >= static_cast<int>(Mode::Proposed) && m <= static_cast<int>(Mode::None); }

/// What a mode does in a step (MODEL.md sections 3 and 4): the one table of the modes'
/// differences. The controller reads it once, at configuration, so that the real-time path
/// tests these flags and never a mode's name.
struct ModeTraits {
    bool predicts_state;          ///< forms the delay-horizon prediction xp(k) (3c); None acts on x(k)
    bool predicts_disturbance;    ///< Dhat(k) = dhat(k+h|k) from the disturbance predictor (3b), also in w
    bool holds_estimate;          ///< Dhat(k) = dhat(k), added to xp as if held over the horizon
    bool corrects_prediction;     ///< chi(k) = xp(k) + e_f(k), the past prediction's error (3d, eq. (29))
};

constexpr ModeTraits mode_traits(Mode m) {
    switch (m) {
        case Mode::Proposed: return {true, true, false, true};
        case Mode::DobHold: return {true, false, true, false};
        case Mode::Corrected: return {true, false, false, true};
        case Mode::Classic: return {true, false, false, false};
        case Mode::None: return {false, false, false, false};
    }
    return {false, false, false, false};
}

/// Does the mode correct the prediction with its own past error (eq. (29))?
constexpr bool uses_prediction_correction(Mode m) { return mode_traits(m).corrects_prediction; }

/// [samples] How far ahead the reference the law acts on must be: the law wants x_d(k + h),
/// the state the prediction is about; mode None predicts nothing and wants x_d(k)
/// (MODEL.md section 7, correction 7, and section 4). The one home of this rule.
constexpr int reference_lead(Mode m, int delay_steps) { return mode_traits(m).predicts_state ? delay_steps : 0; }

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
