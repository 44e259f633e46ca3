// The disturbance observer: dhat(0) = 0, and its error obeys dtilde(k+1) = (I - L B) dtilde(k)
// under a constant disturbance, whatever the state and the (delayed) inputs do.
#include <doctest/doctest.h>

#include <vector>

#include "dpc/disturbance_observer.hpp"
#include "support/paper_fixture.hpp"

using namespace dpc;
using namespace dpc::test;

TEST_CASE("observer error contracts by exactly I - L B per step under a constant disturbance") {
    const ParamsD p = paper_params();
    DisturbanceObserver<double, 6, 3> dob;
    dob.configure(p.A, p.B, p.L);
    const int h = 30;
    const VecU d(0.02, -0.015, 0.03);  // constant, unknown to the observer
    const Eigen::Matrix3d contraction = Eigen::Matrix3d::Identity() - p.L * p.B;

    // Plant with its own delay line and arbitrary, persistently exciting inputs.
    std::vector<VecU> applied;  // u(j) + M_d for j >= 0; zero before (trim)
    VecX x;
    x << 0.1, -0.2, 0.3, 0.05, -0.04, 0.02;  // x(0) != 0, so z(0) = L x(0) matters
    auto observer_state = DisturbanceObserver<double, 6, 3>::initial_state();
    VecU previous_error = VecU::Zero();
    for (long k = 0; k < 400; ++k) {
        const VecU net_delayed = k >= h ? applied[static_cast<size_t>(k - h)] : VecU::Zero();
        VecU dhat;
        DisturbanceObserver<double, 6, 3>::State next;
        dob.update(observer_state, x, net_delayed, dhat, next);
        observer_state = next;
        const VecU error = d - dhat;
        if (k == 0) {
            CHECK(dhat.isZero(0));  // z(0) = L x(0)
        } else {
            CHECK(max_abs_diff(error, VecU(contraction * previous_error)) <= 1e-15);
        }
        previous_error = error;
        applied.push_back(VecU(wobble(k, 0), 0.5 * wobble(k, 1), 3 * wobble(k, 2)));
        x = p.A * x + p.B * (net_delayed + d);
    }
    CHECK(previous_error.cwiseAbs().maxCoeff() < 1e-8);  // and it converged
}

TEST_CASE("observer fed the wrong delay does not converge (the fixture discriminates)") {
    const ParamsD p = paper_params();
    DisturbanceObserver<double, 6, 3> dob;
    dob.configure(p.A, p.B, p.L);
    const int h = 30;
    const VecU d(0.02, -0.015, 0.03);
    std::vector<VecU> applied;
    VecX x = VecX::Zero();
    auto s = DisturbanceObserver<double, 6, 3>::initial_state();
    double worst_late_error = 0;
    for (long k = 0; k < 400; ++k) {
        const VecU net_delayed = k >= h ? applied[static_cast<size_t>(k - h)] : VecU::Zero();
        const VecU wrong = k >= h - 1 ? applied[static_cast<size_t>(k - h + 1)] : VecU::Zero();  // h - 1
        VecU dhat;
        DisturbanceObserver<double, 6, 3>::State next;
        dob.update(s, x, wrong, dhat, next);
        s = next;
        if (k > 300) worst_late_error = std::max(worst_late_error, (d - dhat).cwiseAbs().maxCoeff());
        applied.push_back(VecU(wobble(k, 0), 0.5 * wobble(k, 1), 3 * wobble(k, 2)));
        x = p.A * x + p.B * (net_delayed + d);
    }
    CHECK(worst_late_error > 1e-3);
}
