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
// a given configuration. A step whose inputs are not finite writes nothing; one whose
// results are not finite writes only scratch (the spare Latest record and the histories'
// spare slot, which no step reads); both return the safe command.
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
        Scalar handover_decay = Scalar(0);  ///< [-] h / (h + 1): the part of a switch's handover kept per step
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
    /// What one accepted step leaves for the next, apart from the histories. A State holds
    /// two: a step writes the spare one as it goes, and accepting the step makes it current,
    /// so that a rejected step changes nothing and an accepted one copies nothing. A field
    /// that a mode does not use is not written by its steps (and not read).
    struct Latest {
        typename Observer::State observer;
        typename Predictor::State predictor;  ///< xihat (modes that predict the disturbance)
        typename Horizon::State horizon = {};  ///< the horizon sum's own state (empty: direct form)
        VecX filtered_error;                  ///< e_f (when the robustness filter runs)
        Recorded recorded;
        VecX state_used;       ///< the state the step used (measured or bridged)
        std::uint32_t dropouts = 0;  ///< consecutive bridged steps up to that one
        /// [input units] a design switch's handover: the new law's lead over the last command
        /// sent, decaying, which the step subtracts from the law's command (and -u(k-1) from
        /// a switch to its first step). +0 (no switch) subtracts nothing, bit for bit.
        VecU handover;
        Scalar handover_start = Scalar(0);  ///< [-] 1: a switch came before this step (design_switch.hpp), else 0
    };
    /// The histories hold one slot more than the delay capacity: the spare one, which no step
    /// reads (they reach back Capacity - 1 pushes at most), is where a step writes its
    /// values; accepting the step makes it the newest. (So after a step the input that acted
    /// on the plant during it, u(k-h) + M_d, is still there, at age h: bridging reads it.)
    static constexpr int kHistorySlots = Capacity + 1;
    /// What a step advances (and reset rewinds).
    struct State {  // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): the name is the index of the implicit copy of an array member, which clang-tidy 14 reports as declared here
        Latest latest[2];
        unsigned current = 0;  ///< which of latest[] the last accepted step wrote
        // The histories last: every field above then sits within the 1 KB reach of a float
        // load's or store's offset from the State's address, which saves the step an address
        // computation per access (about 20 instructions on a Cortex-M7). The three are pushed
        // together, so one index serves them: a step finds the slot of an age once for all.
        RingIndex<kHistorySlots> history;  ///< where age 0 (j = k-1), 1, ... of the three sit
        VecU net_input[kHistorySlots];      ///< u(j) + M_d
        VecU horizon_input[kHistorySlots];  ///< w(j) = u(j) + M_d + Dhat(j) (Dhat only in proposed)
        VecX predictions[kHistorySlots];    ///< xp(j)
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
    /// The State, for the split API's functions on this object's pair (what step() runs).
    State &state() { return own_state_; }
    const State &state() const { return own_state_; }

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
        c.handover_decay = Scalar(p.delay_steps) / Scalar(p.delay_steps + 1);
        c.observer.configure(p.A, p.B, p.L);
        c.predictor.configure(p.sample_period_s, p.delay_steps, p.predictor_order, p.omega0_rad_s);
        c.horizon.configure(p.A, p.B, p.delay_steps);
        return Status::Ok;
    }

    /// Back to sample 0 with the same configuration: u(j) = -M_d for j < 0 (zero net input),
    /// Dhat(j) = 0, z(0) = L x(0) at the next step. Bounded time, no allocation.
    static void reset_state(const Constants &constants_, State &state_) {
        State &s = state_;
        for (Latest &l : s.latest) {
            l.observer = Observer::initial_state();
            l.predictor = Predictor::initial_state();
            l.horizon = constants_.horizon.initial_state();
            l.filtered_error = VecX::Zero();
            l.recorded = Recorded{VecU::Zero(), VecU::Zero(), VecX::Zero(), VecU::Zero(), 0};
            l.state_used = VecX::Zero();
            l.dropouts = 0;
            l.handover = VecU::Zero();
            l.handover_start = Scalar(0);
        }
        s.current = 0;
        s.history.reset();
        for (int j = 0; j < kHistorySlots; ++j) {
            s.net_input[j] = s.horizon_input[j] = VecU::Zero();
            s.predictions[j] = VecX::Zero();
        }
    }

    /// One control period. x = x(k); x_ref = x_d(k+h) (x_d(k) in mode None), any Eigen
    /// vector expressions of size NX (e.g. a Map over caller memory: no copy); u_ff is an
    /// optional feedforward added before saturation (nullptr for none). On success u_out is
    /// the command to apply now, trim included. On failure u_out = safe_command() and the
    /// controller is unchanged. Real-time: the same operations at every step of a mode.
    template <typename StateVec, typename RefVec>
    static Status step_state(const Constants &constants_, State &state_, const Eigen::MatrixBase<StateVec> &x,
                             const Eigen::MatrixBase<RefVec> &x_ref, const VecU *u_ff, VecU &u_out) {
        return step_on(constants_, state_, x, x_ref, u_ff, u_out, false);
    }

    /// One control period without a measurement: the state is bridged by the model (see
    /// the top of this file). At most max_dropouts consecutive ones; past that limit, or
    /// before the first measured sample since init or reset, DropoutLimit with the safe
    /// command and nothing changed. Otherwise as step(), whose rules it follows for x_ref,
    /// u_ff and overflow. Real-time: the same operations at every call of a mode.
    template <typename RefVec>
    static Status step_dropout_state(const Constants &constants_, State &state_, const Eigen::MatrixBase<RefVec> &x_ref,
                                     const VecU *u_ff, VecU &u_out) {
        VecX bridged;
        const Status s = bridge_dropout(constants_, state_, x_ref, u_ff, bridged, u_out);
        if (!ok(s)) return s;
        return step_on(constants_, state_, bridged, x_ref, u_ff, u_out, true);
    }

    // The two halves of the steps above, public so that a caller can compile the step once
    // for both (the C API does: a step's code is most of libdpc's size).

    /// The step on x, measured (bridged = false) or the state bridge_dropout formed.
    template <typename StateVec, typename RefVec>
    DPC_ALWAYS_INLINE static Status step_on(const Constants &constants_, State &state_,
                                            const Eigen::MatrixBase<StateVec> &x, const Eigen::MatrixBase<RefVec> &x_ref,
                                            const VecU *u_ff, VecU &u_out, bool bridged) {
        static_assert(StateVec::SizeAtCompileTime == NX && RefVec::SizeAtCompileTime == NX, "x and x_ref need NX entries");
        const Constants &c = constants_;
        if (!c.initialized) {
            u_out.setZero();
            return Status::NotInitialized;
        }
        if (!(nonfinite_probe(x) == Scalar(0))) return reject(constants_, Status::NonFiniteState, u_out);
        if (!(nonfinite_probe(x_ref) == Scalar(0))) return reject(constants_, Status::NonFiniteReference, u_out);
        if (u_ff != nullptr && !(nonfinite_probe(*u_ff) == Scalar(0))) return reject(constants_, Status::NonFiniteFeedforward, u_out);
        return advance(constants_, state_, x, x_ref, u_ff, u_out, bridged);
    }

    /// The checks of a step without a measurement and the state that bridges it,
    /// x^(k) = A x_used(k-1) + B [u(k-1-h) + M_d + dhat(k-1)]. Not Ok: u_out is what that
    /// step returns, and nothing changed (a bridged state that is not finite is an overflow).
    template <typename RefVec>
    DPC_ALWAYS_INLINE static Status bridge_dropout(const Constants &constants_, const State &state_,
                                                   const Eigen::MatrixBase<RefVec> &x_ref, const VecU *u_ff,
                                                   VecX &bridged, VecU &u_out) {
        static_assert(RefVec::SizeAtCompileTime == NX, "x_ref needs NX entries");
        const Constants &c = constants_;
        const Latest &now = state_.latest[state_.current];
        if (!c.initialized) {
            u_out.setZero();
            return Status::NotInitialized;
        }
        if (!(nonfinite_probe(x_ref) == Scalar(0))) return reject(constants_, Status::NonFiniteReference, u_out);
        if (u_ff != nullptr && !(nonfinite_probe(*u_ff) == Scalar(0))) return reject(constants_, Status::NonFiniteFeedforward, u_out);
        if (now.recorded.steps == 0 || now.dropouts >= c.max_dropouts) return reject(constants_, Status::DropoutLimit, u_out);
        const VecU &input_acting = state_.net_input[state_.history.slot(c.h)];  // u(k-1-h) + M_d
        Scalar Ax[NX], Bw[NX];
        mat_vec(c.A, now.state_used, Ax);
        mat_vec(c.B, input_acting + now.recorded.dhat, Bw);
        DPC_UNROLL
        for (int r = 0; r < NX; ++r) bridged(r) = Ax[r] + Bw[r];
        if (!(nonfinite_probe(bridged) == Scalar(0))) return reject(constants_, Status::StepOverflow, u_out);
        return Status::Ok;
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
        const Latest &now = state_.latest[state_.current];
        const Recorded &r = now.recorded;
        return Telemetry{r.dhat, r.dpred, r.chi, state_.predictions[state_.history.head()], r.u, r.steps, now.dropouts};
    }

private:
    /// The step of MODEL.md section 3 on the state x (measured, or bridged by step_dropout),
    /// with finite inputs: the stages in order, each writing its results straight into the
    /// spare Latest and the histories' spare slot, then the commit if every result is finite,
    /// which only makes those current. Values stay in registers no longer than their stage.
    template <typename StateVec, typename RefVec>
    DPC_ALWAYS_INLINE static Status advance(const Constants &c, State &state_, const Eigen::MatrixBase<StateVec> &x,
                                            const Eigen::MatrixBase<RefVec> &x_ref, const VecU *u_ff, VecU &u_out,
                                            bool bridged) {
        const State &s = state_;
        const Latest &now = s.latest[s.current];
        Latest &next = state_.latest[1u - s.current];
        const int past = s.history.slot(c.h - 1);  // of j = k-h in the histories
        const int fresh = s.history.spare();       // of j = k, once the step is accepted
        VecX &xp = state_.predictions[fresh];
        predict_state(c, s, now, x, xp);
        const VecU &input_acting = s.net_input[past];  // u(k-h) + M_d
        VecU dhat;
        c.observer.update(now.observer, x, input_acting, dhat, next.observer);  // (3a)
        next.recorded.dhat = dhat;
        Scalar probe = Scalar(0);  // NaN once any result below is not finite
        VecU Dhat;
        predict_disturbance(c, now, next, dhat, Dhat, probe);
        add_held_estimate(c, dhat, xp);
        VecX chi;
        correct_prediction(c, now, next, x, s.predictions[past], xp, chi);
        next.recorded.chi = chi;
        VecU u;
        VecU &horizon_input = state_.horizon_input[fresh];
        apply_law(c, now, next, chi, x_ref, Dhat, u_ff, u, state_.net_input[fresh], horizon_input, probe);
        probe += nonfinite_probe(xp) + nonfinite_probe(chi) + nonfinite_probe(horizon_input) +
                 nonfinite_probe(next.observer.z);
        advance_horizon_sum(c, now, next, s.horizon_input[past], horizon_input, probe);
        if (!(probe == Scalar(0))) return reject(c, Status::StepOverflow, u_out);
        // (3f) commit
        next.recorded.u = u;
        next.recorded.steps = now.recorded.steps + (now.recorded.steps != UINT32_MAX ? 1u : 0u);
        next.state_used = x;
        next.dropouts = bridged ? now.dropouts + 1u : 0u;
        next.handover_start = Scalar(0);
        state_.current = 1u - s.current;
        state_.history.advance();
        u_out = u;
        return Status::Ok;
    }

    /// (3c) xp(k) = A^h x(k) + sum A^i B w(k-1-i), first of the stages: the horizon loop then
    /// has no other values live across it (less register spilling, a smaller stack). Mode
    /// None predicts nothing (its xp is reported as 0).
    template <typename StateVec>
    DPC_ALWAYS_INLINE static void predict_state(const Constants &c, const State &s, const Latest &now,
                                                const Eigen::MatrixBase<StateVec> &x, VecX &xp) {
        if (!predicts_state(c.mode))
            xp.setZero();
        else
            c.horizon.predict(x, RingView<VecU, kHistorySlots>{s.horizon_input, s.history}, now.horizon, xp);
    }

    /// (3b) the disturbance the mode lets into the prediction and the control law.
    DPC_ALWAYS_INLINE static void predict_disturbance(const Constants &c, const Latest &now, Latest &next,
                                                      const VecU &dhat, VecU &Dhat, Scalar &probe) {
        if (predicts_disturbance(c.mode))
            probe += c.predictor.update(now.predictor, dhat, Dhat, next.predictor);
        else if (holds_estimate(c.mode))
            Dhat = dhat;
        else
            Dhat.setZero();
        next.recorded.dpred = Dhat;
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

    /// (3e) u(k) = -K (chi(k) - x_d(k+h)) - Dhat(k) - M_d [+ u_ff] - n(k), then saturation;
    /// the applied u is what every history records: u + M_d, and w = u + M_d (+ Dhat in
    /// proposed). n is a design switch's handover: at the first step after a switch
    /// (start = 1) n = (the new law) - u(k-1), so that the command continues from the last
    /// one, and then n(k+1) = h / (h + 1) n(k), the new design taking over within about the
    /// delay; the histories record the command as sent. Without a switch n = +0, which
    /// subtracts nothing, bit for bit. The start is a 0/1 weight, not a branch, so that
    /// every step does the same operations: n = start law + (the handover kept), where the
    /// switch left -u(k-1) as the handover kept.
    template <typename RefVec>
    DPC_ALWAYS_INLINE static void apply_law(const Constants &c, const Latest &now, Latest &next, const VecX &chi,
                                            const Eigen::MatrixBase<RefVec> &x_ref, const VecU &Dhat,
                                            const VecU *u_ff, VecU &u, VecU &net_input, VecU &horizon_input,
                                            Scalar &probe) {
        Scalar feedback[NU];
        mat_vec(c.K, chi - x_ref, feedback);  // the difference is formed term by term, not stored
        const Scalar start = now.handover_start;
        DPC_UNROLL
        for (int i = 0; i < NU; ++i) {
            Scalar v = (-feedback[i] - Dhat(i)) - c.trim(i);
            if (u_ff != nullptr) v += (*u_ff)(i);
            const Scalar lead = start * v + now.handover(i);
            v -= lead;
            next.handover(i) = c.handover_decay * lead;
            probe += Scalar(0) * v;  // an overflow must not hide behind the saturation
            v = v < c.u_min(i) ? c.u_min(i) : v;
            v = v > c.u_max(i) ? c.u_max(i) : v;
            u(i) = v;
            const Scalar net = v + c.trim(i);
            net_input(i) = net;
            horizon_input(i) = predicts_disturbance(c.mode) ? net + Dhat(i) : net;
        }
    }

    /// (3c) the horizon sum of the next step, from the input leaving the window, w(k-h), and
    /// the new one.
    DPC_ALWAYS_INLINE static void advance_horizon_sum([[maybe_unused]] const Constants &c,
                                                      [[maybe_unused]] const Latest &now,
                                                      [[maybe_unused]] Latest &next,
                                                      [[maybe_unused]] const VecU &leaving,
                                                      [[maybe_unused]] const VecU &horizon_input,
                                                      [[maybe_unused]] Scalar &probe) {
        if constexpr (Horizon::has_state) {
            if (predicts_state(c.mode)) {
                probe += c.horizon.advance(c.A, c.B, now.horizon, leaving, horizon_input, next.horizon);
            }
        }
    }

    /// Whether the robustness filter runs: a configuration, not data.
    static bool uses_filter(const Constants &c) { return corrects_prediction(c.mode) && c.filter_pole > Scalar(0); }

    /// (3d) chi(k) = xp(k) + e_f(k). The prediction error e(k) = x(k) - xp(k-h), with xp(k-h)
    /// = past_prediction, counts once xp(k-h) exists; the "exists" test is a 0/1 weight rather
    /// than a branch, so steps before and after k = h cost the same. The robustness filter
    /// e_f(k) = p e_f(k-1) + (1 - p) e(k) starts from e_f = 0.
    /// With p = 0 (the paper, a configuration, not data) e_f is e itself, taken as it is, with
    /// no product by 1 - p that could change a bit (a signed zero) of the paper's controller.
    template <typename StateVec>
    DPC_ALWAYS_INLINE static void correct_prediction(const Constants &c, const Latest &now, Latest &next,
                                                     const Eigen::MatrixBase<StateVec> &x,
                                                     const VecX &past_prediction, const VecX &xp, VecX &chi) {
        const int h = c.h;
        if (!predicts_state(c.mode)) {
            chi = x;
        } else if (corrects_prediction(c.mode)) {
            const Scalar have_past_prediction =
                now.recorded.steps >= static_cast<std::uint32_t>(h) ? Scalar(1) : Scalar(0);
            if (uses_filter(c)) {
                const VecX &e_f = now.filtered_error;
                DPC_UNROLL
                for (int r = 0; r < NX; ++r) {
                    const Scalar error = have_past_prediction * (x(r) - past_prediction(r));
                    const Scalar e_f_next = c.filter_pole * e_f(r) + c.filter_gain * error;
                    next.filtered_error(r) = e_f_next;
                    chi(r) = xp(r) + e_f_next;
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
