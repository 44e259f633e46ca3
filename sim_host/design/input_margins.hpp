// The margins control engineers read, of the loop broken at the plant input
// (frequency_response.hpp), from its frequency response L(e^{jwT}):
//
//   loop at a time  channel i broken, the other two closed: the scalar loop
//                   l_i = L_ii - L_io (I + L_oo)^-1 L_oi. Its gain margins are the factors k
//                   nearest 1 with 1 + k l_i = 0 somewhere on the circle (a crossing of the
//                   negative real axis at -1/k; down and up), its phase margin the smallest
//                   phase change, lag or lead, that takes l_i through -1 at a gain crossover
//                   (|l_i| = 1), its delay margin the smallest added delay that does,
//                   (phase to -180 deg) / w_c, in ms.
//   disk margin     the symmetric (skew 0) multi-loop disk margin at the input (Seiler,
//                   Packard and Gahinet, "An introduction to disk margins", IEEE Control
//                   Systems 2020): every channel's gain may change independently and at
//                   once by a factor f_i = (1 + d_i / 2) / (1 - d_i / 2), |d_i| < alpha, and
//                   alpha = 1 / max_w mu(S - I/2), S = (I + L)^-1, mu for diag(d1, d2, d3)
//                   (structured_singular_value.hpp; exact for three scalar blocks). As
//                   factors: gain alone in [(1 - a/2) / (1 + a/2), (1 + a/2) / (1 - a/2)],
//                   phase alone within +-2 atan(a/2).
//   Ms, Mt          peaks of sigma_max(S) and sigma_max(T), T = I - S = L (I + L)^-1.
//   uniform         one gain factor k on all three channels (critical where an eigenvalue
//                   of L is -1/k) and one added delay t on all three (critical where an
//                   eigenvalue has |lambda| = 1 and e^{-jwt} lambda = -1), from the
//                   eigenvalue loci: the frequency response's counterparts of the spectral
//                   radius margins input_gain and delay_fraction.
//
// The frequency grid: logarithmic from 1e-3 rad/s to 1 rad/s (60 points a decade), then
// linear up to Nyquist with a step that turns the phase of the loop's delays, e^{-jw 2hT},
// by at most 0.05 rad (h = 30, T = 0.01: 0.083 rad/s, 3 770 points). Crossings are located
// between neighbouring grid points by a sign change and refined by regula falsi (Illinois)
// to 1e-11 relative in w; each peak is refined by golden-section search between the grid
// points beside its largest grid value, to 1e-9 relative in w, for the three largest local
// maxima of the grid.
#pragma once

#include <array>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "frequency_response.hpp"

namespace dpc::design {

constexpr double kNoFrequency = std::numeric_limits<double>::quiet_NaN();

/// The critical gain factors nearest 1, and the frequencies where the locus crosses -1/k.
struct GainMargins {
    double down = 0;  ///< [-] largest critical factor below 1; 0: none (stable down to 0)
    double up = std::numeric_limits<double>::infinity();  ///< [-] smallest critical factor above 1
    double down_rad_s = kNoFrequency, up_rad_s = kNoFrequency;
};

struct LoopAtATime {
    GainMargins gain;
    double phase_margin_deg = 180;      ///< smallest phase change to -1 over the gain crossovers
    double phase_margin_rad_s = kNoFrequency;  ///< the gain crossover it happens at
    double delay_margin_ms = std::numeric_limits<double>::infinity();  ///< smallest added delay to -1
    double delay_margin_rad_s = kNoFrequency;
    std::vector<double> gain_crossovers_rad_s;  ///< every w with |l_i| = 1
};

struct DiskMargin {
    double alpha = 0;            ///< [-] 1 / max mu(S - I/2)
    double gain_lo = 1, gain_hi = 1;  ///< [-] the factors of the disk on the real axis
    double phase_deg = 0;        ///< [deg] 2 atan(alpha / 2)
    double frequency_rad_s = kNoFrequency;  ///< where mu peaks
    double mu_lower = 0;         ///< the lower bound of mu at the peak (a destabilizing Delta)
    std::array<std::complex<double>, 3> worst{};  ///< d_i of the smallest destabilizing factors f_i, |d_i| = alpha
};

struct Peak {
    double value = 0;
    double frequency_rad_s = kNoFrequency;
};

/// One factor or added delay on all three channels at once.
struct UniformMargins {
    GainMargins gain;
    double delay_less_samples = std::numeric_limits<double>::infinity();  ///< [samples] delay removed, at most h
    double delay_more_samples = std::numeric_limits<double>::infinity();  ///< [samples] delay added
};

/// Where an axis's disturbance-observer loop Q_ii (proposed mode, frequency_response.hpp)
/// first crosses -180 deg: that loop alone loses stability at the gain factor 1 + 1/|Q_ii|.
struct DisturbanceLoopBound {
    double frequency_rad_s = kNoFrequency;  ///< NaN: it does not cross (other modes: no loop)
    double magnitude = 0;                   ///< |Q_ii| there
    double gain_bound = std::numeric_limits<double>::infinity();  ///< 1 + 1/|Q_ii|
};

struct InputMargins {
    std::array<LoopAtATime, 3> channels;  ///< u1 (roll), u2 (pitch), u3 (yaw)
    std::array<DisturbanceLoopBound, 3> disturbance_loop;  ///< per axis
    DiskMargin disk;
    Peak sensitivity;               ///< Ms
    Peak complementary_sensitivity; ///< Mt
    UniformMargins uniform;
    int evaluations = 0;            ///< frequency-response evaluations it cost
};

/// The response on the grid, for the figures.
struct GridResponse {
    std::vector<double> omega_rad_s;
    std::vector<Mat3c> loop;  ///< L(e^{jwT})
};

/// The grid of the header for a loop of delay h samples.
std::vector<double> frequency_grid(double sample_period_s, int delay_steps);

/// L on the grid, on up to `threads` threads.
GridResponse grid_response(const InputLoopResponse &response, int delay_steps, int threads);

/// Every margin of the header from the grid's response (refining off the grid).
InputMargins input_margins(const InputLoopResponse &response, const GridResponse &grid);

/// The disk margin alone (what the robust search requires).
DiskMargin input_disk_margin(const InputLoopResponse &response, const GridResponse &grid);

/// The scalar loop of channel i with the other two closed.
std::complex<double> loop_at_a_time(const Mat3c &L, int channel);

/// S = (I + L)^-1 and T = I - S.
Mat3c input_sensitivity(const Mat3c &L);

/// The disk of a disk margin alpha (skew 0) as factors and phase: gain [lo, hi], +-phase.
void disk_factors(double alpha, double &gain_lo, double &gain_hi, double &phase_deg);

}  // namespace dpc::design
