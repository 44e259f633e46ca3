// Measurement noise (sim_host/plant/measurement_noise.hpp): the standard's fixed engine,
// the portable logarithm, the polar method against a recomputation with the C library,
// moments, shape and independence at a stated confidence, seed reproducibility, and
// substreams that do not depend on the order the runs are drawn in.
//
// Every statistical bound is 5 standard errors of its estimator (the Kolmogorov-Smirnov
// bound is its 1e-6 quantile): a correct generator fails one with a probability of about
// 6e-7. The seeds are fixed, so each outcome is too; the bound says how unlikely it is that
// a correct generator would be flagged, and a wrong one (a biased or repeated deviate, a
// shared uniform) misses them by orders of magnitude.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "sim/plant/measurement_noise.hpp"
#include "support/paper_fixture.hpp"
#include "support/same_bits.hpp"

using namespace dpc::sim;
using dpc::test::same_bits;
using dpc::test::VecX;

namespace {

constexpr int kN = 1000000;
constexpr double kSigmas = 5.0;

std::vector<double> normals(std::uint64_t seed, int n) {
    NormalStream stream(seed);
    std::vector<double> z(static_cast<size_t>(n));
    std::generate(z.begin(), z.end(), [&] { return stream.normal(); });
    return z;
}

double mean_of(const std::vector<double> &z) {
    return std::accumulate(z.begin(), z.end(), 0.0) / static_cast<double>(z.size());
}

double moment(const std::vector<double> &z, int power) {
    double s = 0;
    for (double v : z) s += std::pow(v, power);
    return s / static_cast<double>(z.size());
}

/// Sample correlation of a[i] and b[i + lag].
double correlation(const std::vector<double> &a, const std::vector<double> &b, size_t lag = 0) {
    const size_t n = std::min(a.size(), b.size()) - lag;
    double ma = 0, mb = 0;
    for (size_t i = 0; i < n; ++i) {
        ma += a[i];
        mb += b[i + lag];
    }
    ma /= static_cast<double>(n);
    mb /= static_cast<double>(n);
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < n; ++i) {
        const double da = a[i] - ma, db = b[i + lag] - mb;
        sab += da * db;
        saa += da * da;
        sbb += db * db;
    }
    return sab / std::sqrt(saa * sbb);
}

std::vector<double> squares(const std::vector<double> &z) {
    std::vector<double> s(z.size());
    for (size_t i = 0; i < z.size(); ++i) s[i] = z[i] * z[i];
    return s;
}

}  // namespace

TEST_CASE("the engine is the standard's mt19937_64: its 10000th output is 9981545732273789042") {
    std::mt19937_64 engine;
    engine.discard(9999);
    CHECK(engine() == 9981545732273789042ULL);
}

TEST_CASE("portable_log is within 1 ulp of the C library's log from 1e-300 to 1e300") {
    double worst_ulps = 0;
    NormalStream stream(7);
    for (int i = 0; i < 200000; ++i) {
        const double x = std::pow(10.0, 600.0 * stream.uniform01() - 300.0);
        const double near_one = 1.0 + (stream.uniform01() - 0.5) * 1e-6;
        for (double v : {x, near_one}) {
            const double expected = std::log(v);
            const double ulp = std::nextafter(std::fabs(expected), HUGE_VAL) - std::fabs(expected);
            worst_ulps = std::max(worst_ulps, std::fabs(portable_log(v) - expected) / ulp);
        }
    }
    for (double v : {1.0, 2.0, 0.5, std::sqrt(0.5), std::sqrt(2.0), std::numeric_limits<double>::min(),
                     std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()}) {
        const double expected = std::log(v);
        CHECK(std::fabs(portable_log(v) - expected) <= 4 * std::numeric_limits<double>::epsilon() * std::fabs(expected));
    }
    CHECK(portable_log(1.0) == 0.0);
    MESSAGE("worst error of portable_log: " << worst_ulps << " ulp");
    CHECK(worst_ulps <= 1.0);
}

TEST_CASE("the polar method's deviates equal a recomputation from the raw engine with std::log") {
    std::mt19937_64 engine(20240601);
    NormalStream stream(20240601);
    auto uniform = [&] { return static_cast<double>(engine() >> 11) / 9007199254740992.0; };
    for (int pair = 0; pair < 1000; ++pair) {
        double v1 = 0, v2 = 0, s = 0;
        do {
            v1 = 2 * uniform() - 1;
            v2 = 2 * uniform() - 1;
            s = v1 * v1 + v2 * v2;
        } while (s >= 1 || s == 0);
        const double f = std::sqrt(-2 * std::log(s) / s);
        CHECK(stream.normal() == doctest::Approx(v1 * f).epsilon(1e-15));
        CHECK(stream.normal() == doctest::Approx(v2 * f).epsilon(1e-15));
    }
}

TEST_CASE("golden deviates: the same bits on every platform and library") {
    // Recorded once (GCC 12 and clang 14, x86-64, with and without -mfma); a platform,
    // compiler or library that computes other bits fails this.
    NormalStream stream(42);
    const double golden[] = {0x1.4b37d0b4daa8fp+0, 0x1.68f438d8aec29p-1, 0x1.978762f4a05dcp-2, -0x1.25efc127557c4p-1};
    for (double g : golden) {
        const double z = stream.normal();
        CHECK(same_bits(z, g));
    }
}

TEST_CASE("standard normal moments, shape and independence at 5 standard errors") {
    const std::vector<double> z = normals(12345, kN);
    const double n = kN;
    CHECK(std::fabs(mean_of(z)) < kSigmas * std::sqrt(1.0 / n));
    CHECK(std::fabs(moment(z, 2) - 1.0) < kSigmas * std::sqrt(2.0 / n));    // var(z^2) = 2
    CHECK(std::fabs(moment(z, 3)) < kSigmas * std::sqrt(15.0 / n));        // var(z^3) = 15
    CHECK(std::fabs(moment(z, 4) - 3.0) < kSigmas * std::sqrt(96.0 / n));  // var(z^4) = 105 - 9
    for (size_t lag = 1; lag <= 3; ++lag) {
        CAPTURE(lag);
        CHECK(std::fabs(correlation(z, z, lag)) < kSigmas / std::sqrt(n));
    }
    // The two deviates of a pair share s; their squares would correlate if they were not
    // independent (e.g. both from one uniform).
    const std::vector<double> z2 = squares(z);
    CHECK(std::fabs(correlation(z2, z2, 1)) < kSigmas / std::sqrt(n));

    // Kolmogorov-Smirnov against Phi: P(sqrt(n) D > 2.69) ~ 2 exp(-2 * 2.69^2) = 1e-6.
    std::vector<double> sorted = z;
    std::sort(sorted.begin(), sorted.end());
    double D = 0;
    for (size_t i = 0; i < sorted.size(); ++i) {
        const double cdf = 0.5 * std::erfc(-sorted[i] / std::sqrt(2.0));
        D = std::max({D, std::fabs(cdf - static_cast<double>(i) / n), std::fabs(static_cast<double>(i + 1) / n - cdf)});
    }
    MESSAGE("KS: sqrt(n) D = " << std::sqrt(n) * D);
    CHECK(std::sqrt(n) * D < 2.69);
}

TEST_CASE("uniforms are in [0, 1) with mean 1/2 and variance 1/12") {
    NormalStream stream(99);
    double sum = 0, sum2 = 0;
    for (int i = 0; i < kN; ++i) {
        const double u = stream.uniform01();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
        sum += u;
        sum2 += u * u;
    }
    const double mean = sum / kN, var = sum2 / kN - mean * mean;
    CHECK(std::fabs(mean - 0.5) < kSigmas * std::sqrt(1.0 / 12 / kN));
    CHECK(std::fabs(var - 1.0 / 12) < kSigmas * std::sqrt(1.0 / 180 / kN));  // var(u^2) - ... = 1/180
}

TEST_CASE("measurement noise: per-channel deviations, independent channels, zero deviation exact") {
    MeasurementNoise<double> noise;
    const double sigma_angle = 0.1 * M_PI / 180, sigma_rate = 0.5 * M_PI / 180;  // the campaign's
    REQUIRE(noise.configure(sigma_angle, sigma_rate, 77));
    VecX x;
    x << 0.1, -0.2, 0.3, -0.0, 1e-300, 2.0;
    const int n = 200000;
    std::vector<std::vector<double>> channel(6, std::vector<double>(n));
    for (int k = 0; k < n; ++k) {
        const VecX m = noise.measure(x);
        for (int i = 0; i < 6; ++i) channel[static_cast<size_t>(i)][static_cast<size_t>(k)] = m(i) - x(i);
    }
    for (int i = 0; i < 6; ++i) {
        CAPTURE(i);
        const std::vector<double> &c = channel[static_cast<size_t>(i)];
        const double sigma = i < 3 ? sigma_angle : sigma_rate;
        CHECK(std::fabs(mean_of(c)) < kSigmas * sigma / std::sqrt(n));
        CHECK(std::fabs(std::sqrt(moment(c, 2)) - sigma) < kSigmas * sigma / std::sqrt(2.0 * n));
        for (int j = i + 1; j < 6; ++j) CHECK(std::fabs(correlation(c, channel[static_cast<size_t>(j)])) < kSigmas / std::sqrt(n));
    }

    // A zero deviation leaves its entries bit for bit, and the other channel draws the same
    // numbers as before.
    MeasurementNoise<double> rates_only, both;
    REQUIRE(rates_only.configure(0.0, sigma_rate, 77));
    REQUIRE(both.configure(sigma_angle, sigma_rate, 77));
    for (int k = 0; k < 1000; ++k) {
        const VecX a = rates_only.measure(x), b = both.measure(x);
        for (int i = 0; i < 3; ++i) CHECK(same_bits(a(i), x(i)));
        for (int i = 3; i < 6; ++i) CHECK(same_bits(a(i), b(i)));
    }
    CHECK_FALSE(noise.configure(-1e-3, sigma_rate, 1));
    CHECK_FALSE(noise.configure(sigma_angle, std::nan(""), 1));
    CHECK_FALSE(noise.configure(HUGE_VAL, sigma_rate, 1));
}

TEST_CASE("the same seed gives the same measurements bit for bit; another seed other ones") {
    MeasurementNoise<double> a, b, c;
    REQUIRE(a.configure(1e-3, 1e-2, 5));
    REQUIRE(b.configure(1e-3, 1e-2, 5));
    REQUIRE(c.configure(1e-3, 1e-2, 6));
    const VecX x = VecX::Constant(0.25);
    int differing = 0;
    for (int k = 0; k < 10000; ++k) {
        const VecX ma = a.measure(x), mb = b.measure(x), mc = c.measure(x);
        REQUIRE(same_bits(ma, mb));
        if (ma != mc) ++differing;
    }
    CHECK(differing == 10000);
    MeasurementNoise<float> f1, f2;  // float measurements too
    REQUIRE(f1.configure(1e-3, 1e-2, 5));
    REQUIRE(f2.configure(1e-3, 1e-2, 5));
    for (int k = 0; k < 1000; ++k) {
        const Eigen::Matrix<float, 6, 1> m1 = f1.measure(x.cast<float>()), m2 = f2.measure(x.cast<float>());
        REQUIRE(same_bits(m1, m2));
    }
}

TEST_CASE("a run's substream is the same whatever order or shard the runs are drawn in") {
    const std::uint64_t campaign = 2024;
    const int runs = 100, draws = 16;
    auto draw_run = [&](int run) {
        NormalStream s(substream_seed(campaign, static_cast<std::uint64_t>(run), 1));
        std::vector<double> v(draws);
        std::generate(v.begin(), v.end(), [&] { return s.normal(); });
        return v;
    };
    std::vector<std::vector<double>> forward(runs);
    for (int i = 0; i < runs; ++i) forward[static_cast<size_t>(i)] = draw_run(i);
    for (int i = runs - 1; i >= 0; --i) CHECK(draw_run(i) == forward[static_cast<size_t>(i)]);  // reverse
    for (int shard = 0; shard < 3; ++shard)                                                       // 3 shards
        for (int i = shard; i < runs; i += 3) CHECK(draw_run(i) == forward[static_cast<size_t>(i)]);
}

TEST_CASE("substreams are distinct and uncorrelated across runs, streams and campaigns") {
    std::vector<std::uint64_t> seeds;
    for (std::uint64_t run = 0; run < 100000; ++run) seeds.push_back(substream_seed(1, run, 0));
    std::sort(seeds.begin(), seeds.end());
    CHECK(std::adjacent_find(seeds.begin(), seeds.end()) == seeds.end());

    const int n = 100000;
    const std::vector<double> run0 = normals(substream_seed(1, 0, 0), n);
    const std::vector<double> pairs[] = {normals(substream_seed(1, 1, 0), n), normals(substream_seed(1, 0, 1), n),
                                         normals(substream_seed(2, 0, 0), n)};
    for (const std::vector<double> &other : pairs) {
        CHECK(std::fabs(correlation(run0, other)) < kSigmas / std::sqrt(n));
        CHECK(std::fabs(correlation(run0, other, 1)) < kSigmas / std::sqrt(n));
    }
    CHECK(substream_seed(1, 0, 0) != substream_seed(0, 1, 0));
    CHECK(substream_seed(1, 0, 0) != substream_seed(1, 0, 1));
}
