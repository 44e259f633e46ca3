// The delay-compensating predictive controller of the paper (MODEL.md section 3) and its
// four baselines (section 4), one step at a time.
//
//   dhat(k)  disturbance observer                                   (3a, eq. 6)
//   Dhat(k)  predicted disturbance dhat(k+h|k)                      (3b, eqs. 8-22)
//   xp(k)    delay-horizon prediction of x(k+h)                     (3c, eq. 5)
//   chi(k)   xp(k) corrected by the error of xp(k-h) on x(k)        (3d, eq. 29)
//            through the robustness filter e_f (our extension; p = 0 is the paper)
//   u(k)   = -K (chi(k) - x_d(k+h)) - Dhat(k) - M_d [+ u_ff], saturated   (3e, eq. 34)
//   histories of u + M_d, w = u + M_d + Dhat and xp                 (3f)
//
// A sample without a measurement (step_dropout) is bridged by the controller's own model:
// the state it uses is x^(k) = A x_used(k-1) + B [u(k-1-h) + M_d + dhat(k-1)], the one-step
// prediction from the state used last (measured or bridged) with the input that acted
// then and the disturbance estimate held; the rest of the step is the same. Run on the
// bridged state, the observer keeps dhat exactly at its held value over the gap; the first
// measured sample afterwards moves it by L (x(k) - x^(k)), the whole gap's model error,
// which then decays as the observer's error dynamics I - L B.
//
// Constants (fixed at init) and State (advanced by step) are separate types. A Controller
// object holds one of each (the object API); the static *_state functions run the same
// step on caller-owned ones, so that the Constants can be const (in flash) and several
// States can share them. The caller owns the storage, which holds no pointer and can live
// in static memory. No heap, no exceptions, no I/O. Every step does the same arithmetic for
// a given mode. A step whose inputs are not finite writes nothing; one whose results are
// not finite writes only scratch (the spare buffers of the predictor, the horizon sum and
// the robustness filter); both return the safe command.
#pragma once

#include <cstdint>

#include "dpc/config_check.hpp"
#include "dpc/delay_predictor.hpp"
#include "dpc/design_switch.hpp"
#include "dpc/disturbance_observer.hpp"
#include "dpc/disturbance_predictor.hpp"
#include "dpc/finite.hpp"
#include "dpc/ring_buffer.hpp"
#include "dpc/small_linalg.hpp"

namespace dpc {

template <typename Scalar_, int NX_, int NU_, int Capacity_, int MaxOrder_,
          template <typename, int, int, int> class Horizon_ = DelayPredictor>
class Controller {
public:
    using Scalar = Scalar_;
    static constexpr int NX = NX_, NU = NU_, Capacity = Capacity_, MaxOrder = MaxOrder_;
    using D = Dims<Scalar, NX, NU>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;
    using MatUX = typename D::MatUX;
    using Params = ControllerParams<Scalar, NX, NU>;
    using Observer = DisturbanceObserver<Scalar, NX, NU>;
    using Predictor = DisturbancePredictor<Scalar, NU, MaxOrder>;
    using Horizon = Horizon_<Scalar, NX, NU, Capacity>;

    /// What the last accepted step computed (all zero before the first one).
    struct Telemetry {
        VecU dhat;            ///< [input units] disturbance estimate dhat(k)
        VecU dpred;           ///< [input units] Dhat(k), the disturbance the mode uses (0 if none)
        VecX chi;             ///< [rad, rad/s] the state the feedback acts on
        VecX xp;              ///< [rad, rad/s] delay-horizon prediction xp(k) of x(k+h)
        VecU u;               ///< [input units] applied command u(k), trim included
        std::uint32_t steps = 0;     ///< accepted steps since init or reset (saturates)
        std::uint32_t dropouts = 0;  ///< consecutive samples bridged without measurement up to this one
    };

    /// What init derives from the configuration and a step only reads: may live in flash.
    struct Constants {
        bool initialized = false;
        Mode mode = Mode::Proposed;
        int h = 0;
        MatUX K;
        typename D::MatXX A;  ///< the model, for bridging a dropout and advancing the horizon sum
        typename D::MatXU B;
        std::uint32_t max_dropouts = 0;
        VecU trim;
        VecU u_min, u_max;
        Scalar filter_pole = Scalar(0), filter_gain = Scalar(0);  ///< p and 1 - p of the robustness filter
        Observer observer;
        Predictor predictor;
        Horizon horizon;
    };
    /// Telemetry as kept: everything but xp(k), which is the newest entry of its history.
    struct Recorded {
        VecU dhat, dpred;
        VecX chi;
        VecU u;
        std::uint32_t steps = 0;
    };
    /// What a step advances (and reset rewinds).
    struct State {  // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): the name is the index of the implicit copy of an array member, which clang-tidy 14 reports as declared here
        typename Observer::State observer;
        typename Predictor::State predictor[2];  ///< current and spare, see step()
        unsigned predictor_current = 0;
        RingBuffer<VecU, Capacity> net_input;      ///< u(j) + M_d, j = k-1, k-2, ...
        RingBuffer<VecU, Capacity> horizon_input;  ///< w(j) = u(j) + M_d + Dhat(j) (Dhat only in proposed)
        RingBuffer<VecX, Capacity> predictions;    ///< xp(j)
        typename Horizon::State horizon[2] = {};   ///< the horizon sum's own state, current and spare (empty: direct form)
        unsigned horizon_current = 0;
        VecX filtered_error[2];                    ///< e_f(k-1) and a spare, see step() (used if p > 0)
        unsigned filter_current = 0;
        Recorded last;
        VecX state_used;       ///< the state the last accepted step used (measured or bridged)
        VecU input_acting;     ///< u(k-h) + M_d at that step: the input acting on the plant then
        std::uint32_t dropouts = 0;  ///< consecutive bridged steps up to the last accepted one
    };

    // The object API: one controller object holding its Constants and State.

    Controller() = default;  ///< uninitialized: every step returns NotInitialized until init

    /// Non-real-time. Validates everything first; on failure the controller is unchanged.
    Status init(const Params &p) {
        const Status s = init_constants(p, own_constants_);
        if (ok(s)) reset();
        return s;
    }
    /// Back to sample 0 with the same configuration (see reset_state).
    void reset() { reset_state(own_constants_, own_state_); }
    /// One control period on a measured state (see step_state).
    template <typename StateVec, typename RefVec>
    Status step(const Eigen::MatrixBase<StateVec> &x, const Eigen::MatrixBase<RefVec> &x_ref, const VecU *u_ff,
                VecU &u_out) {
        return step_state(own_constants_, own_state_, x, x_ref, u_ff, u_out);
    }
    /// One control period without a measurement (see step_dropout_state).
    template <typename RefVec>
    Status step_dropout(const Eigen::MatrixBase<RefVec> &x_ref, const VecU *u_ff, VecU &u_out) {
        return step_dropout_state(own_constants_, own_state_, x_ref, u_ff, u_out);
    }
    VecU safe_command() const { return safe_command_of(own_constants_); }
    Telemetry telemetry() const { return telemetry_of(own_state_); }
    bool initialized() const { return own_constants_.initialized; }
    Mode mode() const { return own_constants_.mode; }
    int delay_steps() const { return own_constants_.h; }
    const Horizon &horizon() const { return own_constants_.horizon; }
    const Predictor &predictor() const { return own_constants_.predictor; }
    const Observer &observer() const { return own_constants_.observer; }
    const Constants &constants() const { return own_constants_; }

    // The split API: the same operations on caller-owned Constants (const after init, so
    // they may sit in flash) and State (RAM).

    /// Non-real-time. Validates everything first; on failure constants_ is unchanged. Call
    /// reset_state on every State before its first step.
    static Status init_constants(const Params &p, Constants &constants_) {
        const Status s = check_params<Capacity, MaxOrder>(p);
        if (!ok(s)) return s;
        Constants &c = constants_;
        c.initialized = true;
        c.mode = p.mode;
        c.h = p.delay_steps;
        c.K = p.K;
        c.A = p.A;
        c.B = p.B;
        c.max_dropouts = p.max_dropouts;
        c.trim = p.trim_input;
        c.u_min = p.u_min;
        c.u_max = p.u_max;
        c.filter_pole = p.filter_pole;
        c.filter_gain = Scalar(1) - p.filter_pole;
        c.observer.configure(p.A, p.B, p.L);
        c.predictor.configure(p.sample_period_s, p.delay_steps, p.predictor_order, p.omega0_rad_s);
        c.horizon.configure(p.A, p.B, p.delay_steps);
        return Status::Ok;
    }

    /// Back to sample 0 with the same configuration: u(j) = -M_d for j < 0 (zero net input),
    /// Dhat(j) = 0, z(0) = L x(0) at the next step. Bounded time, no allocation.
    static void reset_state(const Constants &constants_, State &state_) {
        State &s = state_;
        s.observer = Observer::initial_state();
        s.predictor[0] = s.predictor[1] = Predictor::initial_state();
        s.predictor_current = 0;
        s.net_input.fill(VecU::Zero());
        s.horizon_input.fill(VecU::Zero());
        s.predictions.fill(VecX::Zero());
        s.horizon[0] = s.horizon[1] = constants_.horizon.initial_state();
        s.horizon_current = 0;
        s.filtered_error[0] = s.filtered_error[1] = VecX::Zero();
        s.filter_current = 0;
        s.last = Recorded{VecU::Zero(), VecU::Zero(), VecX::Zero(), VecU::Zero(), 0};
        s.state_used = VecX::Zero();
        s.input_acting = VecU::Zero();
        s.dropouts = 0;
    }

    /// One control period. x = x(k); x_ref = x_d(k+h) (x_d(k) in mode None), any Eigen
    /// vector expressions of size NX (e.g. a Map over caller memory: no copy); u_ff is an
    /// optional feedforward added before saturation (nullptr for none). On success u_out is
    /// the command to apply now, trim included. On failure u_out = safe_command() and the
    /// controller is unchanged. Real-time: the same operations at every step of a mode.
    template <typename StateVec, typename RefVec>
    static Status step_state(const Constants &constants_, State &state_, const Eigen::MatrixBase<StateVec> &x,
                             const Eigen::MatrixBase<RefVec> &x_ref, const VecU *u_ff, VecU &u_out) {
        static_assert(StateVec::SizeAtCompileTime == NX && RefVec::SizeAtCompileTime == NX, "x and x_ref need NX entries");
        const Constants &c = constants_;
        if (!c.initialized) {
            u_out.setZero();
            return Status::NotInitialized;
        }
        if (!(nonfinite_probe(x) == Scalar(0))) return reject(constants_, Status::NonFiniteState, u_out);
        if (!(nonfinite_probe(x_ref) == Scalar(0))) return reject(constants_, Status::NonFiniteReference, u_out);
        if (u_ff != nullptr && !(nonfinite_probe(*u_ff) == Scalar(0))) return reject(constants_, Status::NonFiniteFeedforward, u_out);
        return advance(constants_, state_, x, x_ref, u_ff, u_out, false);
    }

    /// One control period without a measurement: the state is bridged by the model (see
    /// the top of this file). At most max_dropouts consecutive ones; past that limit, or
    /// before the first measured sample since init or reset, DropoutLimit with the safe
    /// command and nothing changed. Otherwise as step(), whose rules it follows for x_ref,
    /// u_ff and overflow. Real-time: the same operations at every call of a mode.
    template <typename RefVec>
    static Status step_dropout_state(const Constants &constants_, State &state_, const Eigen::MatrixBase<RefVec> &x_ref,
                                     const VecU *u_ff, VecU &u_out) {
        static_assert(RefVec::SizeAtCompileTime == NX, "x_ref needs NX entries");
        const Constants &c = constants_;
        const State &s = state_;
        if (!c.initialized) {
            u_out.setZero();
            return Status::NotInitialized;
        }
        if (!(nonfinite_probe(x_ref) == Scalar(0))) return reject(constants_, Status::NonFiniteReference, u_out);
        if (u_ff != nullptr && !(nonfinite_probe(*u_ff) == Scalar(0))) return reject(constants_, Status::NonFiniteFeedforward, u_out);
        if (s.last.steps == 0 || s.dropouts >= c.max_dropouts) return reject(constants_, Status::DropoutLimit, u_out);
        Scalar Ax[NX], Bw[NX];
        mat_vec(c.A, s.state_used, Ax);
        mat_vec(c.B, s.input_acting + s.last.dhat, Bw);
        VecX bridged;
        DPC_UNROLL
        for (int r = 0; r < NX; ++r) bridged(r) = Ax[r] + Bw[r];
        return advance(constants_, state_, bridged, x_ref, u_ff, u_out, true);
    }

    /// The command returned by a rejected step: the trim -M_d (zero net moment as modelled),
    /// clamped to the input limits. (A never-initialized controller returns zeros.)
    static VecU safe_command_of(const Constants &constants_) {
        const Constants &c = constants_;
        // 0 - trim rather than -trim: zero entries come out as +0, not -0.
        return c.initialized ? VecU((VecU::Zero() - c.trim).cwiseMax(c.u_min).cwiseMin(c.u_max)) : VecU::Zero();
    }

    /// What the last accepted step computed (xp(k) is read back from its history).
    static Telemetry telemetry_of(const State &state_) {
        const Recorded &r = state_.last;
        return Telemetry{r.dhat, r.dpred, r.chi, state_.predictions.newest(0), r.u, r.steps, state_.dropouts};
    }

private:
    /// The step of MODEL.md section 3 on the state x (measured, or bridged by step_dropout),
    /// with finite inputs: the stages in order, then the commit if every result is finite.
    /// What the stages form are locals here, not a struct, so that they stay in registers
    /// (gathered in one, they cost a Cortex-M7 step 40 instructions and 100 B of stack).
    template <typename StateVec, typename RefVec>
    DPC_ALWAYS_INLINE static Status advance(const Constants &c, State &state_, const Eigen::MatrixBase<StateVec> &x,
                                            const Eigen::MatrixBase<RefVec> &x_ref, const VecU *u_ff, VecU &u_out,
                                            bool bridged) {
        const State &s = state_;
        VecX xp, chi;
        predict_state(c, s, x, xp);
        VecU dhat;
        typename Observer::State observer_next;
        const VecU &input_acting = s.net_input.newest(c.h - 1);  // u(k-h) + M_d
        c.observer.update(s.observer, x, input_acting, dhat, observer_next);  // (3a)
        VecU Dhat;
        Scalar probe = Scalar(0);  // NaN once any result below is not finite
        const unsigned predictor_next = 1u - s.predictor_current;
        predict_disturbance(c, state_, predictor_next, dhat, Dhat, probe);
        add_held_estimate(c, dhat, xp);
        correct_prediction(c, state_, x, xp, chi);
        VecU u, net_input, horizon_input;
        apply_law(c, chi, x_ref, Dhat, u_ff, u, net_input, horizon_input, probe);
        probe += nonfinite_probe(xp) + nonfinite_probe(chi) + nonfinite_probe(horizon_input) +
                 nonfinite_probe(observer_next.z);
        const unsigned horizon_next = 1u - s.horizon_current;
        advance_horizon_sum(c, state_, horizon_next, horizon_input, probe);
        if (!(probe == Scalar(0))) return reject(c, Status::StepOverflow, u_out);
        State &w = state_;  // (3f) commit
        w.state_used = x;
        w.input_acting = input_acting;  // read before the push below moves the history
        w.dropouts = bridged ? s.dropouts + 1u : 0u;
        w.observer = observer_next;
        push_histories(c, w, predictor_next, horizon_next, net_input, horizon_input, xp);
        record(w.last, dhat, Dhat, chi, u);
        u_out = u;
        return Status::Ok;
    }

    /// (3c) xp(k) = A^h x(k) + sum A^i B w(k-1-i), first of the stages: the horizon loop then
    /// has no other values live across it (less register spilling, a smaller stack). Mode
    /// None predicts nothing (its xp is reported as 0).
    template <typename StateVec>
    DPC_ALWAYS_INLINE static void predict_state(const Constants &c, const State &s,
                                                const Eigen::MatrixBase<StateVec> &x, VecX &xp) {
        if (!predicts_state(c.mode))
            xp.setZero();
        else
            c.horizon.predict(x, s.horizon_input, s.horizon[s.horizon_current], xp);
    }

    /// (3b) the disturbance the mode lets into the prediction and the control law. The
    /// predictor's next state goes straight into its spare buffer: a rejected step leaves the
    /// current one untouched, and the commit only flips the index.
    DPC_ALWAYS_INLINE static void predict_disturbance(const Constants &c, State &state_, unsigned predictor_next,
                                                      const VecU &dhat, VecU &Dhat, Scalar &probe) {
        const State &s = state_;
        if (predicts_disturbance(c.mode)) {
            typename Predictor::State &next = state_.predictor[predictor_next];
            c.predictor.update(s.predictor[s.predictor_current], dhat, Dhat, next);
            probe += nonfinite_probe(next);
        } else if (holds_estimate(c.mode)) {
            Dhat = dhat;
        } else {
            Dhat.setZero();
        }
    }

    /// dob-hold (section 4): dhat(k) held over the whole horizon adds (sum_{i<h} A^i B) dhat(k)
    /// to the prediction.
    // cppcheck-suppress constParameter ; xp is written through Eigen's operator(), which cppcheck does not parse
    DPC_ALWAYS_INLINE static void add_held_estimate(const Constants &c, const VecU &dhat, VecX &xp) {
        if (!holds_estimate(c.mode)) return;
        Scalar held[NX];
        mat_vec(c.horizon.horizon_input_sum(), dhat, held);
        DPC_UNROLL
        for (int r = 0; r < NX; ++r) xp(r) += held[r];
    }

    /// (3e) u(k) = -K (chi(k) - x_d(k+h)) - Dhat(k) - M_d [+ u_ff], then saturation; the
    /// applied u is what every history records: u + M_d, and w = u + M_d (+ Dhat in proposed).
    template <typename RefVec>
    DPC_ALWAYS_INLINE static void apply_law(const Constants &c, const VecX &chi, const Eigen::MatrixBase<RefVec> &x_ref,
                                            const VecU &Dhat, const VecU *u_ff, VecU &u, VecU &net_input,
                                            VecU &horizon_input, Scalar &probe) {
        Scalar feedback[NU];
        mat_vec(c.K, chi - x_ref, feedback);  // the difference is formed term by term, not stored
        DPC_UNROLL
        for (int i = 0; i < NU; ++i) {
            Scalar v = (-feedback[i] - Dhat(i)) - c.trim(i);
            if (u_ff != nullptr) v += (*u_ff)(i);
            probe += Scalar(0) * v;  // an overflow must not hide behind the saturation
            v = v < c.u_min(i) ? c.u_min(i) : v;
            v = v > c.u_max(i) ? c.u_max(i) : v;
            u(i) = v;
            net_input(i) = v + c.trim(i);
            horizon_input(i) = predicts_disturbance(c.mode) ? net_input(i) + Dhat(i) : net_input(i);
        }
    }

    /// (3c) the horizon sum of the next step, from the history as this step read it and the
    /// new input, written straight into the spare buffer like the predictor's. One probe of
    /// P + R covers both: a sum with an Inf or NaN term is not finite.
    DPC_ALWAYS_INLINE static void advance_horizon_sum([[maybe_unused]] const Constants &c,
                                                      [[maybe_unused]] State &state_,
                                                      [[maybe_unused]] unsigned horizon_next,
                                                      [[maybe_unused]] const VecU &horizon_input,
                                                      [[maybe_unused]] Scalar &probe) {
        if constexpr (Horizon::has_state) {
            if (predicts_state(c.mode)) {
                const State &s = state_;
                typename Horizon::State &next = state_.horizon[horizon_next];
                c.horizon.advance(c.A, c.B, s.horizon[s.horizon_current], s.horizon_input, horizon_input, next);
                probe += nonfinite_probe(next.block[0] + next.block[1]);
            }
        }
    }

    /// (3f) the histories take the step's values, and the spare buffers it wrote become current.
    DPC_ALWAYS_INLINE static void push_histories(const Constants &c, State &w, unsigned predictor_next,
                                                 [[maybe_unused]] unsigned horizon_next, const VecU &net_input,
                                                 const VecU &horizon_input, const VecX &xp) {
        if (predicts_disturbance(c.mode)) w.predictor_current = predictor_next;
        w.net_input.push(net_input);
        w.horizon_input.push(horizon_input);
        w.predictions.push(xp);
        if constexpr (Horizon::has_state) {
            if (predicts_state(c.mode)) w.horizon_current = horizon_next;
        }
        if (uses_filter(c)) w.filter_current = 1u - w.filter_current;
    }

    /// (3f) what telemetry reports of the step.
    DPC_ALWAYS_INLINE static void record(Recorded &t, const VecU &dhat, const VecU &Dhat, const VecX &chi,
                                         const VecU &u) {
        t.dhat = dhat;
        t.dpred = Dhat;
        t.chi = chi;
        t.u = u;
        t.steps += t.steps != UINT32_MAX ? 1u : 0u;
    }

    /// Whether the robustness filter runs: a configuration, not data.
    static bool uses_filter(const Constants &c) { return corrects_prediction(c.mode) && c.filter_pole > Scalar(0); }

    /// (3d) chi(k) = xp(k) + e_f(k). The prediction error e(k) = x(k) - xp(k-h) counts once
    /// xp(k-h) exists; the "exists" test is a 0/1 weight rather than a branch, so steps
    /// before and after k = h cost the same. The robustness filter
    /// e_f(k) = p e_f(k-1) + (1 - p) e(k) starts from e_f = 0 and writes its next state into
    /// its spare buffer (state_.filtered_error, the one not current), like the predictor.
    /// With p = 0 (the paper, a configuration, not data) e_f is e itself, taken as it is, with
    /// no product by 1 - p that could change a bit (a signed zero) of the paper's controller.
    template <typename StateVec>
    DPC_ALWAYS_INLINE static void correct_prediction(const Constants &c, State &state_,
                                                     const Eigen::MatrixBase<StateVec> &x, const VecX &xp, VecX &chi) {
        const State &s = state_;
        const int h = c.h;
        if (!predicts_state(c.mode)) {
            chi = x;
        } else if (corrects_prediction(c.mode)) {
            const Scalar have_past_prediction = s.last.steps >= static_cast<std::uint32_t>(h) ? Scalar(1) : Scalar(0);
            const VecX &past_prediction = s.predictions.newest(h - 1);
            if (uses_filter(c)) {
                const VecX &e_f = s.filtered_error[s.filter_current];
                Scalar *e_f_next = state_.filtered_error[1u - s.filter_current].data();
                DPC_UNROLL
                for (int r = 0; r < NX; ++r) {
                    const Scalar error = have_past_prediction * (x(r) - past_prediction(r));
                    e_f_next[r] = c.filter_pole * e_f(r) + c.filter_gain * error;
                    chi(r) = xp(r) + e_f_next[r];
                }
            } else {
                DPC_UNROLL
                for (int r = 0; r < NX; ++r) chi(r) = xp(r) + have_past_prediction * (x(r) - past_prediction(r));
            }
        } else {
            chi = xp;
        }
    }

    static Status reject(const Constants &constants_, Status why, VecU &u_out) {
        u_out = safe_command_of(constants_);
        return why;
    }

    Constants own_constants_;
    State own_state_;

public:
    /// Non-real-time, not for every period: another design (gains, observer, predictor,
    /// filter, model) from the next step on, keeping the physical histories
    /// (design_switch.hpp). Validates p in full, forms its constants aside, re-forms the
    /// state; on any failure the controller is unchanged. Before init: NotInitialized.
    Status switch_config(const Params &p) {
        if (!own_constants_.initialized) return Status::NotInitialized;
        Constants next;
        const Status valid = init_constants(p, next);
        if (!ok(valid)) return valid;
        const Status s = switch_state<Controller>(own_constants_, next, own_state_);
        if (ok(s)) own_constants_ = next;
        return s;
    }
};

}  // namespace dpc
