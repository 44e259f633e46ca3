// The controller against a second implementation of MODEL.md sections 3-4 written here
// from the equations, literally: full histories instead of rings, A_p and B_p as matrices,
// A^i by repeated multiplication, a_j and C_p from factorials. Closed loop on the discrete
// plant, every mode, delays 1..64, every valid predictor order, Euler and ZOH models,
// feedforward, saturation, a reset in mid-run and the robustness filter on the correction
// (our extension: e_f(k) = p e_f(k-1) + (1 - p) e(k), e_f = 0 before k = h). u, dhat, Dhat,
// chi and xp must agree at every sample.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/plant/discrete_plant.hpp"
#include "dpc/feedforward.hpp"
#include "support/paper_fixture.hpp"

using namespace dpc;
using namespace dpc::test;

namespace {

struct Outputs {
    VecU u, dhat, Dhat;
    VecX chi, xp;
};

/// MODEL.md section 3 (and 4 for the baselines), one sample at a time.
class LiteralController {
public:
    explicit LiteralController(const ParamsD &p) : p_(p) {
        const int r = p.predictor_order, h = p.delay_steps;
        const double T = p.sample_period_s, w0 = p.omega0_rad_s;
        const int n = r + 1;
        Ap_ = Eigen::MatrixXd::Identity(n, n);
        Bp_ = Eigen::VectorXd::Zero(n);
        Cp_ = Eigen::RowVectorXd::Zero(n);
        for (int j = 0; j < n; ++j) {
            const double a = std::tgamma(r + 2) / (std::tgamma(j + 2) * std::tgamma(r - j + 1)) * std::pow(w0, j + 1);
            if (j + 1 < n) Ap_(j, j + 1) = T;
            Ap_(j, 0) -= a * T;
            Bp_(j) = a * T;
            Cp_(j) = std::pow(T, j) * std::tgamma(h + 1) / (std::tgamma(j + 2) * std::tgamma(h - j));
        }
        reset();
    }

    void reset() {
        u_.clear();
        Dhat_.clear();
        xp_.clear();
        xihat_.assign(3, Eigen::VectorXd::Zero(p_.predictor_order + 1));
        e_f_.setZero();
    }

    Outputs step(const VecX &x, const VecX &x_ref, const VecU *u_ff) {
        const long k = static_cast<long>(u_.size());
        const int h = p_.delay_steps;
        Outputs o;
        // 3a: the observer; z(0) = L x(0); u(j) = -M_d before the first sample.
        if (k == 0) z_ = p_.L * x;
        o.dhat = p_.L * x - z_;
        const VecU u_delayed = k >= h ? u_[static_cast<size_t>(k - h)] : VecU(-p_.trim_input);
        z_ = z_ + p_.L * ((p_.A - MatXX::Identity()) * x + p_.B * (u_delayed + p_.trim_input) + p_.B * o.dhat);
        // 3b: xihat(k+1) = A_p xihat(k) + B_p xi(k); Dhat(k) = dhat(k) + C_p (xihat(k+1) - xihat(k)).
        VecU predicted;
        for (int i = 0; i < 3; ++i) {
            const Eigen::VectorXd next = Ap_ * xihat_[static_cast<size_t>(i)] + Bp_ * o.dhat(i);
            predicted(i) = o.dhat(i) + (Cp_ * (next - xihat_[static_cast<size_t>(i)]))(0);
            xihat_[static_cast<size_t>(i)] = next;
        }
        const Mode m = p_.mode;
        o.Dhat = m == Mode::Proposed ? predicted : m == Mode::DobHold ? o.dhat : VecU::Zero();
        // 3c (section 4 for dob-hold): xp(k) = A^h x + sum_i A^i B [u(k-1-i) + M_d + Dhat(k-1-i)].
        MatXX A_i = MatXX::Identity();
        VecX sum = VecX::Zero();
        for (int i = 0; i < h; ++i) {
            const long j = k - 1 - i;
            const VecU u_j = j >= 0 ? u_[static_cast<size_t>(j)] : VecU(-p_.trim_input);
            const VecU D_j = m == Mode::DobHold ? o.dhat : (j >= 0 ? Dhat_[static_cast<size_t>(j)] : VecU::Zero());
            sum += A_i * p_.B * (u_j + p_.trim_input + D_j);
            A_i = A_i * p_.A;
        }
        o.xp = A_i * x + sum;
        // 3d: chi, with the correction e(k) = x(k) - xp(k-h) through the robustness filter.
        if (m == Mode::None) {
            o.chi = x;
        } else if (m == Mode::Proposed || m == Mode::Corrected) {
            const VecX e = k >= h ? VecX(x - xp_[static_cast<size_t>(k - h)]) : VecX::Zero();
            e_f_ = p_.filter_pole * e_f_ + (1 - p_.filter_pole) * e;
            o.chi = o.xp + e_f_;
        } else {
            o.chi = o.xp;
        }
        // 3e: the law, saturation; 3f: the applied u enters every history.
        VecU u = -p_.K * (o.chi - x_ref) - o.Dhat - p_.trim_input;
        if (u_ff != nullptr) u += *u_ff;
        for (int i = 0; i < 3; ++i) u(i) = std::min(std::max(u(i), p_.u_min(i)), p_.u_max(i));
        o.u = u;
        u_.push_back(u);
        Dhat_.push_back(o.Dhat);
        xp_.push_back(o.xp);
        return o;
    }

private:
    ParamsD p_;
    Eigen::MatrixXd Ap_;
    Eigen::VectorXd Bp_;
    Eigen::RowVectorXd Cp_;
    std::vector<Eigen::VectorXd> xihat_;
    VecX e_f_;
    VecU z_;
    std::vector<VecU> u_, Dhat_;
    std::vector<VecX> xp_;
};

struct Case {
    Mode mode;
    int h, r;
    Discretization discretization = Discretization::Euler;
    bool feedforward = false, saturate = false, reset_midway = false;
    double filter_pole = 0;
};

double rel(double a, double b) { return std::fabs(a - b) / (1 + std::fabs(b)); }

template <typename A, typename B>
double worst_rel(const A &a, const B &b) {
    double w = 0;
    for (Eigen::Index i = 0; i < a.size(); ++i) w = std::max(w, rel(a(i), b(i)));
    return w;
}

void run_case(const Case &c) {
    HeliParams<double> heli = paper_heli_params<double>();
    ParamsD p;
    REQUIRE(paper_controller_params(heli, c.discretization, p) == Status::Ok);
    p.mode = c.mode;
    p.delay_steps = c.h;
    p.predictor_order = c.r;
    p.filter_pole = c.filter_pole;
    if (c.saturate) {
        p.u_min = VecU(-0.003, -0.002, -4.8);
        p.u_max = VecU(0.003, 0.004, -4.74);
    }
    ControllerD<64, 4> ctl;
    REQUIRE(ctl.init(p) == Status::Ok);
    LiteralController literal(p);
    // Two closed loops, one per implementation, each on its own plant: an open-loop
    // comparison would feed one controller's rounding into the other's histories, and
    // the controller's internal u -> history -> prediction recursion amplifies that.
    sim::DiscretePlant<double, 64> plant, literal_plant;
    REQUIRE(plant.configure(p.A, p.B, p.trim_input, c.h, VecX::Zero()));
    REQUIRE(literal_plant.configure(p.A, p.B, p.trim_input, c.h, VecX::Zero()));
    ReferenceFeedforward<double, 6, 3> ff;
    REQUIRE(ff.configure(p.A, p.B));
    const sim::Reference<double> ref = test::paper_reference();
    const sim::Disturbance<double> dist = test::paper_disturbance();
    const long lead = reference_lead(c.mode, c.h);
    double worst = 0;
    for (long k = 0; k < 400; ++k) {
        if (c.reset_midway && k == 200) {
            ctl.reset();
            literal.reset();
        }
        const VecX x_ref = ref.at_sample(k + lead);
        const VecU u_ff = ff.input(ref.at_sample(k + lead + 1), x_ref);
        VecU u;
        REQUIRE(ctl.step(plant.state(), x_ref, c.feedforward ? &u_ff : nullptr, u) == Status::Ok);
        const Outputs o = literal.step(literal_plant.state(), x_ref, c.feedforward ? &u_ff : nullptr);
        const auto t = ctl.telemetry();
        worst = std::max({worst, worst_rel(plant.state(), literal_plant.state()), worst_rel(u, o.u),
                          worst_rel(t.dhat, o.dhat), worst_rel(t.dpred, o.Dhat), worst_rel(t.chi, o.chi)});
        if (c.mode != Mode::None) worst = std::max(worst, worst_rel(t.xp, o.xp));  // none reports xp = 0
        plant.advance(u, dist);
        literal_plant.advance(o.u, dist);
    }
    CHECK(worst <= 1e-10);
}

}  // namespace

TEST_CASE("every mode, delay and predictor order agrees with a literal implementation of MODEL.md") {
    const Mode modes[] = {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic, Mode::None};
    for (Mode m : modes) {
        for (int h : {1, 2, 3, 7, 30, 64}) {
            const int max_r = m == Mode::Proposed ? std::min(4, h - 2) : 0;
            for (int r = 0; r <= max_r; ++r) {
                const std::string label = std::string(mode_name(m)) + " h=" + std::to_string(h) + " r=" + std::to_string(r);
                CAPTURE(label);
                run_case({m, h, r});
            }
        }
    }
}

TEST_CASE("the literal agreement holds with ZOH, feedforward, binding saturation and a reset in mid-run") {
    for (Mode m : {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic, Mode::None}) {
        const std::string label = mode_name(m);
        CAPTURE(label);
        run_case({m, 30, 2, Discretization::ZeroOrderHold});
        run_case({m, 30, 2, Discretization::Euler, true});
        run_case({m, 30, 2, Discretization::Euler, false, true});
        run_case({m, 7, 3, Discretization::Euler, false, false, true});
    }
}

TEST_CASE("the literal agreement holds with the robustness filter on the correction") {
    for (Mode m : {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic, Mode::None}) {
        for (double pole : {0.5, 0.98}) {
            const std::string label = std::string(mode_name(m)) + " p=" + std::to_string(pole);
            CAPTURE(label);
            run_case({m, 30, 2, Discretization::Euler, false, false, false, pole});
            run_case({m, 7, 3, Discretization::ZeroOrderHold, true, true, true, pole});
            run_case({m, 2, 0, Discretization::Euler, false, false, false, pole});
        }
    }
}
