#include "closed_loop.hpp"

#include <cmath>
#include <limits>

#include "dpc/config_check.hpp"
#include "dpc/disturbance_predictor.hpp"
#include "dpc/horizon_powers.hpp"
#include "design_limits.hpp"
#include "spectral_radius.hpp"

namespace dpc::design {

namespace {

using Rows = Eigen::MatrixXd;  // linear functions of the columns [s(k); w(k)], one row each

/// Selector rows of a block of the columns.
Rows select(int columns, int offset, int count) {
    Rows r = Rows::Zero(count, columns);
    for (int i = 0; i < count; ++i) r(i, offset + i) = 1;
    return r;
}

/// The true delay h_p = whole + fraction.
struct TrueDelay {
    int whole;
    double fraction;
    int line_length() const { return fraction > 0 ? whole + 1 : whole; }
};

ClosedLoopLayout plan(const Design &d, const TrueDelay &delay, bool broken_at_input) {
    const Mode m = d.mode;
    const int h = d.delay_steps;
    const bool dob = predicts_disturbance(m) || holds_estimate(m);
    const bool corrects = corrects_prediction(m);
    ClosedLoopLayout l;
    int next = 6;
    auto take = [&next](int count) {
        const int at = next;
        next += count;
        return at;
    };
    if (dob) l.observer = take(3);
    if (predicts_disturbance(m)) l.predictor = take(3 * (d.predictor_order + 1));
    if (corrects && d.filter_pole > 0) l.filter = take(3);
    const int controller_inputs = predicts_state(m) ? h : 0;
    if (broken_at_input) {
        // The controller's record of its commands and the plant's delay line are two signals.
        l.input_count = controller_inputs;
        if (l.input_count > 0) l.inputs = take(3 * l.input_count);
        l.plant_input_count = delay.line_length();
        if (l.plant_input_count > 0) l.plant_inputs = take(3 * l.plant_input_count);
    } else {
        l.input_count = std::max(controller_inputs, delay.line_length());
        if (l.input_count > 0) l.inputs = take(3 * l.input_count);
        l.plant_inputs = l.inputs;
        l.plant_input_count = l.input_count;
    }
    l.history_count = h;
    if (predicts_disturbance(m)) l.predicted_disturbances = take(3 * h);
    if (corrects) l.predictions = take(3 * h);
    l.size = next;
    if (broken_at_input) l.plant_input_now = next;
    return l;
}

/// The controller's signals at k, as rows over the columns.
struct ControllerRows {
    Rows x;               ///< x(k), 6
    Rows z;               ///< observer state, 3
    Rows dhat;            ///< (3a) dhat(k), 3
    Rows Dhat;            ///< (3b) Dhat(k), 3
    Rows predictor_next;  ///< (3b) xihat(k+1), 3 (r+1)
    Rows Kxp;             ///< (3c) K xp(k), 3
    Rows filter_next;     ///< (3d) K e_f(k), 3
    Rows K_chi;           ///< (3d) K chi(k), 3
    Rows command;         ///< (3e) v(k) = u(k) + M_d, 3
};

struct Columns {
    const ClosedLoopLayout &l;
    int count;
    Rows block(int offset, int rows) const { return select(count, offset, rows); }
    Rows input(int j) const { return block(l.inputs + 3 * (j - 1), 3); }  ///< v(k-j), j >= 1
    Rows past_disturbance(int j) const { return block(l.predicted_disturbances + 3 * (j - 1), 3); }
    Rows past_prediction(int j) const { return block(l.predictions + 3 * (j - 1), 3); }
    Rows plant_input(int j) const { return block(l.plant_inputs + 3 * (j - 1), 3); }
};

/// (3a) dhat(k) = L x - z.
void observer_stage(const Design &d, const Columns &c, ControllerRows &r) {
    r.dhat = Rows::Zero(3, c.count);
    if (c.l.observer < 0) return;
    r.z = c.block(c.l.observer, 3);
    r.dhat = d.L * r.x - r.z;
}

/// (3b) per axis: Dhat_i = (1 + C_p B_p) dhat_i + C_p (A_p - I) xihat_i, and the next xihat.
void predictor_stage(const Design &d, const Columns &c, ControllerRows &r) {
    r.Dhat = Rows::Zero(3, c.count);
    if (holds_estimate(d.mode)) r.Dhat = r.dhat;
    if (!predicts_disturbance(d.mode)) return;
    const int terms = d.predictor_order + 1;
    DisturbancePredictor<double, 3, kDesignMaxOrder> predictor;
    predictor.configure(d.sample_period_s, d.delay_steps, d.predictor_order, d.omega0_rad_s);
    Eigen::MatrixXd Ap = Eigen::MatrixXd::Identity(terms, terms);
    Eigen::VectorXd Bp(terms);
    Eigen::RowVectorXd Cp(terms);
    for (int j = 0; j < terms; ++j) {
        if (j + 1 < terms) Ap(j, j + 1) = d.sample_period_s;
        Ap(j, 0) -= predictor.gains_times_T()(j);
        Bp(j) = predictor.gains_times_T()(j);
        Cp(j) = predictor.horizon_coefficients()(j);
    }
    const Eigen::MatrixXd Ap_minus_I = Ap - Eigen::MatrixXd::Identity(terms, terms);
    r.predictor_next = Rows::Zero(3 * terms, c.count);
    for (int i = 0; i < 3; ++i) {
        const Rows xihat = c.block(c.l.predictor + i * terms, terms);
        r.predictor_next.middleRows(i * terms, terms) = Ap * xihat + Bp * r.dhat.row(i);
        r.Dhat.row(i) = (1 + (Cp * Bp)(0)) * r.dhat.row(i) + Cp * Ap_minus_I * xihat;
    }
}

/// (3c) K xp, xp = A^h x + sum_i A^i B w(k-1-i), w = v (+ Dhat in proposed; dob-hold adds
/// its held estimate over the horizon).
void horizon_stage(const Design &d, const Columns &c, ControllerRows &r) {
    MatXU horizon_sum = MatXU::Zero();
    Rows xp = Rows::Zero(6, c.count);
    walk_input_powers(d.A, d.B, d.delay_steps, [&](int i, const MatXU &A_i_B) {
        xp += A_i_B * c.input(i + 1);
        if (predicts_disturbance(d.mode)) xp += A_i_B * c.past_disturbance(i + 1);
        horizon_sum += A_i_B;
    });
    xp += state_power(d.A, d.delay_steps) * r.x;
    if (holds_estimate(d.mode)) xp += horizon_sum * r.dhat;
    r.Kxp = d.K * xp;
}

/// (3d) K chi = K xp + K e_f, K e_f(k) = p K e_f(k-1) + (1 - p) (K x(k) - K xp(k-h)); e_f = e
/// when p = 0.
void correction_stage(const Design &d, const Columns &c, ControllerRows &r) {
    r.K_chi = r.Kxp;
    if (!corrects_prediction(d.mode)) return;
    Rows K_error = d.K * r.x - c.past_prediction(d.delay_steps);
    if (c.l.filter >= 0) {
        K_error = d.filter_pole * c.block(c.l.filter, 3) + (1 - d.filter_pole) * K_error;
        r.filter_next = K_error;
    }
    r.K_chi += K_error;
}

/// (3a)-(3e): the command v(k) = -K chi - Dhat as rows over the columns.
ControllerRows controller_rows(const Design &d, const Columns &c) {
    ControllerRows r;
    r.x = c.block(c.l.x, 6);
    observer_stage(d, c, r);
    predictor_stage(d, c, r);
    if (!predicts_state(d.mode)) {
        r.K_chi = d.K * r.x;
    } else {
        horizon_stage(d, c, r);
        correction_stage(d, c, r);
    }
    r.command = -r.K_chi - r.Dhat;
    return r;
}

/// The next state: the plant x(k+1) = A_p x + g B_p [(1 - f) w(k-n) + f w(k-n-1)], the
/// controller's states and the histories shifted by one sample. w(k-0) is the command in
/// the closed loop, the loop's external input where it is broken.
Rows next_state(const Design &d, const TruePlant &plant, const TrueDelay &delay, const Columns &c,
                const ControllerRows &r) {
    const ClosedLoopLayout &l = c.l;
    const Rows w_now = l.plant_input_now >= 0 ? c.block(l.plant_input_now, 3) : r.command;
    auto acting = [&](int j) { return j == 0 ? w_now : c.plant_input(j); };
    Rows plant_input = (1 - delay.fraction) * acting(delay.whole);
    if (delay.fraction > 0) plant_input += delay.fraction * acting(delay.whole + 1);

    Rows M = Rows::Zero(l.size, c.count);
    M.middleRows(l.x, 6) = plant.A * r.x + (plant.B * plant.input_gain.asDiagonal()) * plant_input;
    if (l.observer >= 0) {
        // z(k+1) = z + L (A - I) x + L B (v(k-h) + dhat).
        const MatUU LB = d.L * d.B;
        M.middleRows(l.observer, 3) = r.z + d.L * (d.A - MatXX::Identity()) * r.x + LB * (c.input(d.delay_steps) + r.dhat);
    }
    if (l.predictor >= 0) M.middleRows(l.predictor, r.predictor_next.rows()) = r.predictor_next;
    if (l.filter >= 0) M.middleRows(l.filter, 3) = r.filter_next;
    auto shift_in = [&](int offset, int count, const Rows &newest) {
        M.middleRows(offset, 3) = newest;
        for (int j = 1; j < count; ++j) M.block(offset + 3 * j, offset + 3 * (j - 1), 3, 3).setIdentity();
    };
    if (l.inputs >= 0) shift_in(l.inputs, l.input_count, r.command);
    if (l.plant_inputs >= 0 && l.plant_inputs != l.inputs) shift_in(l.plant_inputs, l.plant_input_count, w_now);
    if (l.predicted_disturbances >= 0) shift_in(l.predicted_disturbances, l.history_count, r.Dhat);
    if (l.predictions >= 0) shift_in(l.predictions, l.history_count, r.Kxp);
    return M;
}

}  // namespace

std::string check_loop_inputs(const Design &d, const TruePlant &plant) {
    const Status valid = check_params<kDesignMaxDelay, kDesignMaxOrder>(d);
    if (!ok(valid)) return std::string("design: ") + status_string(valid);
    if (!std::isfinite(plant.delay_steps) || !(plant.delay_steps >= 0) || plant.delay_steps > kDesignMaxDelay)
        return "true delay must be finite, >= 0 and at most " + std::to_string(kDesignMaxDelay) + " samples";
    if (!all_finite(plant.A) || !all_finite(plant.B) || !all_finite(plant.input_gain))
        return "the true plant's A, B and input gains must be finite";
    return "";
}

namespace {

/// The one-step map over [s(k); w(k)] (w(k) only where the loop is broken), and the command.
std::string build(const Design &d, const TruePlant &plant, bool broken_at_input, Rows &map, Rows &command,
                  ClosedLoopLayout &layout) {
    const std::string why = check_loop_inputs(d, plant);
    if (!why.empty()) return why;
    const int whole = static_cast<int>(std::floor(plant.delay_steps));
    const TrueDelay delay{whole, plant.delay_steps - whole};
    layout = plan(d, delay, broken_at_input);
    const Columns c{layout, broken_at_input ? layout.size + 3 : layout.size};
    const ControllerRows r = controller_rows(d, c);
    map = next_state(d, plant, delay, c, r);
    command = r.command;
    return "";
}

}  // namespace

TruePlant nominal_plant(const Design &design) {
    TruePlant p;
    p.A = design.A;
    p.B = design.B;
    p.input_gain = VecU::Ones();
    p.delay_steps = design.delay_steps;
    return p;
}

std::string set_plant_model(const HeliParams<double> &heli, double sample_period_s, Discretization method,
                            TruePlant &plant) {
    MatXX A_c;
    MatXU B_c;
    Status s = continuous_heli_model(heli, A_c, B_c);
    if (ok(s)) s = discretize<double, 6, 3>(A_c, B_c, sample_period_s, method, plant.A, plant.B);
    return ok(s) ? "" : std::string("plant model: ") + status_string(s);
}

std::string build_closed_loop(const Design &d, const TruePlant &plant, ClosedLoop &out) {
    Rows M, command;
    ClosedLoopLayout layout;
    const std::string why = build(d, plant, false, M, command, layout);
    if (!why.empty()) return why;
    out.M = std::move(M);
    out.command = std::move(command);
    out.layout = layout;
    return "";
}

std::string build_loop_at_input(const Design &d, const TruePlant &plant, LoopAtInput &out) {
    Rows map, command;
    ClosedLoopLayout layout;
    const std::string why = build(d, plant, true, map, command, layout);
    if (!why.empty()) return why;
    out.A = map.leftCols(layout.size);
    out.B = map.rightCols(3);
    out.C = command.leftCols(layout.size);
    out.layout = layout;
    return "";
}

double closed_loop_spectral_radius(const Design &design, const TruePlant &plant) {
    ClosedLoop loop;
    if (!build_closed_loop(design, plant, loop).empty()) return std::numeric_limits<double>::quiet_NaN();
    return spectral_radius(loop.M);
}

}  // namespace dpc::design
