// Optional reference feedforward of MODEL.md section 3e:
//   u_ff(k) = B^+ (x_d(k+1) - A x_d(k)),  B^+ = (B^T B)^-1 B^T (least-squares inverse).
// The input that would carry the model from x_d(k) to x_d(k+1) exactly, were B square.
#pragma once

#include <Eigen/LU>

#include "dpc/dims.hpp"
#include "dpc/finite.hpp"

namespace dpc {

template <typename Scalar, int NX, int NU>
class ReferenceFeedforward {
public:
    using D = Dims<Scalar, NX, NU>;

    /// Init-time. False if B has not full column rank (B^T B singular) or is not finite.
    bool configure(const typename D::MatXX &A, const typename D::MatXU &B) {
        A_ = A;
        const typename D::MatUU BtB = B.transpose() * B;
        const Eigen::PartialPivLU<typename D::MatUU> lu(BtB);
        if (!std::isfinite(lu.determinant()) || lu.determinant() == Scalar(0)) return false;
        B_pinv_ = lu.solve(B.transpose());
        return all_finite(B_pinv_);
    }

    /// Real-time: u_ff = B^+ (x_d(k+1) - A x_d(k)).
    typename D::VecU input(const typename D::VecX &x_d_next, const typename D::VecX &x_d) const {
        return B_pinv_ * (x_d_next - A_ * x_d);
    }

    const typename D::MatUX &B_pinv() const { return B_pinv_; }

private:
    typename D::MatXX A_;
    typename D::MatUX B_pinv_;
};

}  // namespace dpc
