// The gain design of the engine: the discrete Riccati solution against closed forms and a
// second, independent method; the observer gain's eigenvalue placement; the predictor's
// admissibility rules; and the nominal closed loop's spectrum (separation).
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "closed_loop.hpp"
#include "observer_design.hpp"
#include "riccati.hpp"
#include "spectral_radius.hpp"
#include "support/paper_fixture.hpp"

using namespace dpc;
using namespace dpc::test;
namespace dd = dpc::design;
using MatUX = D::MatUX;

namespace {

/// Stabilizing root of the scalar DARE b^2 P^2 + (r (1 - a^2) - q b^2) P - q r = 0.
double scalar_dare(double a, double b, double q, double r) {
    const double c = r * (1 - a * a) - q * b * b;
    return (-c + std::sqrt(c * c + 4 * b * b * q * r)) / (2 * b * b);
}

std::vector<double> sorted_real(const Eigen::MatrixXd &M) {
    const Eigen::VectorXcd ev = M.eigenvalues();
    std::vector<double> out;
    for (Eigen::Index i = 0; i < ev.size(); ++i) {
        CHECK(std::fabs(ev(i).imag()) <= 1e-12);
        out.push_back(ev(i).real());
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("doubling solves decoupled DAREs to their closed form, including an unstable and an integrating axis") {
    // States 0..2: x_i+ = a_i x_i + b_i u_i with weights q_i, r_i; states 3..5 uncontrolled
    // and stable (a = 0.5, q = 1: P = q / (1 - a^2) = 4/3).
    const double a[3] = {1.0, 1.2, 0.9}, b[3] = {0.1, 0.5, 2.0}, q[3] = {10, 1, 0.5}, r[3] = {1, 3, 0.2};
    MatXX A = MatXX::Zero(), Q = MatXX::Zero();
    MatXU B = MatXU::Zero();
    Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 3; ++i) {
        A(i, i) = a[i];
        B(i, i) = b[i];
        Q(i, i) = q[i];
        R(i, i) = r[i];
        A(i + 3, i + 3) = 0.5;
        Q(i + 3, i + 3) = 1;
    }
    const dd::RiccatiSolution s = dd::solve_dare_doubling(A, B, Q, R);
    REQUIRE(s.error == "");
    for (int i = 0; i < 3; ++i) {
        const double P = scalar_dare(a[i], b[i], q[i], r[i]);
        CHECK(s.P(i, i) == doctest::Approx(P).epsilon(1e-13));
        CHECK(s.K(i, i) == doctest::Approx(b[i] * P * a[i] / (r[i] + b[i] * b[i] * P)).epsilon(1e-13));
        CHECK(s.P(i + 3, i + 3) == doctest::Approx(4.0 / 3.0).epsilon(1e-13));
    }
    CHECK(s.residual <= 1e-14);
}

TEST_CASE("LQR of the paper's helicopter: DARE residual, agreement of doubling and Newton, A - B K Schur") {
    const ParamsD p = paper_params();
    for (const auto &weights : {std::pair<VecX, VecU>{VecX(100, 100, 100, 1, 1, 1), VecU(1, 1, 1)},
                                std::pair<VecX, VecU>{VecX(1, 1, 1, 0, 0, 0), VecU(10, 10, 0.01)}}) {
        const MatXX Q = weights.first.asDiagonal();
        const Eigen::Matrix3d R = weights.second.asDiagonal();
        const dd::RiccatiSolution sda = dd::solve_dare_doubling(p.A, p.B, Q, R);
        REQUIRE(sda.error == "");
        CHECK(sda.residual <= 1e-12);
        // Newton from Table II's K, an independent route to the same stabilizing solution.
        const dd::RiccatiSolution newton = dd::solve_dare_newton(p.A, p.B, Q, R, p.K);
        REQUIRE(newton.error == "");
        CHECK(newton.residual <= 1e-10);
        CHECK((sda.P - newton.P).norm() / sda.P.norm() <= 1e-9);
        CHECK((sda.K - newton.K).norm() / sda.K.norm() <= 1e-9);
        CHECK(dd::spectral_radius(MatXX(p.A - p.B * sda.K)) < 1);
        const dd::RiccatiSolution lqr = dd::design_lqr(p.A, p.B, Q, R);
        CHECK(lqr.error == "");
        CHECK(max_abs_diff(lqr.K, sda.K) == 0.0);
    }
}

TEST_CASE("LQR weights and start gains are checked, and the message names the culprit") {
    const ParamsD p = paper_params();
    const MatXX Q = MatXX::Identity();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    R(1, 1) = 0;
    CHECK(dd::solve_dare_doubling(p.A, p.B, Q, R).error.find("R must be positive definite") != std::string::npos);
    MatXX Qn = Q;
    Qn(0, 0) = -1;
    CHECK(dd::solve_dare_doubling(p.A, p.B, Qn, Eigen::Matrix3d::Identity()).error.find("Q must be positive") !=
          std::string::npos);
    CHECK(dd::solve_dare_newton(p.A, p.B, Q, Eigen::Matrix3d::Identity(), MatUX(-p.K)).error.find("K0") !=
          std::string::npos);
}

TEST_CASE("the observer gain places eig(I - L B) exactly, reads rates only, and decouples the axes") {
    for (Discretization method : {Discretization::Euler, Discretization::ZeroOrderHold}) {
        ParamsD p;
        REQUIRE(paper_controller_params(paper_heli_params<double>(), method, p) == Status::Ok);
        const VecU mu(0.5, 0.99, -0.3);
        MatUX L;
        REQUIRE(dd::observer_gain_from_eigenvalues(p.B, mu, L) == "");
        CHECK(L.leftCols<3>().cwiseAbs().maxCoeff() == 0.0);
        const Eigen::Matrix3d E = Eigen::Matrix3d::Identity() - L * p.B;
        CHECK((E - Eigen::Matrix3d(mu.asDiagonal())).cwiseAbs().maxCoeff() <= 1e-13);
        const std::vector<double> ev = sorted_real(E);
        CHECK(ev[0] == doctest::Approx(-0.3).epsilon(1e-12));
        CHECK(ev[1] == doctest::Approx(0.5).epsilon(1e-12));
        CHECK(ev[2] == doctest::Approx(0.99).epsilon(1e-12));
    }
    MatUX L;
    const std::string why = dd::observer_gain_from_eigenvalues(paper_params().B, VecU(0.5, 1.0, 0.2), L);
    CHECK(why.find("observer eigenvalue 2") != std::string::npos);
}

TEST_CASE("predictor rules: r <= h - 2 and 0 < omega0 T < 2, the message states the bound") {
    CHECK(dd::check_predictor(2, 0.35, 0.01, 30) == "");
    CHECK(dd::check_predictor(28, 0.35, 0.01, 30) == "");
    CHECK(dd::check_predictor(29, 0.35, 0.01, 30).find("r = 29 must satisfy 0 <= r <= h - 2 = 28") != std::string::npos);
    CHECK(dd::check_predictor(-1, 0.35, 0.01, 30) == "predictor order r = -1 must satisfy 0 <= r <= h - 2 = 28");
    CHECK(dd::check_predictor(2, 200, 0.01, 30).find("omega0 T = 2") != std::string::npos);
    CHECK(dd::check_predictor(2, 0, 0.01, 30) == "predictor omega0 T = 0 must satisfy 0 < omega0 T < 2");
    CHECK(dd::check_predictor(2, 199.99, 0.01, 30) == "");
}

TEST_CASE("the nominal closed loop has the separated spectrum: eig(A - B K), eig(I - L B), 1 - omega0 T") {
    // With the plant equal to the model, the loop's nonzero eigenvalues are those of the
    // state feedback, the observer and the predictor (the delay chains are nilpotent). A
    // fixture where each dominates in some mode: a slow observer (up to 0.999), the paper's
    // K (0.997417), a predictor pole of 0.99.
    ParamsD p = paper_params();
    REQUIRE(dd::observer_gain_from_eigenvalues(p.B, VecU(0.9, 0.95, 0.999), p.L) == "");
    p.omega0_rad_s = 1.0;  // 1 - omega0 T = 0.99
    for (Mode m : {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic}) {
        CAPTURE(mode_name(m));
        p.mode = m;
        const double expected = m == Mode::Proposed || m == Mode::DobHold ? 0.999 : 0.997417;
        CHECK(dd::closed_loop_spectral_radius(p, dd::nominal_plant(p)) == doctest::Approx(expected).epsilon(2e-6));
    }
    p.mode = Mode::Proposed;
    dd::ClosedLoop loop;
    REQUIRE(dd::build_closed_loop(p, dd::nominal_plant(p), loop) == "");
    const Eigen::VectorXcd ev = loop.M.eigenvalues();
    std::vector<std::complex<double>> expected;
    const Eigen::VectorXcd fb = MatXX(p.A - p.B * p.K).eigenvalues();
    for (Eigen::Index i = 0; i < 6; ++i) expected.push_back(fb(i));
    for (double mu : {0.9, 0.95, 0.999}) expected.push_back(mu);
    // Each expected eigenvalue is found in the loop's spectrum. The nilpotent delay chains
    // are perturbed by rounding into a cloud of radius about (eps ||M||)^(1/h) ~ 0.4, which
    // also blurs whatever lies inside it, and the triple predictor pole spreads by about
    // eps^(1/3): only the eigenvalues well outside the cloud, and not the triple one, are markers.
    for (const std::complex<double> &e : expected) {
        if (std::abs(e) < 0.85) continue;
        double nearest = 1;
        for (Eigen::Index i = 0; i < ev.size(); ++i) nearest = std::min(nearest, std::abs(ev(i) - e));
        CHECK(nearest <= 1e-7);
    }
}
