// Result codes of every fallible core operation. The numeric values are the C API's
// dpc_status_t values (checked there by static_assert), so one table serves both.
#pragma once

namespace dpc {

enum class Status : int {
    Ok = 0,
    NullPointer = -1,             ///< a required pointer argument was NULL
    NotInitialized = -2,          ///< the controller storage was never successfully initialized
    BadSamplePeriod = -3,         ///< T not finite or T <= 0
    DelayOutOfRange = -4,         ///< h = 0 or h > capacity
    DelayNotWhole = -5,           ///< h_c / T is not a whole number (within 1e-9 relative)
    OrderOutOfRange = -6,         ///< predictor order above the compiled maximum, or r > h - 2
    BadOmega0 = -7,               ///< omega0 not finite, <= 0, or omega0 T >= 2 (predictor unstable)
    BadMode = -8,                 ///< mode is not one of the five modes
    NonFiniteConfig = -9,         ///< a NaN or Inf in A, B, K, L or M_d
    BadInputLimits = -10,         ///< u_min > u_max, NaN, u_min = +Inf or u_max = -Inf
    ClosedLoopNotSchur = -11,     ///< A - B K is not Schur stable
    ObserverNotSchur = -12,       ///< I - L B is not Schur stable
    BadModelParams = -13,         ///< helicopter parameters non-finite or non-physical
    PrecomputeOverflow = -14,     ///< A^h or A^i B overflowed at init
    NonFiniteState = -15,         ///< x(k) holds a NaN or Inf
    NonFiniteReference = -16,     ///< x_d(k+h) holds a NaN or Inf
    NonFiniteFeedforward = -17,   ///< u_ff holds a NaN or Inf
    StepOverflow = -18,           ///< finite inputs, but the step's arithmetic overflowed
    MisalignedStorage = -19,      ///< C API: the dpc_t pointer is not 16-byte aligned
    BadFilterPole = -20,          ///< robustness filter pole not finite or outside 0 <= p < 1
    HorizonAmplification = -21,   ///< max_{p<=h} ||A^p|| above kMaxHorizonAmplification (constant-time horizon)
    DropoutLimit = -22,           ///< step_dropout: beyond max_dropouts, or no measurement yet
};

constexpr bool ok(Status s) { return s == Status::Ok; }

/// A fixed, human-readable sentence for every status (never NULL, never allocated).
constexpr const char *status_string(Status s) {
    switch (s) {
        case Status::Ok: return "ok";
        case Status::NullPointer: return "a required pointer argument is NULL";
        case Status::NotInitialized: return "controller not initialized (dpc_init never succeeded on this storage)";
        case Status::BadSamplePeriod: return "sample period T must be finite and > 0";
        case Status::DelayOutOfRange: return "delay h must satisfy 1 <= h <= DPC_MAX_DELAY";
        case Status::DelayNotWhole: return "delay h_c / T is not a whole number of samples";
        case Status::OrderOutOfRange: return "predictor order r must satisfy 0 <= r <= min(h - 2, DPC_MAX_ORDER)";
        case Status::BadOmega0: return "predictor omega0 must be finite with 0 < omega0 T < 2";
        case Status::BadMode: return "unknown controller mode";
        case Status::NonFiniteConfig: return "configuration holds a NaN or Inf in A, B, K, L or Md";
        case Status::BadInputLimits: return "input limits need u_min <= u_max, no NaN, u_min != +Inf, u_max != -Inf";
        case Status::ClosedLoopNotSchur: return "A - B K is not Schur stable";
        case Status::ObserverNotSchur: return "I - L B is not Schur stable (disturbance observer diverges)";
        case Status::BadModelParams: return "helicopter parameters are non-finite or non-physical";
        case Status::PrecomputeOverflow: return "A^h or A^i B overflowed while precomputing";
        case Status::NonFiniteState: return "state x(k) holds a NaN or Inf; step rejected";
        case Status::NonFiniteReference: return "reference x_d(k+h) holds a NaN or Inf; step rejected";
        case Status::NonFiniteFeedforward: return "feedforward u_ff holds a NaN or Inf; step rejected";
        case Status::StepOverflow: return "step arithmetic overflowed; step rejected";
        case Status::MisalignedStorage: return "controller storage is not 16-byte aligned (a cast buffer, not a dpc_t object)";
        case Status::BadFilterPole: return "robustness filter pole p must be finite with 0 <= p < 1";
        case Status::HorizonAmplification:
            return "A amplifies rounding too much over the delay horizon for the constant-time prediction "
                   "(max over p <= h of ||A^p|| above its limit); build libdpc with -DDPC_HORIZON=direct";
        case Status::DropoutLimit:
            return "no measurement to bridge from: more than max_dropouts samples in a row without one, or none "
                   "since init or reset; step rejected";
    }
    return "unknown status code";
}

}  // namespace dpc
