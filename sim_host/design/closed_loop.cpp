#include "closed_loop.hpp"

#include <cmath>
#include <limits>

#include "dpc/config_check.hpp"
#include "dpc/disturbance_predictor.hpp"
#include "spectral_radius.hpp"

namespace dpc::design {

namespace {

using Rows = Eigen::MatrixXd;  // linear functions of s(k), one row each

constexpr int kMaxOrder = 16;  // the C API's build range; the design may use any of it

/// Selector rows of a block of s.
Rows select(int size, int offset, int count) {
    Rows r = Rows::Zero(count, size);
    for (int i = 0; i < count; ++i) r(i, offset + i) = 1;
    return r;
}

ClosedLoopLayout plan(const Design &d, int n, double f) {
    const Mode m = d.mode;
    const int h = d.delay_steps;
    const bool dob = m == Mode::Proposed || m == Mode::DobHold;
    const bool corrects = uses_prediction_correction(m);
    ClosedLoopLayout l;
    int next = 6;
    auto take = [&next](int count) {
        const int at = next;
        next += count;
        return at;
    };
    if (dob) l.observer = take(3);
    if (m == Mode::Proposed) l.predictor = take(3 * (d.predictor_order + 1));
    if (corrects && d.filter_pole > 0) l.filter = take(3);
    const int controller_inputs = m == Mode::None ? 0 : h;
    const int plant_inputs = f > 0 ? n + 1 : n;
    l.input_count = std::max(controller_inputs, plant_inputs);
    if (l.input_count > 0) l.inputs = take(3 * l.input_count);
    l.history_count = h;
    if (m == Mode::Proposed) l.predicted_disturbances = take(3 * h);
    if (corrects) l.predictions = take(3 * h);
    l.size = next;
    return l;
}

}  // namespace

TruePlant nominal_plant(const Design &design) {
    TruePlant p;
    p.A = design.A;
    p.B = design.B;
    p.input_gain = 1;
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
    const Status valid = check_params<65535, kMaxOrder>(d);
    if (!ok(valid)) return std::string("design: ") + status_string(valid);
    if (!std::isfinite(plant.delay_steps) || !(plant.delay_steps >= 0) || plant.delay_steps > 65535)
        return "true delay must be finite, >= 0 and at most 65535 samples";
    if (!all_finite(plant.A) || !all_finite(plant.B) || !std::isfinite(plant.input_gain))
        return "the true plant's A, B and input gain must be finite";

    const Mode m = d.mode;
    const int h = d.delay_steps;
    const int n = static_cast<int>(std::floor(plant.delay_steps));
    const double f = plant.delay_steps - n;
    const ClosedLoopLayout l = plan(d, n, f);
    const int S = l.size;
    const Rows X = select(S, l.x, 6);
    auto input = [&](int j) { return select(S, l.inputs + 3 * (j - 1), 3); };  // v(k-j), j >= 1
    auto past_disturbance = [&](int j) { return select(S, l.predicted_disturbances + 3 * (j - 1), 3); };
    auto past_prediction = [&](int j) { return select(S, l.predictions + 3 * (j - 1), 3); };

    // (3a) dhat(k) = L x - z.
    Rows dhat = Rows::Zero(3, S), Z;
    if (l.observer >= 0) {
        Z = select(S, l.observer, 3);
        dhat = d.L * X - Z;
    }
    // (3b) per axis: Dhat_i = (1 + C_p B_p) dhat_i + C_p (A_p - I) xihat_i, and the next xihat.
    Rows Dhat = Rows::Zero(3, S);
    Rows predictor_next;
    if (m == Mode::Proposed) {
        const int terms = d.predictor_order + 1;
        DisturbancePredictor<double, 3, kMaxOrder> predictor;
        predictor.configure(d.sample_period_s, h, d.predictor_order, d.omega0_rad_s);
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
        predictor_next = Rows::Zero(3 * terms, S);
        for (int i = 0; i < 3; ++i) {
            const Rows xihat = select(S, l.predictor + i * terms, terms);
            predictor_next.middleRows(i * terms, terms) = Ap * xihat + Bp * dhat.row(i);
            Dhat.row(i) = (1 + (Cp * Bp)(0)) * dhat.row(i) + Cp * Ap_minus_I * xihat;
        }
    } else if (m == Mode::DobHold) {
        Dhat = dhat;
    }
    // (3c) xp = A^h x + sum_i A^i B w(k-1-i), w = v (+ Dhat in proposed; dob-hold adds its
    // held estimate over the horizon).
    Rows K_chi, Kxp_new, filter_next;
    if (m == Mode::None) {
        K_chi = d.K * X;
    } else {
        MatXU A_i_B = d.B, horizon_sum = MatXU::Zero();
        MatXX A_h = MatXX::Identity();
        Rows xp = Rows::Zero(6, S);
        for (int i = 0; i < h; ++i) {
            xp += A_i_B * input(i + 1);
            if (m == Mode::Proposed) xp += A_i_B * past_disturbance(i + 1);
            horizon_sum += A_i_B;
            A_i_B = (d.A * A_i_B).eval();
            A_h = (d.A * A_h).eval();
        }
        xp += A_h * X;
        if (m == Mode::DobHold) xp += horizon_sum * dhat;
        Kxp_new = d.K * xp;
        K_chi = Kxp_new;
        if (uses_prediction_correction(m)) {
            // (3d) K e_f(k) = p K e_f(k-1) + (1 - p) (K x(k) - K xp(k-h)); e_f = e when p = 0.
            Rows K_error = d.K * X - past_prediction(h);
            if (l.filter >= 0) {
                K_error = d.filter_pole * select(S, l.filter, 3) + (1 - d.filter_pole) * K_error;
                filter_next = K_error;
            }
            K_chi += K_error;
        }
    }
    // (3e) v(k) = -K chi - Dhat.
    const Rows command = -K_chi - Dhat;

    // The plant: x(k+1) = A_p x + g B_p [(1 - f) v(k-n) + f v(k-n-1)], v(k-0) = command.
    auto acting = [&](int j) { return j == 0 ? command : input(j); };
    Rows plant_input = (1 - f) * acting(n);
    if (f > 0) plant_input += f * acting(n + 1);

    Rows M = Rows::Zero(S, S);
    M.middleRows(l.x, 6) = plant.A * X + (plant.input_gain * plant.B) * plant_input;
    if (l.observer >= 0) {
        // z(k+1) = z + L (A - I) x + L B (v(k-h) + dhat).
        const MatUU LB = d.L * d.B;
        M.middleRows(l.observer, 3) = Z + d.L * (d.A - MatXX::Identity()) * X + LB * (input(h) + dhat);
    }
    if (l.predictor >= 0) M.middleRows(l.predictor, predictor_next.rows()) = predictor_next;
    if (l.filter >= 0) M.middleRows(l.filter, 3) = filter_next;
    auto shift_in = [&](int offset, int count, const Rows &newest) {
        M.middleRows(offset, 3) = newest;
        for (int j = 1; j < count; ++j) M.block(offset + 3 * j, offset + 3 * (j - 1), 3, 3).setIdentity();
    };
    if (l.inputs >= 0) shift_in(l.inputs, l.input_count, command);
    if (l.predicted_disturbances >= 0) shift_in(l.predicted_disturbances, h, Dhat);
    if (l.predictions >= 0) shift_in(l.predictions, h, Kxp_new);

    out.M = std::move(M);
    out.command = command;
    out.layout = l;
    return "";
}

double closed_loop_spectral_radius(const Design &design, const TruePlant &plant) {
    ClosedLoop loop;
    if (!build_closed_loop(design, plant, loop).empty()) return std::numeric_limits<double>::quiet_NaN();
    return spectral_radius(loop.M);
}

}  // namespace dpc::design
