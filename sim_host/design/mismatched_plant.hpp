// A time-domain plant that differs from the controller's model, for checking the closed-
// loop analysis by simulation: x(k+1) = A_p x(k) + B_p G [(1 - f) u(k-n) + f u(k-n-1) + M_d]
// with the true delay h_p = n + f (TruePlant). Host-side: the input history is a deque.
#pragma once

#include <cmath>
#include <deque>

#include "closed_loop.hpp"

namespace dpc::design {

class MismatchedPlant {
public:
    /// u(j) = -M_d (the trim: no net input) for j < 0, like the study's plants.
    MismatchedPlant(const TruePlant &plant, const VecU &trim_input, const VecX &x0)
        : A_(plant.A), B_(plant.B * plant.input_gain.asDiagonal()), trim_(trim_input), x_(x0),
          n_(static_cast<int>(std::floor(plant.delay_steps))), f_(plant.delay_steps - n_),
          past_(static_cast<size_t>(n_ + 2), VecU(-trim_input)) {}

    const VecX &state() const { return x_; }

    /// Overwrites the command of sample -j (j = 1 .. h_p + 1), to start from a non-trivial history.
    void set_past_input(int j, const VecU &u) { past_[static_cast<size_t>(j - 1)] = u; }

    /// Applies u(k) and advances to k + 1.
    void advance(const VecU &u) {
        past_.push_front(u);  // past_[j] = u(k - j)
        const VecU acting = (1 - f_) * past_[static_cast<size_t>(n_)] + f_ * past_[static_cast<size_t>(n_ + 1)];
        x_ = A_ * x_ + B_ * (acting + trim_);
        past_.pop_back();
    }

private:
    MatXX A_;
    MatXU B_;
    VecU trim_;
    VecX x_;
    int n_;
    double f_;
    std::deque<VecU> past_;
};

}  // namespace dpc::design
