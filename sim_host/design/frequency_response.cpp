#include "frequency_response.hpp"

#include <Eigen/LU>
#include <cmath>

#include "design_limits.hpp"
#include "dpc/disturbance_predictor.hpp"
#include "dpc/horizon_powers.hpp"
#include "sim/units.hpp"

namespace dpc::design {

namespace {

using Complex = std::complex<double>;
using Mat6c = Eigen::Matrix<Complex, 6, 6>;
using Mat63c = Eigen::Matrix<Complex, 6, 3>;
using Mat36c = Eigen::Matrix<Complex, 3, 6>;

/// q(z) = 1 + (z - 1) C_p (zI - A_p)^-1 B_p: the predictor's transfer from dhat to Dhat.
Complex predictor_transfer(Complex z, const Eigen::MatrixXd &A, const Eigen::VectorXd &B, const Eigen::RowVectorXd &C) {
    const Eigen::Index terms = A.rows();
    const Eigen::MatrixXcd resolvent = z * Eigen::MatrixXcd::Identity(terms, terms) - A.cast<Complex>();
    return 1.0 + (z - 1.0) * (C.cast<Complex>() * resolvent.partialPivLu().solve(B.cast<Complex>().eval()))(0);
}


/// A signal as a linear function of the measured state x and the command v: a x + b v.
template <int Rows>
struct Linear {
    Eigen::Matrix<Complex, Rows, 6> a = Eigen::Matrix<Complex, Rows, 6>::Zero();
    Eigen::Matrix<Complex, Rows, 3> b = Eigen::Matrix<Complex, Rows, 3>::Zero();
};

}  // namespace

std::string InputLoopResponse::build(const Design &design, const TruePlant &plant) {
    const std::string why = check_loop_inputs(design, plant);
    if (!why.empty()) return why;
    design_ = design;
    plant_ = plant;
    A_i_B_.clear();
    horizon_sum_.setZero();
    walk_input_powers(design.A, design.B, design.delay_steps, [this](int, const MatXU &A_i_B) {
        A_i_B_.push_back(A_i_B);
        horizon_sum_ += A_i_B;
    });
    A_h_ = state_power(design.A, design.delay_steps);
    const int terms = design.predictor_order + 1;
    DisturbancePredictor<double, 3, kDesignMaxOrder> predictor;
    predictor.configure(design.sample_period_s, design.delay_steps, design.predictor_order, design.omega0_rad_s);
    predictor_A_ = Eigen::MatrixXd::Identity(terms, terms);
    predictor_B_.resize(terms);
    predictor_C_.resize(terms);
    for (int j = 0; j < terms; ++j) {
        if (j + 1 < terms) predictor_A_(j, j + 1) = design.sample_period_s;
        predictor_A_(j, 0) -= predictor.gains_times_T()(j);
        predictor_B_(j) = predictor.gains_times_T()(j);
        predictor_C_(j) = predictor.horizon_coefficients()(j);
    }
    return "";
}

double InputLoopResponse::nyquist_rad_s() const { return sim::kPi / design_.sample_period_s; }

Mat3c InputLoopResponse::disturbance_loop(double omega_rad_s) const {
    const Design &d = design_;
    if (!predicts_disturbance(d.mode)) return Mat3c::Zero();
    const double wT = omega_rad_s * d.sample_period_s;
    const Complex z = std::polar(1.0, wT), z_h = std::polar(1.0, -d.delay_steps * wT);
    const Mat3c LB = (d.L * d.B).cast<Complex>();
    const Mat3c observer = ((z - 1.0) * Mat3c::Identity() + LB).partialPivLu().solve(LB);
    return predictor_transfer(z, predictor_A_, predictor_B_, predictor_C_) * z_h * observer;
}

Mat3c InputLoopResponse::at(double omega_rad_s) const {
    const Design &d = design_;
    const Mode m = d.mode;
    const double wT = omega_rad_s * d.sample_period_s;
    const Complex z = std::polar(1.0, wT), z_h = std::polar(1.0, -d.delay_steps * wT);
    const Mat6c I6 = Mat6c::Identity();
    const Mat3c I3 = Mat3c::Identity();

    Linear<3> dhat;  // (3a)
    if (predicts_disturbance(m) || holds_estimate(m)) {
        const Mat3c LB = (d.L * d.B).cast<Complex>();
        const Eigen::PartialPivLU<Mat3c> observer((z - 1.0) * I3 + LB);
        dhat.a = observer.solve(Mat36c(d.L.cast<Complex>() * (z * I6 - d.A.cast<Complex>())));
        dhat.b = observer.solve(Mat3c(-LB * z_h));
    }
    Linear<3> Dhat = dhat;  // (3b); dob-hold: the estimate itself
    if (predicts_disturbance(m)) {
        const Complex q = predictor_transfer(z, predictor_A_, predictor_B_, predictor_C_);
        Dhat.a *= q;
        Dhat.b *= q;
    } else if (!holds_estimate(m)) {
        Dhat = Linear<3>{};
    }
    Linear<6> chi;
    chi.a = I6;
    if (predicts_state(m)) {  // (3c)
        Mat63c horizon = Mat63c::Zero();
        Complex delay = 1;
        for (const MatXU &A_i_B : A_i_B_) {
            delay *= std::conj(z);
            horizon += A_i_B.cast<Complex>() * delay;
        }
        Linear<6> xp;
        xp.a = A_h_.cast<Complex>();
        xp.b = horizon;
        if (predicts_disturbance(m)) {
            xp.a += horizon * Dhat.a;
            xp.b += horizon * Dhat.b;
        } else if (holds_estimate(m)) {
            xp.a += horizon_sum_.cast<Complex>() * dhat.a;
            xp.b += horizon_sum_.cast<Complex>() * dhat.b;
        }
        chi = xp;
        if (corrects_prediction(m)) {  // (3d)
            const Complex F = (1 - d.filter_pole) * z / (z - d.filter_pole);
            chi.a = (1.0 - F * z_h) * xp.a + F * I6;
            chi.b = (1.0 - F * z_h) * xp.b;
        }
    }
    const Mat36c v_x = -d.K.cast<Complex>() * chi.a - Dhat.a;  // (3e)
    const Mat3c v_v = -d.K.cast<Complex>() * chi.b - Dhat.b;
    const int n = static_cast<int>(std::floor(plant_.delay_steps));
    const double f = plant_.delay_steps - n;
    const Complex plant_delay = std::polar(1.0, -n * wT) * ((1 - f) + f * std::conj(z));
    const Mat63c P = (z * I6 - plant_.A.cast<Complex>())
                         .partialPivLu()
                         .solve(Mat63c((plant_.B * plant_.input_gain.asDiagonal()).cast<Complex>() * plant_delay));
    return -(I3 - v_v).partialPivLu().solve(Mat3c(v_x * P));
}

}  // namespace dpc::design
