// Long runs: 10^7 float steps of the periodic paper study (28 h at
// 100 Hz) stay finite and do not drift: the RMS error of the last 10^5 steps is within 5 % of
// that of steps 10^5 .. 2 10^5; float against double over 10^5 steps; two runs bit-identical.
// Its own executable (dpc_long_tests), a few seconds in Release.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "sim/paper_study.hpp"
#include "simulation.hpp"

using namespace dpc;
using namespace dpc::sim;

namespace {

/// RMS tracking error per axis [deg] over [from, to), the largest |x| seen, and a hash of
/// every x(k) and u(k) bit pattern.
struct Window {
    long from, to;
    std::array<double, 3> sum_sq{};
    long n = 0;
    double rms(size_t a) const { return std::sqrt(sum_sq[a] / static_cast<double>(n)); }
};

struct LongRun {
    Window early{100000, 200000}, late{0, 0};
    bool finite = true;
    std::uint64_t hash = 1469598103934665603ull;
    SimResult result;
};

void mix(std::uint64_t &h, double v) {
    unsigned char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    for (unsigned char c : b) {
        h ^= c;
        h *= 1099511628211ull;
    }
}

LongRun fly(long steps, Precision precision) {
    Study<double> s = paper_study<double>();
    s.steps = steps;
    LongRun run;
    run.late = Window{steps - 100000, steps};
    run.result = simulate(s, precision, [&](const Sample &row) {
        for (size_t i = 0; i < 6; ++i) {
            run.finite &= std::isfinite(row.x[i]);
            mix(run.hash, row.x[i]);
        }
        for (size_t i = 0; i < 3; ++i) {
            run.finite &= std::isfinite(row.u[i]);
            mix(run.hash, row.u[i]);
        }
        for (Window *w : {&run.early, &run.late}) {
            if (row.k < w->from || row.k >= w->to) continue;
            for (size_t a = 0; a < 3; ++a) {
                const double e = (row.x[a] - row.x_d[a]) * 180 / M_PI;
                w->sum_sq[a] += e * e;
            }
            ++w->n;
        }
        return run.finite;
    });
    return run;
}

}  // namespace

TEST_CASE("10^7 float steps of the paper study stay finite and the error does not drift") {
    const LongRun run = fly(10000000, Precision::Float);
    REQUIRE(run.finite);
    REQUIRE(run.result.stopped_at == -1);
    REQUIRE(run.late.n == 100000);
    for (size_t a = 0; a < 3; ++a) {
        CAPTURE(a);
        std::printf("long run axis %zu: RMS steps 1e5..2e5 %.6g deg, last 1e5 %.6g deg, ratio %.6f\n", a, run.early.rms(a),
                    run.late.rms(a), run.late.rms(a) / run.early.rms(a));
        CHECK(std::fabs(run.late.rms(a) / run.early.rms(a) - 1) <= 0.05);
    }
}

TEST_CASE("two runs are bit-identical, and float stays close to double over 10^5 steps") {
    const LongRun a = fly(100000, Precision::Float), b = fly(100000, Precision::Float);
    CHECK(a.hash == b.hash);
    Study<double> s = paper_study<double>();
    s.steps = 100000;
    const SimResult f = run_simulation(s, Precision::Float), d = run_simulation(s, Precision::Double);
    REQUIRE(f.samples.size() == d.samples.size());
    double worst = 0, largest = 0;
    for (size_t k = 0; k < f.samples.size(); ++k)
        for (size_t i = 0; i < 6; ++i) {
            worst = std::max(worst, std::fabs(f.samples[k].x[i] - d.samples[k].x[i]));
            largest = std::max(largest, std::fabs(d.samples[k].x[i]));
        }
    std::printf("float against double over 1e5 steps: max |x_float - x_double| %.3g (largest |x| %.3g)\n", worst, largest);
    CHECK(worst > 0);
    CHECK(worst < 1e-4 * largest);
}
