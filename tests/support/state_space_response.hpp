// The frequency response of the loop broken at the plant input from its state-space model
// (closed_loop.hpp's build_loop_at_input): L(e^{jwT}) = -C (e^{jwT} I - A)^-1 B. A is
// reduced once to upper Hessenberg form, A = Q H Q^T, so that a frequency costs one
// Hessenberg solve (zI - H) Y = Q^T B with partial pivoting between neighbouring rows (Laub,
// IEEE TAC 1981). A reference for the transfer-function form of frequency_response.hpp,
// derived from the same equations by another route.
#pragma once

#include <complex>

#include <Eigen/Eigenvalues>
#include <doctest/doctest.h>

#include "closed_loop.hpp"
#include "frequency_response.hpp"

namespace dpc::test {

class StateSpaceResponse {
public:
    StateSpaceResponse(const design::Design &d, const design::TruePlant &plant) : T_(d.sample_period_s) {
        REQUIRE(design::build_loop_at_input(d, plant, loop_) == "");
        const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hessenberg(loop_.A);
        const Eigen::MatrixXd Q = hessenberg.matrixQ();
        H_ = hessenberg.matrixH();
        QtB_ = Q.transpose() * loop_.B;
        CQ_ = loop_.C * Q;
    }

    const design::LoopAtInput &loop() const { return loop_; }

    design::Mat3c at(double omega_rad_s) const {
        using Complex = std::complex<double>;
        using MatC = Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
        const Complex z = std::polar(1.0, omega_rad_s * T_);
        const Eigen::Index n = H_.rows();
        MatC W = (-H_).cast<Complex>();
        W.diagonal().array() += z;
        MatC R = QtB_.cast<Complex>();
        for (Eigen::Index k = 0; k + 1 < n; ++k) {
            if (std::abs(W(k + 1, k)) > std::abs(W(k, k))) {
                W.row(k).tail(n - k).swap(W.row(k + 1).tail(n - k));
                R.row(k).swap(R.row(k + 1));
            }
            if (W(k + 1, k) == Complex(0)) continue;
            const Complex factor = W(k + 1, k) / W(k, k);
            W.row(k + 1).tail(n - k - 1) -= factor * W.row(k).tail(n - k - 1);
            R.row(k + 1) -= factor * R.row(k);
        }
        for (Eigen::Index k = n - 1; k >= 0; --k) {
            if (k + 1 < n) R.row(k) -= W.row(k).tail(n - k - 1) * R.bottomRows(n - k - 1);
            R.row(k) /= W(k, k);
        }
        return -(CQ_.cast<Complex>() * R);
    }

private:
    design::LoopAtInput loop_;
    double T_;
    Eigen::MatrixXd H_, QtB_, CQ_;
};

}  // namespace dpc::test
