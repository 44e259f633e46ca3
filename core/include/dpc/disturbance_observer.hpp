// Discrete disturbance observer, eq. (6) / MODEL.md section 3a:
//   dhat(k)  = L x(k) - z(k)
//   z(k+1)   = z(k) + L [ (A - I) x(k) + B (u(k-h) + M_d) + B dhat(k) ],   z(0) = L x(0)
// Its error obeys dtilde(k+1) = (I - L B) dtilde(k) + (d(k+1) - d(k)).
//
// Constants (this class) and state (State) are separate: the products L (A - I) and L B
// are formed once at init, and a step reads the state and writes the next one, so that a
// rejected step can leave the state untouched.
#pragma once

#include "dpc/compiler.hpp"
#include "dpc/dims.hpp"
#include "dpc/small_linalg.hpp"

namespace dpc {

template <typename Scalar, int NX, int NU>
class DisturbanceObserver {
public:
    using D = Dims<Scalar, NX, NU>;
    using VecX = typename D::VecX;
    using VecU = typename D::VecU;
    using MatXX = typename D::MatXX;
    using MatXU = typename D::MatXU;
    using MatUX = typename D::MatUX;
    using MatUU = typename D::MatUU;

    struct State {
        VecU z;                ///< [input units] observer state z(k)
        Scalar first_sample = Scalar(0);  ///< 1 until the first update: then z(0) = L x(0) is taken
    };

    /// Init-time.
    void configure(const MatXX &A, const MatXU &B, const MatUX &L) {
        L_ = L;
        L_A_minus_I_ = L * (A - MatXX::Identity());
        L_B_ = L * B;
    }

    /// The state before the first sample: dhat(0) will be 0.
    static State initial_state() { return State{VecU::Zero(), Scalar(1)}; }

    /// Estimate dhat(k) and the state for k+1 from the state at k.
    /// `net_input_delayed` is u(k-h) + M_d, the input acting on the plant at k.
    /// Real-time: NU*(2*NX + NU) multiply-adds, branch-free (the first sample is a 0/1 weight).
    template <typename StateVec>
    DPC_ALWAYS_INLINE void update(const State &s, const StateVec &x, const VecU &net_input_delayed, VecU &dhat,
                                  State &next) const {
        Scalar Lx[NU], LAx[NU], LBc[NU];
        Scalar z[NU] = {};  // every entry is set below before it is read
        mat_vec(L_, x, Lx);
        mat_vec(L_A_minus_I_, x, LAx);
        VecU corrected;  // u(k-h) + M_d + dhat(k)
        DPC_UNROLL
        for (int i = 0; i < NU; ++i) {
            z[i] = s.z(i) + s.first_sample * Lx[i];  // s.z is zero at the first sample: z(0) = L x(0)
            dhat(i) = Lx[i] - z[i];
            corrected(i) = net_input_delayed(i) + dhat(i);
        }
        mat_vec(L_B_, corrected, LBc);
        DPC_UNROLL
        for (int i = 0; i < NU; ++i) next.z(i) = (z[i] + LAx[i]) + LBc[i];
        next.first_sample = Scalar(0);
    }

    const MatUU &L_B() const { return L_B_; }
    const MatUX &L() const { return L_; }

private:
    MatUX L_;
    MatUX L_A_minus_I_;
    MatUU L_B_;
};

}  // namespace dpc
