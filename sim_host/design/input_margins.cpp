#include "input_margins.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "parallel.hpp"
#include "sim/units.hpp"
#include "structured_singular_value.hpp"

namespace dpc::design {

using sim::kPi;

namespace {

using Complex = std::complex<double>;

constexpr double kLowestFrequency_rad_s = 1e-3;
constexpr double kLogEnd_rad_s = 1;
constexpr int kLogPointsPerDecade = 60;
constexpr double kPhaseStep_rad = 0.05;
constexpr double kRootTolerance = 1e-11;  // relative, in w
constexpr double kPeakTolerance = 1e-9;   // relative, in w
constexpr int kPeaksRefined = 3;

/// The frequency response at w, counting evaluations.
class Evaluator {
public:
    Evaluator(const InputLoopResponse &response, int &count) : response_(response), count_(count) {}
    Mat3c operator()(double omega) const {
        ++count_;
        return response_.at(omega);
    }

private:
    const InputLoopResponse &response_;
    int &count_;
};

/// A root of g in [a, b] (g(a), g(b) of opposite signs) by the Illinois variant of regula falsi.
template <typename F>
double refine_root(const F &g, double a, double b, double ga, double gb) {
    for (int iteration = 0; iteration < 200 && std::fabs(b - a) > kRootTolerance * std::fabs(b); ++iteration) {
        const double c = (a * gb - b * ga) / (gb - ga);
        const double gc = g(c);
        if (gc == 0) return c;
        if ((gc > 0) != (gb > 0)) {
            a = b;
            ga = gb;
        } else {
            ga *= 0.5;
        }
        b = c;
        gb = gc;
    }
    return b;
}

/// The maximum of f in [a, b] by golden-section search; f(best) in `value`.
template <typename F>
double refine_peak(const F &f, double a, double b, double &value) {
    const double ratio = 0.5 * (std::sqrt(5.0) - 1);
    double c = b - ratio * (b - a), d = a + ratio * (b - a);
    double fc = f(c), fd = f(d);
    while (std::fabs(b - a) > kPeakTolerance * std::fabs(b)) {
        if (fc > fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - ratio * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + ratio * (b - a);
            fd = f(d);
        }
    }
    value = std::max(fc, fd);
    return fc > fd ? c : d;
}

/// Indices of the `count` largest local maxima of values (ends included).
std::vector<size_t> largest_local_maxima(const std::vector<double> &values, int count) {
    std::vector<size_t> maxima;
    for (size_t i = 0; i < values.size(); ++i) {
        const bool left = i == 0 || values[i] >= values[i - 1];
        const bool right = i + 1 == values.size() || values[i] >= values[i + 1];
        if (left && right) maxima.push_back(i);
    }
    std::sort(maxima.begin(), maxima.end(), [&](size_t a, size_t b) { return values[a] > values[b]; });
    if (static_cast<int>(maxima.size()) > count) maxima.resize(static_cast<size_t>(count));
    return maxima;
}

/// The peak of f(L(w)) over the grid, refined around its largest local maxima.
template <typename F>
Peak peak_of(const GridResponse &grid, const Evaluator &at, const F &f) {
    std::vector<double> values(grid.loop.size());
    for (size_t i = 0; i < values.size(); ++i) values[i] = f(grid.loop[i]);
    Peak best;
    for (size_t i : largest_local_maxima(values, kPeaksRefined)) {
        Peak p{values[i], grid.omega_rad_s[i]};
        const double lo = grid.omega_rad_s[i == 0 ? 0 : i - 1];
        const double hi = grid.omega_rad_s[std::min(i + 1, values.size() - 1)];
        double refined = 0;
        const double w = refine_peak([&](double omega) { return f(at(omega)); }, lo, hi, refined);
        if (refined > p.value) p = {refined, w};
        if (p.value > best.value) best = p;
    }
    return best;
}

double sigma_max(const Mat3c &M) { return Eigen::JacobiSVD<Mat3c>(M).singularValues()(0); }

/// Points of a locus at one frequency: the scalar loop of a channel, or the eigenvalues of L.
using LocusPoints = Eigen::VectorXcd;

/// A curve a locus may cross: `level` changes sign across it, `distance` >= 0 is how far a
/// point is from it.
struct Curve {
    double (*level)(Complex);
    double (*distance)(Complex);
};

double imaginary_part(Complex z) { return z.imag(); }
double from_negative_real_axis(Complex z) { return z.real() < 0 ? std::fabs(z.imag()) : std::abs(z); }
double outside_unit_circle(Complex z) { return std::abs(z) - 1; }
double from_unit_circle(Complex z) { return std::fabs(std::abs(z) - 1); }
const Curve kRealAxis{imaginary_part, from_negative_real_axis};
const Curve kUnitCircle{outside_unit_circle, from_unit_circle};

/// b reordered so that b(i) continues a(i): the permutation of least total distance.
LocusPoints continued(const LocusPoints &a, const LocusPoints &b) {
    if (a.size() == 1) return b;
    std::array<int, 3> order{{0, 1, 2}}, best = order;
    double least = std::numeric_limits<double>::infinity();
    do {
        double d = 0;
        for (int i = 0; i < 3; ++i) d += std::abs(a(i) - b(order[static_cast<size_t>(i)]));
        if (d < least) least = d, best = order;
    } while (std::next_permutation(order.begin(), order.end()));
    LocusPoints c(3);
    for (int i = 0; i < 3; ++i) c(i) = b(best[static_cast<size_t>(i)]);
    return c;
}

/// Crossings of a curve by the branches of a locus, refined to roots; visit(w, point) each.
/// Eigenvalues are not ordered, so the branches are followed from point to point by the
/// nearest continuation, and an interval is halved where a branch that ends on the side it
/// started moved by as much as its distance from the curve and, at the midpoint, crossed or
/// came nearer than at both ends: two crossings between neighbouring grid points, or a
/// branch that touches the curve and turns back, are not missed.
template <typename PointsOf, typename Visit>
class CrossingScan {
public:
    CrossingScan(const PointsOf &points_of, const Evaluator &at, const Curve &curve, const Visit &visit)
        : points_of_(points_of), at_(at), curve_(curve), visit_(visit) {}

    void run(const GridResponse &grid) {
        LocusPoints previous = points_of_(grid.loop[0]);
        for (size_t i = 1; i < grid.loop.size(); ++i) {
            const LocusPoints current = continued(previous, points_of_(grid.loop[i]));
            interval(grid.omega_rad_s[i - 1], previous, grid.omega_rad_s[i], current, 0);
            previous = current;
        }
    }

private:
    bool same_side(Complex p, Complex q) const { return (curve_.level(p) > 0) == (curve_.level(q) > 0); }

    void interval(double a, const LocusPoints &pa, double b, const LocusPoints &pb, int depth) {
        // A branch with a sign change crosses (an odd number of times, once in practice). One
        // that ends on its starting side may have crossed twice if it moved by as much as its
        // distance from the curve: then the midpoint tells, by a crossing or a dip towards it.
        bool suspect = false;
        for (Eigen::Index i = 0; i < pa.size(); ++i)
            suspect = suspect || (same_side(pa(i), pb(i)) &&
                                  std::abs(pb(i) - pa(i)) >= std::min(curve_.distance(pa(i)), curve_.distance(pb(i))));
        if (suspect && depth < kMaxHalvings && b - a > kRootTolerance * b) {
            const double mid = 0.5 * (a + b);
            const LocusPoints pm = continued(pa, points_of_(at_(mid)));
            bool revealed = false;
            for (Eigen::Index i = 0; i < pa.size(); ++i)
                revealed = revealed || (same_side(pa(i), pb(i)) &&
                                        (!same_side(pa(i), pm(i)) ||
                                         curve_.distance(pm(i)) < std::min(curve_.distance(pa(i)), curve_.distance(pb(i)))));
            if (revealed) {
                interval(a, pa, mid, pm, depth + 1);
                interval(mid, pm, b, continued(pm, pb), depth + 1);
                return;
            }
        }
        for (Eigen::Index i = 0; i < pa.size(); ++i) {
            const double la = curve_.level(pa(i)), lb = curve_.level(pb(i));
            if ((la > 0) == (lb > 0) || !std::isfinite(la) || !std::isfinite(lb)) continue;
            // Branch i at w: the point nearest to where the branch heads between the ends.
            auto branch = [&](double w) {
                const Complex guess = pa(i) + (pb(i) - pa(i)) * ((w - a) / (b - a));
                const LocusPoints p = points_of_(at_(w));
                Eigen::Index k = 0;
                (p.array() - guess).abs().minCoeff(&k);
                return p(k);
            };
            const double w = refine_root([&](double omega) { return curve_.level(branch(omega)); }, a, b, la, lb);
            visit_(w, branch(w));
        }
    }

    static constexpr int kMaxHalvings = 30;
    const PointsOf &points_of_;
    const Evaluator &at_;
    const Curve &curve_;
    const Visit &visit_;
};

template <typename PointsOf, typename Visit>
void for_each_crossing(const GridResponse &grid, const PointsOf &points_of, const Evaluator &at, const Curve &curve,
                       const Visit &visit) {
    CrossingScan<PointsOf, Visit>(points_of, at, curve, visit).run(grid);
}

/// A critical factor k (1 + k lambda = 0 with lambda real negative) at w, kept if nearer 1.
void take_critical_gain(double lambda_real, double omega, GainMargins &m) {
    if (!(lambda_real < 0)) return;
    const double k = -1 / lambda_real;
    if (k > 1 && k < m.up) m.up = k, m.up_rad_s = omega;
    if (k < 1 && k > m.down) m.down = k, m.down_rad_s = omega;
}

/// [rad] the phase lag that takes a point of unit modulus at angle `phase` to -1, in [0, 2 pi).
double lag_to_minus_one(double phase) {
    const double lag = std::fmod(phase + kPi, 2 * kPi);
    return lag < 0 ? lag + 2 * kPi : lag;
}

LoopAtATime channel_margins(const GridResponse &grid, const Evaluator &at, int channel) {
    LoopAtATime m;
    auto points = [channel](const Mat3c &L) { return LocusPoints::Constant(1, loop_at_a_time(L, channel)); };
    // Crossings of the real axis: critical gains where it is the negative one.
    for_each_crossing(grid, points, at, kRealAxis, [&](double w, Complex l) { take_critical_gain(l.real(), w, m.gain); });
    take_critical_gain(points(grid.loop.back())(0).real(), grid.omega_rad_s.back(), m.gain);  // real at Nyquist
    // Gain crossovers: phase and delay margins.
    for_each_crossing(grid, points, at, kUnitCircle, [&](double w, Complex l) {
        const double phase = std::arg(l);
        m.gain_crossovers_rad_s.push_back(w);
        // [deg] as x 180 / pi, not x kDegPerRad: the shipped designs' reports are pinned to
        // these roundings (the two differ in the last bit)
        const double phase_margin = (kPi - std::fabs(phase)) * 180 / kPi;
        if (phase_margin < m.phase_margin_deg) m.phase_margin_deg = phase_margin, m.phase_margin_rad_s = w;
        const double delay_ms = 1e3 * lag_to_minus_one(phase) / w;
        if (delay_ms < m.delay_margin_ms) m.delay_margin_ms = delay_ms, m.delay_margin_rad_s = w;
    });
    return m;
}

LocusPoints eigenvalues(const Mat3c &L) { return Eigen::ComplexEigenSolver<Mat3c>(L, false).eigenvalues(); }

UniformMargins uniform_margins(const GridResponse &grid, const Evaluator &at, double T, int delay_steps) {
    UniformMargins m;
    // Eigenvalues on the negative real axis: critical factors on all three channels.
    for_each_crossing(grid, eigenvalues, at, kRealAxis, [&](double w, Complex lambda) {
        take_critical_gain(lambda.real(), w, m.gain);
    });
    const LocusPoints at_nyquist = eigenvalues(grid.loop.back());
    for (int i = 0; i < 3; ++i) take_critical_gain(at_nyquist(i).real(), grid.omega_rad_s.back(), m.gain);
    // Eigenvalues on the unit circle: the delay, added or removed, that takes one to -1.
    for_each_crossing(grid, eigenvalues, at, kUnitCircle, [&](double w, Complex lambda) {
        const double phase = std::arg(lambda);
        m.delay_more_samples = std::min(m.delay_more_samples, lag_to_minus_one(phase) / (w * T));
        m.delay_less_samples = std::min(m.delay_less_samples, lag_to_minus_one(-phase) / (w * T));
    });
    // A lead beyond the plant's own delay is no delay a plant can have: the whole delay removed.
    m.delay_less_samples = std::min(m.delay_less_samples, static_cast<double>(delay_steps));
    return m;
}

std::array<DisturbanceLoopBound, 3> disturbance_loop_bounds(const InputLoopResponse &response, const GridResponse &grid) {
    std::array<DisturbanceLoopBound, 3> bounds{};
    for (int axis = 0; axis < 3; ++axis) {
        auto Q = [&](double w) { return response.disturbance_loop(w)(axis, axis); };
        double previous = Q(grid.omega_rad_s.front()).imag();
        for (size_t i = 1; i < grid.omega_rad_s.size(); ++i) {
            const double current = Q(grid.omega_rad_s[i]).imag();
            if ((previous > 0) != (current > 0)) {
                const double w = refine_root([&](double omega) { return Q(omega).imag(); }, grid.omega_rad_s[i - 1],
                                             grid.omega_rad_s[i], previous, current);
                if (Q(w).real() < 0) {
                    DisturbanceLoopBound &b = bounds[static_cast<size_t>(axis)];
                    b.frequency_rad_s = w;
                    b.magnitude = std::abs(Q(w));
                    b.gain_bound = 1 + 1 / b.magnitude;
                    break;
                }
            }
            previous = current;
        }
    }
    return bounds;
}

DiskMargin disk_margin_on(const GridResponse &grid, const Evaluator &at) {
    auto balanced = [](const Mat3c &L) { return Mat3c(input_sensitivity(L) - 0.5 * Mat3c::Identity()); };
    // A coarse bound on the grid, warm-started frequency to frequency, locates the peak.
    std::vector<double> coarse(grid.loop.size());
    Eigen::Vector2d scaling = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < coarse.size(); ++i) coarse[i] = mu_upper_estimate(balanced(grid.loop[i]), scaling);
    DiskMargin d;
    double peak_mu = 0, peak_w = grid.omega_rad_s.front();
    auto mu_at = [&](double omega) { return mu_diagonal(balanced(at(omega))).upper; };
    for (size_t i : largest_local_maxima(coarse, kPeaksRefined)) {
        const double lo = grid.omega_rad_s[i == 0 ? 0 : i - 1];
        const double hi = grid.omega_rad_s[std::min(i + 1, coarse.size() - 1)];
        double value = 0;
        const double w = refine_peak(mu_at, lo, hi, value);
        const double on_grid = mu_diagonal(balanced(grid.loop[i])).upper;
        if (on_grid > value) value = on_grid;
        if (value > peak_mu) peak_mu = value, peak_w = value == on_grid ? grid.omega_rad_s[i] : w;
    }
    const MuBound b = mu_diagonal(balanced(at(peak_w)));
    d.alpha = b.upper > 0 ? 1 / b.upper : std::numeric_limits<double>::infinity();
    d.frequency_rad_s = peak_w;
    d.mu_lower = b.lower;
    // mu's Delta makes I + Delta M singular; the factors' d makes I + F L singular with
    // F = (I - D/2)^-1 (I + D/2), which is I - D (S - I/2) singular: d = -Delta.
    for (size_t i = 0; i < 3; ++i) d.worst[i] = -b.worst[i];
    disk_factors(d.alpha, d.gain_lo, d.gain_hi, d.phase_deg);
    return d;
}

}  // namespace

std::vector<double> frequency_grid(double sample_period_s, int delay_steps) {
    std::vector<double> w;
    const double nyquist = kPi / sample_period_s;
    const double log_end = std::min(kLogEnd_rad_s, nyquist);
    const int log_points = static_cast<int>(std::ceil(kLogPointsPerDecade * std::log10(log_end / kLowestFrequency_rad_s)));
    for (int i = 0; i < log_points; ++i)
        w.push_back(kLowestFrequency_rad_s * std::pow(log_end / kLowestFrequency_rad_s, double(i) / log_points));
    const double step = kPhaseStep_rad / (2.0 * std::max(delay_steps, 1) * sample_period_s);
    const int linear_points = static_cast<int>(std::ceil((nyquist - log_end) / step));
    for (int i = 0; i <= linear_points; ++i) w.push_back(log_end + (nyquist - log_end) * i / std::max(linear_points, 1));
    return w;
}

GridResponse grid_response(const InputLoopResponse &response, int delay_steps, int threads) {
    GridResponse g;
    g.omega_rad_s = frequency_grid(response.sample_period_s(), delay_steps);
    g.loop.resize(g.omega_rad_s.size());
    parallel_for(static_cast<int>(g.loop.size()), threads,
                 [&](int i) { g.loop[static_cast<size_t>(i)] = response.at(g.omega_rad_s[static_cast<size_t>(i)]); });
    return g;
}

Complex loop_at_a_time(const Mat3c &L, int i) {
    const int o1 = i == 0 ? 1 : 0, o2 = i == 2 ? 1 : 2;
    Eigen::Matrix2cd closed;
    closed << 1.0 + L(o1, o1), L(o1, o2), L(o2, o1), 1.0 + L(o2, o2);
    const Eigen::Vector2cd into(L(o1, i), L(o2, i));
    const Eigen::RowVector2cd out_of(L(i, o1), L(i, o2));
    return L(i, i) - (out_of * closed.inverse() * into)(0);
}

DiskMargin input_disk_margin(const InputLoopResponse &response, const GridResponse &grid) {
    int evaluations = 0;
    return disk_margin_on(grid, Evaluator(response, evaluations));
}

Mat3c input_sensitivity(const Mat3c &L) { return (Mat3c::Identity() + L).inverse(); }

void disk_factors(double alpha, double &gain_lo, double &gain_hi, double &phase_deg) {
    gain_lo = std::max(0.0, (1 - alpha / 2) / (1 + alpha / 2));
    gain_hi = alpha < 2 ? (1 + alpha / 2) / (1 - alpha / 2) : std::numeric_limits<double>::infinity();
    phase_deg = 2 * std::atan(alpha / 2) * 180 / kPi;  // as the phase margins (see there)
}

InputMargins input_margins(const InputLoopResponse &response, const GridResponse &grid) {
    InputMargins m;
    const Evaluator at(response, m.evaluations);
    for (int i = 0; i < 3; ++i) m.channels[static_cast<size_t>(i)] = channel_margins(grid, at, i);
    m.uniform = uniform_margins(grid, at, response.sample_period_s(), response.delay_steps());
    m.disturbance_loop = disturbance_loop_bounds(response, grid);
    m.sensitivity = peak_of(grid, at, [](const Mat3c &L) { return sigma_max(input_sensitivity(L)); });
    m.complementary_sensitivity = peak_of(
        grid, at, [](const Mat3c &L) { return sigma_max(Mat3c(Mat3c::Identity() - input_sensitivity(L))); });
    m.disk = disk_margin_on(grid, at);
    return m;
}

}  // namespace dpc::design
