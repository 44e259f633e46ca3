// The constant-time horizon sum (constant_time_horizon.hpp) against an independent
// long-double direct sum of the same (Scalar) model, over 10^6 steps of random bounded
// inputs: exact to rounding in double, as accurate as the direct sum in float, bounded for
// an unstable A; the plain recursion it replaces drifts. Plus the block-boundary steps,
// the init rule on the rounding amplification, and a reset and a rejected step in mid-block.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "dpc/config_check.hpp"
#include "dpc/constant_time_horizon.hpp"
#include "dpc/direct_horizon.hpp"
#include "support/paper_fixture.hpp"

using namespace dpc;

namespace {

using LD = long double;
using MatXXd = Eigen::Matrix<double, 6, 6>;
using MatXUd = Eigen::Matrix<double, 6, 3>;

/// Uniform in [-1, 1] from splitmix64: the same sequence on every platform.
struct Inputs {
    std::uint64_t state;
    double next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
    }
};

/// Largest error of each method relative to max |S| over the run, and over its first and
/// last tenths (does it grow?).
struct Errors {
    double constant_time = 0, constant_time_early = 0, constant_time_late = 0;
    double direct = 0;
    double naive_early = 0, naive_late = 0;
    double max_S = 0;
    double amplification = 0;
};

/// S(k) = sum_{i<h} A^i B w(k-1-i) three ways in Scalar (constant-time, direct table, plain
/// recursion) and once in long double from the same Scalar A and B (the reference), over
/// `steps` steps. The reference and the direct sum are evaluated at every step below 4h and
/// every 97th after (97 is prime to h, so every block phase is visited).
template <typename Scalar, int Capacity>
Errors run_horizon(const MatXXd &A_d, const MatXUd &B_d, int h, long steps, std::uint64_t seed) {
    using MatXX = Eigen::Matrix<Scalar, 6, 6>;
    using MatXU = Eigen::Matrix<Scalar, 6, 3>;
    using VecX = Eigen::Matrix<Scalar, 6, 1>;
    using VecU = Eigen::Matrix<Scalar, 3, 1>;
    using CT = ConstantTimeHorizon<Scalar, 6, 3, Capacity>;
    using Direct = DirectHorizon<Scalar, 6, 3, Capacity>;
    const MatXX A = A_d.cast<Scalar>();
    const MatXU B = B_d.cast<Scalar>();

    auto ct = std::make_unique<CT>();
    auto direct = std::make_unique<Direct>();
    ct->configure(A, B, h);
    direct->configure(A, B, h);
    typename CT::State state = ct->initial_state(), next;
    auto history = std::make_unique<RingBuffer<VecU, Capacity>>();
    history->fill(VecU::Zero());

    std::vector<Eigen::Matrix<LD, 6, 3>> table(static_cast<size_t>(h));
    Eigen::Matrix<LD, 6, 3> A_i_B = B.template cast<LD>();
    for (int i = 0; i < h; ++i) {
        table[static_cast<size_t>(i)] = A_i_B;
        A_i_B = (A.template cast<LD>() * A_i_B).eval();
    }
    const MatXU A_h_B = ct->A_h_B();
    VecX naive = VecX::Zero();

    Errors e;
    e.amplification = static_cast<double>(horizon_amplification<Scalar, 6>(A, h));
    std::vector<double> err_ct, err_direct, err_naive;
    std::vector<long> at;
    Inputs in{seed};
    const VecX zero = VecX::Zero();
    for (long k = 0; k < steps; ++k) {
        if (k < 4 * h || k % 97 == 0 || k == steps - 1) {
            Eigen::Matrix<LD, 6, 1> ref = Eigen::Matrix<LD, 6, 1>::Zero();
            for (int i = 0; i < h; ++i) ref += table[static_cast<size_t>(i)] * history->newest(i).template cast<LD>();
            VecX s_ct, s_direct;
            ct->predict(zero, history->view(), state, s_ct);
            direct->predict(zero, history->view(), typename Direct::State{}, s_direct);
            auto err = [&](const VecX &s) {  // an overflowed sum counts as an infinite error
                const double d = static_cast<double>((s.template cast<LD>() - ref).cwiseAbs().maxCoeff());
                return d == d ? d : HUGE_VAL;
            };
            err_ct.push_back(err(s_ct));
            err_direct.push_back(err(s_direct));
            err_naive.push_back(err(naive));
            at.push_back(k);
            e.max_S = std::fmax(e.max_S, static_cast<double>(ref.cwiseAbs().maxCoeff()));
        }
        VecU w;
        for (int c = 0; c < 3; ++c) w(c) = static_cast<Scalar>(in.next());
        ct->advance(A, B, state, history->newest(h - 1), w, next);
        state = next;
        naive = (A * naive + B * w - A_h_B * history->newest(h - 1)).eval();
        history->push(w);
    }
    for (size_t j = 0; j < at.size(); ++j) {
        const double ct_j = err_ct[j] / e.max_S, naive_j = err_naive[j] / e.max_S;
        e.constant_time = std::fmax(e.constant_time, ct_j);
        e.direct = std::fmax(e.direct, err_direct[j] / e.max_S);
        if (at[j] < steps / 10) {
            e.constant_time_early = std::fmax(e.constant_time_early, ct_j);
            e.naive_early = std::fmax(e.naive_early, naive_j);
        }
        if (at[j] >= steps - steps / 10) {
            e.constant_time_late = std::fmax(e.constant_time_late, ct_j);
            e.naive_late = std::fmax(e.naive_late, naive_j);
        }
    }
    MESSAGE("h = " << h << std::string(sizeof(Scalar) == 4 ? " float" : " double") << ": max error / max|S|: constant-time "
                   << e.constant_time << " (first tenth " << e.constant_time_early << ", last " << e.constant_time_late
                   << "), direct " << e.direct << ", plain recursion first tenth " << e.naive_early << ", last "
                   << e.naive_late << "; amplification " << e.amplification);
    return e;
}

constexpr long kSteps = 1000000;

const test::ParamsD &paper() {
    static const test::ParamsD p = test::paper_params();
    return p;
}

/// The paper's A with its fastest-decaying eigenvalue (0.94868, simple) moved to 1.02 by a
/// rank-one change along its right and left eigenvectors: the other eigenvalues and their
/// eigenvectors stay, and the spectral radius becomes 1.02.
MatXXd unstable_A() {
    const MatXXd A = paper().A;
    Eigen::EigenSolver<MatXXd> right(A), left(MatXXd(A.transpose()));
    auto nearest = [](const Eigen::EigenSolver<MatXXd> &s, double lambda) {
        int best = 0;
        for (int i = 1; i < 6; ++i)
            if (std::abs(s.eigenvalues()(i) - lambda) < std::abs(s.eigenvalues()(best) - lambda)) best = i;
        return best;
    };
    const int r = nearest(right, 0.94868), l = nearest(left, 0.94868);
    const double lambda = right.eigenvalues()(r).real();
    const Eigen::Matrix<double, 6, 1> v = right.eigenvectors().col(r).real();
    Eigen::Matrix<double, 6, 1> w = left.eigenvectors().col(l).real();
    w /= w.dot(v);
    return A + (1.02 - lambda) * v * w.transpose();
}

}  // namespace

TEST_CASE("the unstable test model has spectral radius 1.02") {
    const Eigen::EigenSolver<MatXXd> s(unstable_A());
    CHECK(s.eigenvalues().cwiseAbs().maxCoeff() == doctest::Approx(1.02).epsilon(1e-9));
}

TEST_CASE("double, paper model: the constant-time sum matches the direct sum to 1e-13 of max |S|") {
    const Errors e30 = run_horizon<double, 30>(paper().A, paper().B, 30, kSteps, 1);
    CHECK(e30.constant_time <= 1e-13);
    const Errors e300 = run_horizon<double, 300>(paper().A, paper().B, 300, kSteps, 2);
    CHECK(e300.constant_time <= 1e-13);
}

TEST_CASE("float, paper model: within 2x of the direct float sum, not growing; the plain recursion drifts") {
    for (const int h : {30, 300}) {
        const Errors e = h == 30 ? run_horizon<float, 30>(paper().A, paper().B, h, kSteps, 3)
                                 : run_horizon<float, 300>(paper().A, paper().B, h, kSteps, 4);
        CAPTURE(h);
        CHECK(e.constant_time <= 2 * e.direct);
        CHECK(e.constant_time_late <= 2 * e.constant_time_early);
        // The plain recursion S <- A S + B w - A^h B w(k-h): its error integrates (A has
        // eigenvalue 1 with a Jordan block: psi integrates r) and ends far above both.
        CHECK(e.naive_late >= 10 * e.naive_early);
        CHECK(e.naive_late >= 10 * e.constant_time);
    }
}

TEST_CASE("double, paper model: the plain recursion's error grows, the constant-time one's does not") {
    const Errors e = run_horizon<double, 30>(paper().A, paper().B, 30, kSteps, 5);
    CHECK(e.naive_late >= 10 * e.naive_early);
    CHECK(e.constant_time_late <= 2 * e.constant_time_early);
}

// The constant-time error has two sources of about the direct sum's size, P's Horner
// rounding and R's own h steps of rounding, each propagated by at most max_{p<=h} ||A^p||;
// hence the factor 2 x 2 x amplification over the direct sum's error.
TEST_CASE("unstable A (spectral radius 1.02): the error stays bounded, amplified at most by max ||A^p||") {
    const MatXXd A = unstable_A();
    for (const int h : {30, 300}) {
        CAPTURE(h);
        const Errors ed = h == 30 ? run_horizon<double, 30>(A, paper().B, h, kSteps, 6)
                                  : run_horizon<double, 300>(A, paper().B, h, kSteps, 7);
        const Errors ef = h == 30 ? run_horizon<float, 30>(A, paper().B, h, kSteps, 8)
                                  : run_horizon<float, 300>(A, paper().B, h, kSteps, 9);
        for (const Errors &e : {ed, ef}) {
            CHECK(e.constant_time_late <= 2 * e.constant_time_early);
            CHECK(e.constant_time <= 4 * e.amplification * e.direct);
        }
        CHECK(ed.constant_time <= 1e-13 * ed.amplification);
        // The plain recursion is unusable here: its error grows as 1.02^k.
        CHECK(ed.naive_late > 1e3);
        CHECK(ef.naive_late > 1e3);
    }
}

TEST_CASE("block boundaries and ring wrap: every step k < 4h against the long-double sum") {
    // run_horizon checks every k < 4h, which holds k = h-1, h, h+1 and 2h and, with
    // capacity h, a ring that wraps at every h-th push; capacity h + 7 splits the window
    // into two runs at other phases. Short runs: the maxima below are those early steps.
    for (const int h : {1, 2, 5, 30}) {
        CAPTURE(h);
        CHECK(run_horizon<double, 30>(paper().A, paper().B, h, 4 * h, 10).constant_time <= 1e-13);
        CHECK(run_horizon<double, 37>(paper().A, paper().B, h, 4 * h, 11).constant_time <= 1e-13);
    }
    CHECK(run_horizon<double, 37>(paper().A, paper().B, 37, 4 * 37, 12).constant_time <= 1e-13);
}

namespace {

/// A model whose amplification is exactly a^h: A = diag(a, 1/2, ...), B = [I; 0], with K and
/// L that make A - B K and I - L B Schur.
template <typename Scalar>
ControllerParams<Scalar, 6, 3> scalar_growth_model(Scalar a, int h) {
    ControllerParams<Scalar, 6, 3> p;
    p.sample_period_s = Scalar(0.01);
    p.delay_steps = h;
    p.mode = Mode::Proposed;
    p.predictor_order = 2;
    p.omega0_rad_s = Scalar(0.35);
    p.filter_pole = Scalar(0);
    p.max_dropouts = 0;
    p.A.setZero();
    p.A.diagonal() << a, Scalar(0.5), Scalar(0.5), Scalar(0.5), Scalar(0.5), Scalar(0.5);
    p.B.setZero();
    p.B.template topRows<3>().setIdentity();
    p.K.setZero();
    p.K.diagonal() << a, Scalar(0.5), Scalar(0.5);
    p.L.setZero();
    p.L.diagonal().setConstant(Scalar(0.5));
    p.trim_input.setZero();
    p.u_min = no_input_limit<Scalar, 3>(false);
    p.u_max = no_input_limit<Scalar, 3>(true);
    return p;
}

}  // namespace

TEST_CASE("init rule: max_{p<=h} ||A^p|| <= 1000 accepted, above refused, for the constant-time build") {
    // 1.02^348 = 982, 1.02^349 = 1001.6.
    CHECK(horizon_amplification<double, 6>(scalar_growth_model<double>(1.02, 348).A, 348) ==
          doctest::Approx(std::pow(1.02, 348)).epsilon(1e-12));
    const Status accepted = check_params<400, 4>(scalar_growth_model<double>(1.02, 348));
    const Status refused = check_params<400, 4>(scalar_growth_model<double>(1.02, 349));
    CHECK(accepted == Status::Ok);
    CHECK(refused == (kConstantTimeHorizon ? Status::HorizonAmplification : Status::Ok));
    ControllerParams<double, 6, 3> none = scalar_growth_model<double>(1.02, 349);
    none.mode = Mode::None;  // predicts nothing, so nothing to amplify
    CHECK(check_params<400, 4>(none) == Status::Ok);
    // The paper model at h = 300 is far inside: its Jordan block grows linearly.
    CHECK(horizon_amplification<double, 6>(paper().A, 300) < 10);
}

TEST_CASE("init rule through the C API: DPC_ERR_HORIZON_AMPLIFICATION names the direct build") {
    if (DPC_MAX_DELAY < 61) return;
    // 1.12^60 = 897, 1.12^61 = 1004.7.
    auto init = [](int h) {
        const ControllerParams<float, 6, 3> p = scalar_growth_model<float>(1.12f, h);
        dpc_config_t c;
        dpc_config_paper(&c);
        c.delay_steps = static_cast<uint16_t>(h);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) c.A[i * 6 + j] = p.A(i, j);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 3; ++j) c.B[i * 3 + j] = p.B(i, j);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 6; ++j) {
                c.K[i * 6 + j] = p.K(i, j);
                c.L[i * 6 + j] = p.L(i, j);
            }
        for (float &m : c.Md) m = 0;
        static dpc_t ctl;
        std::memset(&ctl, 0, sizeof ctl);
        return dpc_init(&ctl, &c);
    };
    CHECK(init(60) == DPC_OK);
    CHECK(init(61) == (kConstantTimeHorizon ? DPC_ERR_HORIZON_AMPLIFICATION : DPC_OK));
    const std::string sentence = dpc_status_str(DPC_ERR_HORIZON_AMPLIFICATION);
    CHECK(sentence.find("-DDPC_HORIZON=direct") != std::string::npos);
    CHECK(sentence.find("||A^p||") != std::string::npos);
}

namespace {

using Ctl = test::ControllerD<>;

/// u of `steps` steps from `ctl` on a deterministic open-loop state and reference, from
/// step `from` of that sequence.
std::vector<test::VecU> drive(Ctl &ctl, long from, long steps) {
    std::vector<test::VecU> out;
    for (long k = from; k < from + steps; ++k) {
        test::VecX x, x_ref;
        for (int i = 0; i < 6; ++i) {
            x(i) = 0.1 * test::wobble(k, i);
            x_ref(i) = 0.05 * test::wobble(k + 1000, i);
        }
        test::VecU u;
        REQUIRE(ctl.step(x, x_ref, nullptr, u) == Status::Ok);
        out.push_back(u);
    }
    return out;
}

bool same_bits(const std::vector<test::VecU> &a, const std::vector<test::VecU> &b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(test::VecU)) == 0;
}

}  // namespace

TEST_CASE("a step rejected in mid-block changes nothing") {
    const int h = paper().delay_steps;
    for (const long at : {long(h) + h / 2, 2L * h - 1, 2L * h}) {
        CAPTURE(at);
        auto ctl = std::make_unique<Ctl>();
        REQUIRE(ctl->init(paper()) == Status::Ok);
        drive(*ctl, 0, at);
        auto untouched = std::make_unique<Ctl>(*ctl);
        test::VecX nan_x = test::VecX::Constant(0.1), huge = test::VecX::Constant(1e308);
        nan_x(3) = NAN;
        test::VecU u;
        CHECK(ctl->step(nan_x, test::VecX::Zero(), nullptr, u) == Status::NonFiniteState);
        CHECK(ctl->step(huge, test::VecX::Zero(), nullptr, u) == Status::StepOverflow);  // writes scratch only
        CHECK(same_bits(drive(*ctl, at, 3 * h), drive(*untouched, at, 3 * h)));
    }
}

TEST_CASE("a reset in mid-block gives a fresh controller's steps") {
    const int h = paper().delay_steps;
    auto ctl = std::make_unique<Ctl>(), fresh = std::make_unique<Ctl>();
    REQUIRE(ctl->init(paper()) == Status::Ok);
    REQUIRE(fresh->init(paper()) == Status::Ok);
    drive(*ctl, 0, h + 7);
    ctl->reset();
    CHECK(same_bits(drive(*ctl, 0, 4 * h), drive(*fresh, 0, 4 * h)));
}
