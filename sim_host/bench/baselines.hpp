// The proposed controller's step written the two ways a user would write it first, kept
// inside the benchmarks as baselines (never in the product):
//
//   NaiveStep    fixed-size Eigen, but the prediction sum rebuilt from powers of A at every
//                step: xp = A^h x + sum_i A^i B w(k-1-i) with A^i formed by repeated
//                multiplication, O(h n^3) per step instead of O(h n m).
//   DynamicStep  the same precomputation as dpc (A^h and the A^i B table), in dynamic-size
//                Eigen (MatrixX<Scalar>): heap storage and heap temporaries.
//
// Both follow MODEL.md section 3 for the proposed mode without saturation, and the
// benchmarks check that they command the same u as dpc before timing them.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "dpc/controller_params.hpp"
#include "dpc/disturbance_predictor.hpp"
#include "sim/paper_study.hpp"
#include "sim/study_controller.hpp"

namespace dpc::bench {

/// The configuration every implementation is benchmarked at: the paper study's controller
/// (MODEL.md section 5: proposed, h = 30, r = 2, Euler). It cannot fail for the paper study.
template <typename Scalar>
ControllerParams<Scalar, 6, 3> paper_params() {
    static const sim::Study<Scalar> study = sim::paper_study<Scalar>();  // once, not on the stack
    ControllerParams<Scalar, 6, 3> p;
    sim::study_controller_params<Scalar>(study, p);
    return p;
}

template <typename Scalar>
class NaiveStep {
public:
    using VecX = Eigen::Matrix<Scalar, 6, 1>;
    using VecU = Eigen::Matrix<Scalar, 3, 1>;
    using MatXX = Eigen::Matrix<Scalar, 6, 6>;
    static constexpr int kMaxDelay = 256;

    void init(const ControllerParams<Scalar, 6, 3> &p) {
        p_ = p;
        predictor_.configure(p.sample_period_s, p.delay_steps, p.predictor_order, p.omega0_rad_s);
        reset();
    }
    void reset() {
        z_.setZero();
        xihat_ = DisturbancePredictor<Scalar, 3, 4>::initial_state();
        k_ = 0;
        for (int i = 0; i < kMaxDelay; ++i) {
            u_net_[i].setZero();
            Dhat_[i].setZero();
            xp_[i].setZero();
        }
    }
    /// History slot of sample j (j >= k - h).
    static int slot(long j) { return static_cast<int>(((j % kMaxDelay) + kMaxDelay) % kMaxDelay); }

    VecU step(const VecX &x, const VecX &x_ref) {
        const int h = p_.delay_steps;
        if (k_ == 0) z_ = p_.L * x;
        const VecU u_delayed = k_ >= h ? u_net_[slot(k_ - h)] : VecU::Zero();
        const VecU dhat = p_.L * x - z_;
        z_ = z_ + p_.L * ((p_.A - MatXX::Identity()) * x + p_.B * u_delayed + p_.B * dhat);
        VecU Dhat;
        typename DisturbancePredictor<Scalar, 3, 4>::State next = xihat_;  // the terms above the order stay
        predictor_.update(xihat_, dhat, Dhat, next);
        xihat_ = next;
        // The naive part: powers of A rebuilt every step.
        VecX sum = VecX::Zero();
        MatXX A_i = MatXX::Identity();
        for (int i = 0; i < h; ++i) {
            const long j = k_ - 1 - i;
            const VecU w = j >= 0 ? VecU(u_net_[slot(j)] + Dhat_[slot(j)]) : VecU::Zero();
            sum += A_i * (p_.B * w);
            A_i = (p_.A * A_i).eval();
        }
        const VecX xp = A_i * x + sum;  // A_i = A^h after the loop
        const VecX chi = k_ >= h ? VecX(xp + (x - xp_[slot(k_ - h)])) : xp;
        const VecU u = -(p_.K * (chi - x_ref)) - Dhat - p_.trim_input;
        u_net_[slot(k_)] = u + p_.trim_input;
        Dhat_[slot(k_)] = Dhat;
        xp_[slot(k_)] = xp;
        ++k_;
        return u;
    }

private:
    ControllerParams<Scalar, 6, 3> p_;
    DisturbancePredictor<Scalar, 3, 4> predictor_;
    typename DisturbancePredictor<Scalar, 3, 4>::State xihat_;
    VecU z_;
    VecU u_net_[kMaxDelay], Dhat_[kMaxDelay];
    VecX xp_[kMaxDelay];
    long k_ = 0;
};

template <typename Scalar>
class DynamicStep {
public:
    using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    using Vec = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

    template <typename Params>
    void init(const Params &p) {
        h_ = p.delay_steps;
        r_ = p.predictor_order;
        T_ = static_cast<Scalar>(p.sample_period_s);
        A_ = p.A.template cast<Scalar>();
        B_ = p.B.template cast<Scalar>();
        K_ = p.K.template cast<Scalar>();
        L_ = p.L.template cast<Scalar>();
        Md_ = p.trim_input.template cast<Scalar>();
        table_.resize(6, 3 * h_);
        Mat A_i_B = B_;
        for (int i = 0; i < h_; ++i) {
            table_.block(0, 3 * i, 6, 3) = A_i_B;
            A_i_B = A_ * A_i_B;
        }
        A_h_ = Mat::Identity(6, 6);
        for (int i = 0; i < h_; ++i) A_h_ = A_ * A_h_;
        gain_T_.resize(r_ + 1);
        horizon_.resize(r_ + 1);
        Scalar w = 1, t = 1;
        for (int j = 0; j <= r_; ++j) {
            w *= static_cast<Scalar>(p.omega0_rad_s);
            gain_T_(j) = binomial<Scalar>(r_ + 1, j + 1) * w * T_;
            horizon_(j) = t * binomial<Scalar>(h_, j + 1);
            t *= T_;
        }
        reset();
    }
    void reset() {
        z_ = Vec::Zero(3);
        xihat_ = Mat::Zero(3, r_ + 1);
        u_net_ = Mat::Zero(3, h_);
        w_ = Mat::Zero(3, h_);
        xp_ = Mat::Zero(6, h_);
        k_ = 0;
    }

    template <typename VecIn>
    Vec step(const VecIn &x_in, const VecIn &x_ref_in) {
        const Vec x = x_in.template cast<Scalar>(), x_ref = x_ref_in.template cast<Scalar>();
        const int slot = static_cast<int>(k_ % h_);  // holds sample k - h, about to be replaced
        if (k_ == 0) z_ = L_ * x;
        const Vec dhat = L_ * x - z_;
        z_ = z_ + L_ * ((A_ - Mat::Identity(6, 6)) * x + B_ * u_net_.col(slot) + B_ * dhat);
        const Vec innovation = dhat - xihat_.col(0);
        Mat delta(3, r_ + 1);
        for (int j = 0; j <= r_; ++j) {
            delta.col(j) = gain_T_(j) * innovation;
            if (j < r_) delta.col(j) += T_ * xihat_.col(j + 1);
        }
        const Vec Dhat = dhat + delta * horizon_;
        xihat_ += delta;
        Vec xp = A_h_ * x;
        for (int i = 0; i < h_; ++i) {
            const int s = static_cast<int>((k_ - 1 - i) % h_ + h_) % h_;
            xp += table_.block(0, 3 * i, 6, 3) * w_.col(s);
        }
        const Vec chi = k_ >= h_ ? Vec(xp + (x - xp_.col(slot))) : xp;
        const Vec u = -(K_ * (chi - x_ref)) - Dhat - Md_;
        u_net_.col(slot) = u + Md_;
        w_.col(slot) = u + Md_ + Dhat;
        xp_.col(slot) = xp;
        ++k_;
        return u;
    }

private:
    int h_ = 1, r_ = 0;
    Scalar T_ = 0;
    Mat A_, B_, K_, L_, A_h_, table_, xihat_, u_net_, w_, xp_;
    Vec Md_, z_, gain_T_, horizon_;
    long k_ = 0;
};

}  // namespace dpc::bench
