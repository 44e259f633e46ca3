// Switching a running controller to another design (gains, observer, predictor, filter,
// model) without a bump: the physical past is kept, and what the new design needs from it
// is re-formed as if the new design had been running on the same plant with the same
// commands.
//
// Kept, as physical facts: the commands actually sent u(j), the state used last x(k) and the
// predictions xp(j) (of the same physical future states), the disturbance estimate dhat(k)
// and the predictor's derivative estimates. Re-formed from them for the new design:
//   - the input histories under the new trim: u(j) + M_d' = (u(j) + M_d) + (M_d' - M_d),
//     the difference added rather than the old trim subtracted, so that an unchanged trim
//     leaves every entry's bits as they were (and likewise w = u + M_d + Dhat);
//   - the horizon sum S = sum_{i<h} A'^i B' w(k-1-i), exactly accumulated by Horner from the
//     oldest input of the window, as a complete block (the shape of its initial state);
//   - the observer: z'(k+1) = L' (A' x(k) + B' (u(k-h) + M_d' + dhat(k))) - dhat(k), the new
//     observer run one step from z'(k) = L' x(k) - dhat(k), so dhat stays continuous;
//   - the predictor's estimates truncated to the new order (columns above it exactly zero,
//     the padding invariant of disturbance_predictor.hpp);
//   - the robustness filter: e_f := chi(k) - xp(k), the correction the last step applied,
//     so that switching from p = 0 to p > 0 does not jump.
//
// Refused, each with its own status and the state untouched: a change of mode (another
// controller structure, with other histories), of the delay h (the delay is the plant's:
// it does not change with a payload or a gain) and of the sample period (a new loop rate is
// a new controller, not a switch). Every re-formed value is computed and probed before
// anything is written: a non-finite one refuses the switch with nothing changed.
//
// Not real-time and not for every period: O(Capacity NU + h NX (NX + NU)) operations, five
// steps' worth on the host for the paper's h = 30 (docs/switching.md). No heap, no
// exceptions: callable from firmware between two steps.
#pragma once

#include "dpc/finite.hpp"
#include "dpc/mode.hpp"
#include "dpc/status.hpp"

namespace dpc {

namespace detail {

/// S = sum_{i<h} A^i B w(k-1-i) by Horner from the oldest input (newest(h-1) = w(k-h)):
/// S <- A S + B w, so that each term meets A as often as its age, no power formed.
template <typename MatXX, typename MatXU, typename History, typename VecU, typename VecX>
void horner_horizon_sum(const MatXX &A, const MatXU &B, const History &inputs, const VecU &trim_change, int h,
                        VecX &sum) {
    sum.setZero();
    for (int age = h - 1; age >= 0; --age) sum = (A * sum + B * (inputs.newest(age) + trim_change)).eval();
}

}  // namespace detail

/// Re-forms state s, which `from` has been stepping, for the constants `to` (see the top of
/// this file). Ok, or: NotInitialized (either constants), SwitchMode, SwitchDelay,
/// SwitchSamplePeriod, SwitchOverflow; on any of them s is unchanged. The caller then steps s
/// with `to`. Init-time.
template <typename Controller>
Status switch_state(const typename Controller::Constants &from, const typename Controller::Constants &to,
                    typename Controller::State &s) {
    using VecX = typename Controller::VecX;
    using VecU = typename Controller::VecU;
    using Horizon = typename Controller::Horizon;
    using Scalar = typename Controller::Scalar;
    if (!from.initialized || !to.initialized) return Status::NotInitialized;
    if (from.mode != to.mode) return Status::SwitchMode;
    if (from.h != to.h) return Status::SwitchDelay;
    if (!(from.predictor.sample_period_s() == to.predictor.sample_period_s())) return Status::SwitchSamplePeriod;
    if (s.last.steps == 0) {  // nothing has happened since reset: the new design's sample 0
        Controller::reset_state(to, s);
        return Status::Ok;
    }
    const Mode mode = to.mode;
    const int h = to.h;
    const VecU trim_change = to.trim - from.trim;

    // Everything re-formed, into locals first (the histories are probed here and rewritten
    // below by the same arithmetic).
    Scalar probe = nonfinite_probe(trim_change);
    for (int age = 0; age < Controller::Capacity; ++age)
        probe += nonfinite_probe(s.net_input.newest(age) + trim_change) +
                 nonfinite_probe(s.horizon_input.newest(age) + trim_change);
    VecX horizon_sum = VecX::Zero();
    if (predicts_state(mode)) detail::horner_horizon_sum(to.A, to.B, s.horizon_input, trim_change, h, horizon_sum);
    const VecU input_acting = s.input_acting + trim_change;
    const VecU &dhat = s.last.dhat;
    const VecU z_next = (to.observer.L() * (to.A * s.state_used + to.B * (input_acting + dhat)) - dhat).eval();
    typename Controller::Predictor::State xihat = s.predictor[s.predictor_current];
    for (int j = to.predictor.order() + 1; j < Controller::Predictor::kTerms; ++j) xihat.col(j).setZero();
    const VecX applied_correction = s.last.chi - s.predictions.newest(0);
    probe += nonfinite_probe(horizon_sum) + nonfinite_probe(input_acting) + nonfinite_probe(z_next) +
             nonfinite_probe(xihat) + nonfinite_probe(applied_correction);
    if (!(probe == Scalar(0))) return Status::SwitchOverflow;

    // The commit.
    if (!(trim_change.array() == Scalar(0)).all()) {  // an unchanged trim keeps every bit (and sign of zero)
        s.net_input.transform_each([&trim_change](const VecU &v) { return VecU(v + trim_change); });
        s.horizon_input.transform_each([&trim_change](const VecU &v) { return VecU(v + trim_change); });
    }
    if constexpr (Horizon::has_state) {
        if (predicts_state(mode)) {
            typename Horizon::State complete = to.horizon.initial_state();
            complete.block[complete.fresh] = horizon_sum;
            s.horizon[0] = s.horizon[1] = complete;
            s.horizon_current = 0;
        }
    }
    s.input_acting = input_acting;
    s.observer.z = z_next;
    s.predictor[0] = s.predictor[1] = xihat;
    s.predictor_current = 0;
    if (corrects_prediction(mode)) {
        s.filtered_error[0] = s.filtered_error[1] = applied_correction;
        s.filter_current = 0;
    }
    return Status::Ok;
}

}  // namespace dpc
