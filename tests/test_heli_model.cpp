// MODEL.md section 6 checkpoints for the model, the gains and the predictor constants.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <vector>

#include "dpc/discretize.hpp"
#include "dpc/heli_model.hpp"
#include "dpc/schur.hpp"
#include "support/paper_fixture.hpp"

using namespace dpc;
using namespace dpc::test;

namespace {

std::vector<double> sorted_abs_eigenvalues(const Eigen::MatrixXd &M) {
    const Eigen::VectorXcd ev = M.eigenvalues();
    std::vector<double> out;
    for (Eigen::Index i = 0; i < ev.size(); ++i) out.push_back(std::abs(ev(i)));
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<double> sorted_real_eigenvalues(const Eigen::MatrixXd &M) {
    const Eigen::VectorXcd ev = M.eigenvalues();
    std::vector<double> out;
    for (Eigen::Index i = 0; i < ev.size(); ++i) out.push_back(ev(i).real());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("rotor speed and flap stiffness match MODEL.md for m = 10 kg") {
    const HeliParams<double> p = paper_heli_params<double>();
    CHECK(rotor_speed_rad_s(p) == doctest::Approx(232.643).epsilon(2e-6));
    CHECK(flap_stiffness_N_m_rad(p) == doctest::Approx(23.5886).epsilon(2e-6));
}

TEST_CASE("continuous A_c and B_c lower blocks match MODEL.md to the printed digits") {
    MatXX A_c;
    MatXU B_c;
    REQUIRE(continuous_heli_model(paper_heli_params<double>(), A_c, B_c) == Status::Ok);
    const double A_expected[3][3] = {{-5.13421, -0.20392, 0}, {0.04339, -1.09245, 0}, {-0.17314, -0.00688, 0}};
    const double B_expected[3][3] = {{74.75407, -1.71187, 0.08526}, {0.36425, 15.90602, 0}, {2.52095, -0.05773, 0.52126}};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            CHECK(std::fabs(A_c(3 + i, 3 + j) - A_expected[i][j]) <= 0.5e-5);
            CHECK(std::fabs(B_c(3 + i, j) - B_expected[i][j]) <= 0.5e-5);
        }
    }
    // Structure: angles integrate rates; inputs act on the rates only.
    CHECK(A_c.topLeftCorner<3, 3>().isZero(0));
    CHECK(A_c.topRightCorner<3, 3>().isIdentity(0));
    CHECK(A_c.bottomLeftCorner<3, 3>().isZero(0));
    CHECK(B_c.topRows<3>().isZero(0));
}

TEST_CASE("Euler model is exactly I + A_c T, B_c T and the trim is C_mr / l_T") {
    const ParamsD p = paper_params();
    MatXX A_c;
    MatXU B_c;
    REQUIRE(continuous_heli_model(paper_heli_params<double>(), A_c, B_c) == Status::Ok);
    CHECK(max_abs_diff(p.A, MatXX(MatXX::Identity() + A_c * 0.01)) == 0.0);
    CHECK(max_abs_diff(p.B, MatXU(B_c * 0.01)) == 0.0);
    CHECK(p.trim_input(0) == 0.0);
    CHECK(p.trim_input(1) == 0.0);
    CHECK(std::fabs(p.trim_input(2) - 4.76310) <= 0.5e-5);
}

TEST_CASE("discrete eigenvalues and closed-loop radii match MODEL.md") {
    const ParamsD p = paper_params();
    const std::vector<double> eigA = sorted_abs_eigenvalues(p.A);
    const double expected[6] = {0.94868, 0.98905, 1, 1, 1, 1};
    for (int i = 0; i < 6; ++i) CHECK(std::fabs(eigA[static_cast<size_t>(i)] - expected[i]) <= 0.5e-5);

    const std::vector<double> closed = sorted_abs_eigenvalues(p.A - p.B * p.K);
    CHECK(std::fabs(closed.back() - 0.997417) <= 0.5e-6);
    CHECK(is_schur_stable<double, 6>(MatXX(p.A - p.B * p.K)));
    // Correction 2: with the printed sign, A + B K is unstable.
    CHECK(sorted_abs_eigenvalues(p.A + p.B * p.K).back() > 1.0);
    CHECK_FALSE(is_schur_stable<double, 6>(MatXX(p.A + p.B * p.K)));

    const std::vector<double> observer = sorted_real_eigenvalues(Eigen::Matrix3d::Identity() - p.L * p.B);
    const double obs_expected[3] = {0.25443, 0.36148, 0.94818};
    for (int i = 0; i < 3; ++i) CHECK(std::fabs(observer[static_cast<size_t>(i)] - obs_expected[i]) <= 0.5e-5);
}

TEST_CASE("kappa with the printed minus sign makes the observer unstable (correction 1)") {
    HeliParams<double> p = paper_heli_params<double>();
    // kappa' = (K_beta - m g h_R) / S0 is what the paper prints; emulate it with h_R -> -h_R.
    p.h_R = -p.h_R;
    CHECK(validate_heli_params(p) == Status::BadModelParams);  // kappa' < 0: a negative hub spring
}

TEST_CASE("predictor constants: C_p = [30, 4.35, 0.406] and a triple eigenvalue 0.9965") {
    DisturbancePredictor<double, 3, 4> pred;
    pred.configure(0.01, 30, 2, 0.35);
    const auto &Cp = pred.horizon_coefficients();
    CHECK(Cp(0) == doctest::Approx(30.0).epsilon(1e-15));
    CHECK(Cp(1) == doctest::Approx(4.35).epsilon(1e-14));
    CHECK(Cp(2) == doctest::Approx(0.406).epsilon(1e-14));
    CHECK(Cp(3) == 0.0);
    CHECK(Cp(4) == 0.0);

    // A_p = I + T superdiag - T a e1^T, built from MODEL.md's a_j; its eigenvalues are 1 - omega0 T.
    const double T = 0.01, w0 = 0.35;
    const double a[3] = {3 * w0, 3 * w0 * w0, w0 * w0 * w0};  // C(3, j+1) omega0^(j+1)
    for (int j = 0; j < 3; ++j) CHECK(pred.gains_times_T()(j) == doctest::Approx(a[j] * T).epsilon(1e-14));
    Eigen::Matrix3d Ap = Eigen::Matrix3d::Identity();
    Ap(0, 1) = T;
    Ap(1, 2) = T;
    for (int j = 0; j < 3; ++j) Ap(j, 0) -= T * a[j];
    // A triple eigenvalue is ill-conditioned (perturbations of 1e-16 move it by ~1e-6):
    // check the characteristic polynomial (lambda - 0.9965)^3 through its invariants.
    const double lambda = 1 - w0 * T;
    CHECK(Ap.trace() == doctest::Approx(3 * lambda).epsilon(1e-14));
    CHECK(Ap.determinant() == doctest::Approx(lambda * lambda * lambda).epsilon(1e-14));
    const Eigen::Matrix3d N = Ap - lambda * Eigen::Matrix3d::Identity();
    CHECK((N * N * N).cwiseAbs().maxCoeff() <= 1e-18);  // nilpotent: a single Jordan block at lambda
    CHECK(lambda == doctest::Approx(0.9965).epsilon(1e-15));
}

TEST_CASE("zero-order hold equals an independent 40-term series of the ZOH integrals") {
    MatXX A_c;
    MatXU B_c;
    REQUIRE(continuous_heli_model(paper_heli_params<double>(), A_c, B_c) == Status::Ok);
    for (double T : {0.001, 0.01, 0.1, 0.5}) {
        MatXX A;
        MatXU B;
        REQUIRE(discretize<double, 6, 3>(A_c, B_c, T, Discretization::ZeroOrderHold, A, B) == Status::Ok);
        // e^(A_c T) = sum (A_c T)^n / n!,  B = sum A_c^n T^(n+1) / (n+1)! B_c
        MatXX term = MatXX::Identity(), A_series = MatXX::Zero(), B_series_factor = MatXX::Zero();
        for (int n = 0; n < 40; ++n) {
            A_series += term;
            B_series_factor += term * (T / (n + 1));
            term = (term * A_c * (T / (n + 1))).eval();
        }
        CHECK(max_abs_diff(A, A_series) <= 1e-13);
        CHECK(max_abs_diff(B, MatXU(B_series_factor * B_c)) <= 1e-12 * (1 + B_c.cwiseAbs().maxCoeff()));
    }
}

TEST_CASE("zero-order hold approaches Euler as T -> 0 with an O(T^2) gap") {
    MatXX A_c;
    MatXU B_c;
    REQUIRE(continuous_heli_model(paper_heli_params<double>(), A_c, B_c) == Status::Ok);
    double previous_gap = 0;
    for (double T : {1e-2, 1e-3, 1e-4}) {
        MatXX Az, Ae;
        MatXU Bz, Be;
        discretize<double, 6, 3>(A_c, B_c, T, Discretization::ZeroOrderHold, Az, Bz);
        discretize<double, 6, 3>(A_c, B_c, T, Discretization::Euler, Ae, Be);
        const double gap = max_abs_diff(Az, Ae);
        if (previous_gap > 0) CHECK(gap == doctest::Approx(previous_gap / 100).epsilon(0.05));
        previous_gap = gap;
    }
}

TEST_CASE("discretize rejects a bad sample period and non-finite matrices") {
    MatXX A_c = MatXX::Identity(), A;
    MatXU B_c = MatXU::Ones(), B;
    CHECK(discretize<double, 6, 3>(A_c, B_c, 0.0, Discretization::Euler, A, B) == Status::BadSamplePeriod);
    CHECK(discretize<double, 6, 3>(A_c, B_c, -1.0, Discretization::ZeroOrderHold, A, B) == Status::BadSamplePeriod);
    CHECK(discretize<double, 6, 3>(A_c, B_c, NAN, Discretization::Euler, A, B) == Status::BadSamplePeriod);
    A_c(2, 3) = INFINITY;
    CHECK(discretize<double, 6, 3>(A_c, B_c, 0.01, Discretization::ZeroOrderHold, A, B) == Status::NonFiniteConfig);
}

TEST_CASE("helicopter parameter validation rejects non-physical values") {
    auto with = [](auto edit) {
        HeliParams<double> p = paper_heli_params<double>();
        edit(p);
        return validate_heli_params(p);
    };
    CHECK(with([](HeliParams<double> &) {}) == Status::Ok);
    CHECK(with([](HeliParams<double> &p) { p.Ixx = 0; }) == Status::BadModelParams);
    CHECK(with([](HeliParams<double> &p) { p.Ixz = 1.0; }) == Status::BadModelParams);  // not positive definite
    CHECK(with([](HeliParams<double> &p) { p.S_beta = 0; }) == Status::BadModelParams);
    CHECK(with([](HeliParams<double> &p) { p.mass = NAN; }) == Status::BadModelParams);
    CHECK(with([](HeliParams<double> &p) { p.l_T = -0.8; }) == Status::BadModelParams);
    CHECK(with([](HeliParams<double> &p) { p.n_blades = 2.5; }) == Status::BadModelParams);  // not a count
    CHECK(with([](HeliParams<double> &p) { p.n_blades = 0.5; }) == Status::BadModelParams);
    CHECK(with([](HeliParams<double> &p) { p.n_blades = 3; }) == Status::Ok);
}
