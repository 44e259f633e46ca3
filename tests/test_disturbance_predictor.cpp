// The disturbance predictor: equal to MODEL.md's matrix form (A_p, B_p, C_p), exact on
// polynomials of degree <= r once converged, and padded orders change nothing.
#include <doctest/doctest.h>

#include <vector>

#include "dpc/disturbance_predictor.hpp"

using dpc::binomial;
using dpc::DisturbancePredictor;

namespace {

/// MODEL.md section 3b written out as matrices, independently of the class: one axis.
struct MatrixFormPredictor {
    int r, h;
    double T;
    std::vector<std::vector<double>> Ap;
    std::vector<double> Bp, Cp, xihat;

    MatrixFormPredictor(int order, int delay, double sample_period, double omega0)
        : r(order), h(delay), T(sample_period) {
        const int n = r + 1;
        Ap.assign(static_cast<size_t>(n), std::vector<double>(static_cast<size_t>(n), 0.0));
        Bp.assign(static_cast<size_t>(n), 0.0);
        Cp.assign(static_cast<size_t>(n), 0.0);
        xihat.assign(static_cast<size_t>(n), 0.0);
        for (int j = 0; j < n; ++j) {
            double a = 1;  // a_j = (r+1)! / ((j+1)! (r-j)!) omega0^(j+1)
            for (int i = 0; i <= j; ++i) a *= omega0;
            a *= std::tgamma(r + 2) / (std::tgamma(j + 2) * std::tgamma(r - j + 1));
            Ap[static_cast<size_t>(j)][static_cast<size_t>(j)] = 1;
            if (j + 1 < n) Ap[static_cast<size_t>(j)][static_cast<size_t>(j + 1)] = T;
            Ap[static_cast<size_t>(j)][0] -= T * a;
            Bp[static_cast<size_t>(j)] = T * a;
            Cp[static_cast<size_t>(j)] = std::pow(T, j) * std::tgamma(h + 1) / (std::tgamma(j + 2) * std::tgamma(h - j));
        }
    }

    /// Dhat(k) = xi(k) + C_p (xihat(k+1) - xihat(k)), advancing xihat.
    double step(double xi) {
        const size_t n = xihat.size();
        std::vector<double> next(n, 0.0);
        for (size_t i = 0; i < n; ++i) {
            for (size_t j = 0; j < n; ++j) next[i] += Ap[i][j] * xihat[j];
            next[i] += Bp[i] * xi;
        }
        double prediction = xi;
        for (size_t j = 0; j < n; ++j) prediction += Cp[j] * (next[j] - xihat[j]);
        xihat = next;
        return prediction;
    }
};

using Pred = DisturbancePredictor<double, 3, 4>;
using Vec3 = Pred::VecU;

double poly(const std::vector<double> &c, double t) {
    double v = 0;
    for (size_t i = c.size(); i-- > 0;) v = v * t + c[i];
    return v;
}

}  // namespace

TEST_CASE("binomial coefficients are exact") {
    CHECK(binomial<double>(30, 1) == 30);
    CHECK(binomial<double>(30, 2) == 435);
    CHECK(binomial<double>(30, 3) == 4060);
    CHECK(binomial<double>(250, 5) == 7817031300.0);
    CHECK(binomial<double>(7, 0) == 1);
}

TEST_CASE("the predictor equals MODEL.md's matrix form for every order up to the maximum") {
    for (int r = 0; r <= 4; ++r) {
        CAPTURE(r);
        const int h = 30;
        Pred pred;
        pred.configure(0.01, h, r, 0.35);
        Pred::State state = Pred::initial_state();
        MatrixFormPredictor axis[3] = {{r, h, 0.01, 0.35}, {r, h, 0.01, 0.35}, {r, h, 0.01, 0.35}};
        double worst = 0;
        for (long k = 0; k < 3000; ++k) {
            const Vec3 xi(0.01 * std::sin(0.003 * k), 0.02 * std::cos(0.01 * k) + 0.001 * k, (k % 97) * 1e-3);
            Vec3 prediction;
            Pred::State next = Pred::State::Zero();  // update leaves the terms above the order as they are
            pred.update(state, xi, prediction, next);
            state = next;
            for (int i = 0; i < 3; ++i) worst = std::max(worst, std::fabs(prediction(i) - axis[i].step(xi(i))));
        }
        CHECK(worst <= 1e-12);
        for (int j = r + 1; j <= 4; ++j) CHECK(state.col(j).isZero(0));  // padding stays exactly zero
    }
}

TEST_CASE("order-r prediction is exact h steps ahead for polynomials up to degree r + 1, not r + 2") {
    // Eq. (20) keeps the Taylor terms j = 0 .. r+1, so a degree-(r+1) disturbance is
    // predicted without error once the predictor has converged; degree r+2 is not.
    const double T = 0.01;
    const int h = 30;
    const std::vector<double> coeffs = {0.3, 0.2, -0.05, 0.004, -0.0002, 1e-5, -2e-7};  // xi(t) = sum c_i t^i
    for (int r = 0; r <= 4; ++r) {
        CAPTURE(r);
        const std::vector<double> exact_degree(coeffs.begin(), coeffs.begin() + r + 2);
        const std::vector<double> beyond_degree(coeffs.begin(), coeffs.begin() + r + 3);
        Pred pred;
        pred.configure(T, h, r, 5.0);  // eig(A_p) = 0.95: converged well within the run
        Pred::State exact_state = Pred::initial_state(), beyond_state = Pred::initial_state();
        double worst_exact = 0, worst_exact_abs = 0, worst_beyond = 0;
        for (long k = 0; k < 3000; ++k) {
            Vec3 p_exact, p_beyond;
            Pred::State next = Pred::State::Zero();  // update leaves the terms above the order as they are
            pred.update(exact_state, Vec3::Constant(poly(exact_degree, T * k)), p_exact, next);
            exact_state = next;
            pred.update(beyond_state, Vec3::Constant(poly(beyond_degree, T * k)), p_beyond, next);
            beyond_state = next;
            if (k >= 2000) {
                const double scale = 1 + std::fabs(poly(exact_degree, T * (k + h)));
                const double exact_error = std::fabs(p_exact(0) - poly(exact_degree, T * (k + h)));
                worst_exact = std::max(worst_exact, exact_error / scale);
                worst_exact_abs = std::max(worst_exact_abs, exact_error);
                worst_beyond = std::max(worst_beyond, std::fabs(p_beyond(0) - poly(beyond_degree, T * (k + h))));
            }
        }
        CHECK(worst_exact <= 1e-11);
        // Degree r+2 leaves a true truncation error, far above the rounding seen for r+1.
        CHECK(worst_beyond > 1e3 * std::max(worst_exact_abs, 1e-13));
    }
}

TEST_CASE("a padded predictor (MaxOrder 4 at r = 2) equals an unpadded one (MaxOrder 2) bit for bit") {
    DisturbancePredictor<double, 3, 4> padded;
    DisturbancePredictor<double, 3, 2> exact;
    padded.configure(0.01, 30, 2, 0.35);
    exact.configure(0.01, 30, 2, 0.35);
    auto s4 = DisturbancePredictor<double, 3, 4>::initial_state();
    auto s2 = DisturbancePredictor<double, 3, 2>::initial_state();
    for (long k = 0; k < 2000; ++k) {
        const Vec3 xi(std::sin(0.01 * k), std::cos(0.02 * k), 0.001 * k);
        Vec3 p4, p2;
        DisturbancePredictor<double, 3, 4>::State n4 = DisturbancePredictor<double, 3, 4>::State::Zero();
        DisturbancePredictor<double, 3, 2>::State n2 = DisturbancePredictor<double, 3, 2>::State::Zero();
        padded.update(s4, xi, p4, n4);
        exact.update(s2, xi, p2, n2);
        s4 = n4;
        s2 = n2;
        REQUIRE(p4 == p2);
    }
}

TEST_CASE("a constant input is predicted as itself (every order)") {
    for (int r = 0; r <= 4; ++r) {
        Pred pred;
        pred.configure(0.01, 30, r, 0.35);
        Pred::State s = Pred::initial_state();
        Vec3 prediction;
        for (long k = 0; k < 20000; ++k) {
            Pred::State next = Pred::State::Zero();  // update leaves the terms above the order as they are
            pred.update(s, Vec3(0.01, -0.02, 0.5), prediction, next);
            s = next;
        }
        CHECK((prediction - Vec3(0.01, -0.02, 0.5)).cwiseAbs().maxCoeff() <= 1e-12);
    }
}
