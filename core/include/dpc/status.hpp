// Result codes of every fallible core operation: the C API's dpc_status_t (dpc_status.h,
// where each is documented), the one table of codes, as a C++ enum; and the one sentence of
// each, behind dpc_status_str().
#pragma once

#include "dpc/dpc_status.h"

namespace dpc {

enum class Status : int {
    Ok = DPC_OK,
    NullPointer = DPC_ERR_NULL_POINTER,
    NotInitialized = DPC_ERR_NOT_INITIALIZED,
    BadSamplePeriod = DPC_ERR_SAMPLE_PERIOD,
    DelayOutOfRange = DPC_ERR_DELAY_RANGE,
    DelayNotWhole = DPC_ERR_DELAY_NOT_WHOLE,
    OrderOutOfRange = DPC_ERR_ORDER_RANGE,
    BadOmega0 = DPC_ERR_OMEGA0,
    BadMode = DPC_ERR_MODE,
    NonFiniteConfig = DPC_ERR_NONFINITE_CONFIG,
    BadInputLimits = DPC_ERR_INPUT_LIMITS,
    ClosedLoopNotSchur = DPC_ERR_CLOSED_LOOP_UNSTABLE,
    ObserverNotSchur = DPC_ERR_OBSERVER_UNSTABLE,
    BadModelParams = DPC_ERR_MODEL_PARAMS,
    PrecomputeOverflow = DPC_ERR_PRECOMPUTE_OVERFLOW,
    NonFiniteState = DPC_ERR_NONFINITE_STATE,
    NonFiniteReference = DPC_ERR_NONFINITE_REFERENCE,
    NonFiniteFeedforward = DPC_ERR_NONFINITE_FEEDFORWARD,
    StepOverflow = DPC_ERR_STEP_OVERFLOW,
    MisalignedStorage = DPC_ERR_MISALIGNED,
    BadFilterPole = DPC_ERR_FILTER_POLE,
    HorizonAmplification = DPC_ERR_HORIZON_AMPLIFICATION,
    DropoutLimit = DPC_ERR_DROPOUT_LIMIT,
    SwitchMode = DPC_ERR_SWITCH_MODE,
    SwitchDelay = DPC_ERR_SWITCH_DELAY,
    SwitchSamplePeriod = DPC_ERR_SWITCH_SAMPLE_PERIOD,
    SwitchOverflow = DPC_ERR_SWITCH_OVERFLOW,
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
        case Status::SwitchMode: return "a design switch keeps the mode; another mode is a new controller (init)";
        case Status::SwitchDelay:
            return "a design switch keeps the delay h (the plant's, unchanged by a payload or a gain); switch refused";
        case Status::SwitchSamplePeriod:
            return "a design switch keeps the sample period T; a new loop rate is a new controller (init)";
        case Status::SwitchOverflow:
            return "re-forming the state for the new design overflowed (NaN or Inf); switch refused";
    }
    return "unknown status code";
}

namespace detail {
constexpr bool same_text(const char *a, const char *b) {
    for (; *a != '\0' && *a == *b; ++a) ++b;
    return *a == *b;
}
/// Every code DPC_STATUS_MIN .. DPC_OK has a sentence of its own (and the C enum no code
/// that the C++ one lacks: an unnamed value would fall through to "unknown status code").
constexpr bool every_status_named() {
    for (int c = DPC_STATUS_MIN; c <= DPC_OK; ++c) {
        if (same_text(status_string(static_cast<Status>(c)), "unknown status code")) return false;
        for (int d = c + 1; d <= DPC_OK; ++d)
            if (same_text(status_string(static_cast<Status>(c)), status_string(static_cast<Status>(d)))) return false;
    }
    return true;
}
}  // namespace detail
static_assert(detail::every_status_named(), "a status code without a sentence of its own");

}  // namespace dpc
