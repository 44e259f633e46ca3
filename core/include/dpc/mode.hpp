// The five controllers of the study (MODEL.md section 4), all run by the same code.
#pragma once

#include "dpc/compiler.hpp"

namespace dpc {

enum class Mode : int {
    Proposed = 0,   ///< DOB + disturbance predictor + corrected prediction (section 3 in full)
    DobHold = 1,    ///< DOB estimate held over the horizon, no disturbance prediction
    Corrected = 2,  ///< prediction corrected by its own past error, no disturbance term
    Classic = 3,    ///< eq. (5) without disturbance
    None = 4,       ///< no prediction: u = -K (x(k) - x_d(k)) - M_d; diverges at h = 30
};

constexpr bool is_valid_mode(int m) { return m >= static_cast<int>(Mode::Proposed) && m <= static_cast<int>(Mode::None); }

// What a mode does in a step (MODEL.md sections 3 and 4): the one table of the modes'
// differences, which a step, the configuration check and the design engine read instead of
// testing a mode's name. Each trait is a comparison of the mode word, which a step holds in
// a register, and is forced inline. Both were measured on the Cortex-M7: the same traits
// stored as flags in the controller's constants at configuration cost a step about 30
// instructions (2.5 %) more, and the traits left to the inliner's budget 16 more.

/// Forms the delay-horizon prediction xp(k) (3c); None acts on x(k).
DPC_ALWAYS_INLINE constexpr bool predicts_state(Mode m) { return m != Mode::None; }
/// Dhat(k) = dhat(k+h|k) from the disturbance predictor (3b), which also enters w.
DPC_ALWAYS_INLINE constexpr bool predicts_disturbance(Mode m) { return m == Mode::Proposed; }
/// Dhat(k) = dhat(k), added to xp as if held over the horizon (dob-hold).
DPC_ALWAYS_INLINE constexpr bool holds_estimate(Mode m) { return m == Mode::DobHold; }
/// chi(k) = xp(k) + e_f(k), corrected by the past prediction's error (3d, eq. (29)).
DPC_ALWAYS_INLINE constexpr bool corrects_prediction(Mode m) { return m == Mode::Proposed || m == Mode::Corrected; }

/// [samples] How far ahead the reference the law acts on must be: the law wants x_d(k + h),
/// the state the prediction is about; mode None predicts nothing and wants x_d(k)
/// (MODEL.md section 7, correction 7, and section 4). The one home of this rule.
constexpr int reference_lead(Mode m, int delay_steps) { return predicts_state(m) ? delay_steps : 0; }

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
