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
// And the command is handed over: the first step after a switch subtracts from the new
// design's law its lead n = law - u(k-1), so that the command continues from the last one
// sent, and n then decays by h / (h + 1) per step (controller.hpp, the control law). Re-formed
// estimates cannot make two designs' commands agree: their gains and their observers' lag
// differ, and without the handover that difference is the switch's jump.
//
// Refused, each with its own status and the state untouched: a change of mode (another
// controller structure, with other histories), of the delay h (the delay is the plant's:
// it does not change with a payload or a gain) and of the sample period (a new loop rate is
// a new controller, not a switch). Every re-formed value is computed and probed before
// anything is written: a non-finite one refuses the switch with nothing changed.
//
// Before the first step since reset there is no past: the state becomes the new design's
// sample 0, as init would leave it.
//
// Not real-time and not for every period: O(Capacity NU + h NX (NX + NU)) operations, the
// cost of about 5 steps on the host and 20 on a Cortex-M7 for the paper's h = 30
// (docs/switching.md). No heap, no exceptions: callable from firmware between two steps.
#pragma once

#include "dpc/finite.hpp"
#include "dpc/mode.hpp"
#include "dpc/ring_buffer.hpp"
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

/// Ok if a state stepped with `from` may go on with `to`, else why not.
template <typename Controller>
Status switchable(const typename Controller::Constants &from, const typename Controller::Constants &to) {
    if (!from.initialized || !to.initialized) return Status::NotInitialized;
    if (from.mode != to.mode) return Status::SwitchMode;
    if (from.h != to.h) return Status::SwitchDelay;
    if (!(from.predictor.sample_period_s() == to.predictor.sample_period_s())) return Status::SwitchSamplePeriod;
    return Status::Ok;
}

/// What a switch writes into the state, formed before anything is written.
template <typename Controller>
struct Reformed {
    typename Controller::VecU trim_change;        ///< M_d' - M_d, added to every input history entry
    typename Controller::VecX horizon_sum;        ///< S under A', B' (0 in a mode without prediction)
    typename Controller::VecU observer_z;         ///< z'(k+1)
    typename Controller::Predictor::State xihat;  ///< truncated to the new order
    typename Controller::VecX applied_correction; ///< chi(k) - xp(k), the filter's new e_f
};

/// Every re-formed value into r (see the top of this file). True when all of them, and every
/// re-formed history entry, are finite.
template <typename Controller>
bool reform(const typename Controller::Constants &from, const typename Controller::Constants &to,
            const typename Controller::State &s, Reformed<Controller> &r) {
    using Scalar = typename Controller::Scalar;
    using VecU = typename Controller::VecU;
    constexpr int slots = Controller::kHistorySlots;
    const typename Controller::Latest &now = s.latest[s.current];
    r.trim_change = to.trim - from.trim;
    Scalar probe = nonfinite_probe(r.trim_change);
    for (int j = 0; j < slots; ++j)
        probe += nonfinite_probe(s.net_input[j] + r.trim_change) + nonfinite_probe(s.horizon_input[j] + r.trim_change);
    r.horizon_sum.setZero();
    if (predicts_state(to.mode))
        horner_horizon_sum(to.A, to.B, RingView<VecU, slots>{s.horizon_input, s.history}, r.trim_change, to.h,
                           r.horizon_sum);
    // u(k-h) + M_d', the input that acted during the last step: age h of the history after it.
    const VecU input_acting = RingView<VecU, slots>{s.net_input, s.history}.newest(to.h) + r.trim_change;
    const VecU &dhat = now.recorded.dhat;
    r.observer_z = to.observer.L() * (to.A * now.state_used + to.B * (input_acting + dhat)) - dhat;
    r.xihat = now.predictor;
    for (int j = to.predictor.order() + 1; j < Controller::Predictor::kTerms; ++j) r.xihat.col(j).setZero();
    r.applied_correction = now.recorded.chi - s.predictions[s.history.head()];
    probe += nonfinite_probe(r.horizon_sum) + nonfinite_probe(input_acting) + nonfinite_probe(r.observer_z) +
             nonfinite_probe(r.xihat) + nonfinite_probe(r.applied_correction);
    return probe == Scalar(0);
}

/// Writes r into s: the histories under the new trim, the horizon sum as a complete block,
/// the observer, the predictor and the filter, into the record the next step reads (and the
/// predictor and filter into both records: a step writes only the predictor's terms up to
/// its order, so the spare's must be the truncated ones too).
template <typename Controller>
void commit(const typename Controller::Constants &to, const Reformed<Controller> &r, typename Controller::State &s) {
    using VecU = typename Controller::VecU;
    if (!(r.trim_change.array() == typename Controller::Scalar(0)).all()) {  // an unchanged trim keeps every bit
        for (int j = 0; j < Controller::kHistorySlots; ++j) {
            s.net_input[j] = VecU(s.net_input[j] + r.trim_change);
            s.horizon_input[j] = VecU(s.horizon_input[j] + r.trim_change);
        }
    }
    typename Controller::Latest &now = s.latest[s.current];
    if constexpr (Controller::Horizon::has_state) {
        if (predicts_state(to.mode)) {
            typename Controller::Horizon::State complete = to.horizon.initial_state();
            complete.block[complete.fresh] = r.horizon_sum;
            now.horizon = complete;
        }
    }
    now.observer.z = r.observer_z;
    now.handover = -now.recorded.u;  // the next step's lead is then its law - u(k-1)
    now.handover_start = typename Controller::Scalar(1);
    for (typename Controller::Latest &l : s.latest) {
        l.predictor = r.xihat;
        if (corrects_prediction(to.mode)) l.filtered_error = r.applied_correction;
    }
}

}  // namespace detail

/// Re-forms state s, which `from` has been stepping, for the constants `to` (see the top of
/// this file). Ok, or: NotInitialized (either constants), SwitchMode, SwitchDelay,
/// SwitchSamplePeriod, SwitchOverflow; on any of them s is unchanged. The caller then steps s
/// with `to`. Before the first step since reset, s becomes `to`'s sample 0. Init-time.
template <typename Controller>
Status switch_state(const typename Controller::Constants &from, const typename Controller::Constants &to,
                    typename Controller::State &s) {
    const Status why = detail::switchable<Controller>(from, to);
    if (!ok(why)) return why;
    if (s.latest[s.current].recorded.steps == 0) {
        Controller::reset_state(to, s);
        return Status::Ok;
    }
    detail::Reformed<Controller> reformed;
    if (!detail::reform<Controller>(from, to, s, reformed)) return Status::SwitchOverflow;
    detail::commit<Controller>(to, reformed, s);
    return Status::Ok;
}

}  // namespace dpc
