// White Gaussian measurement noise, reproducible bit for bit on every platform and with
// every standard library:
//   - the bits come from std::mt19937_64, whose output sequence the C++ standard fixes
//     ([rand.predef]: the 10000th output of a default-constructed engine is
//     9981545732273789042). std::normal_distribution and std::uniform_real_distribution
//     are not used: their algorithms are the library's choice;
//   - uniforms: the top 53 bits of one output, times 2^-53, in [0, 1);
//   - normals: Marsaglia's polar method. Draw v1, v2 = 2 U - 1 until s = v1^2 + v2^2 is in
//     (0, 1); then v1 f and v2 f with f = sqrt(-2 ln(s) / s) are two independent standard
//     normals, delivered in that order (the second is kept for the next call);
//   - ln is computed here from +, -, *, / and frexp (portable_log), not by the C library,
//     whose log may differ in the last place between versions; sqrt is IEEE-exact.
// The operations are then all IEEE-specified, and the result is the same wherever double
// is binary64, provided no multiply-add is fused into one rounding: these functions switch
// contraction off for clang and GCC (checked with -mfma; another compiler needs its own
// -ffp-contract=off).
//
// Substreams: run i of a campaign seeds its own engine with substream_seed(campaign seed,
// i, stream), a hash, so that it draws the same numbers whatever order or shard it runs in
// and whatever the other runs drew. `stream` separates a run's independent sequences
// (e.g. its parameter draws from its measurement noise).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "dpc/dims.hpp"

// No fused multiply-adds in the functions marked so: clang takes the standard pragma
// inside a function body, GCC (which ignores it) an optimize attribute.
#if defined(__clang__)
#define DPC_SIM_NO_FP_CONTRACT _Pragma("STDC FP_CONTRACT OFF")
#define DPC_SIM_NO_FP_CONTRACT_FN
#elif defined(__GNUC__)
#define DPC_SIM_NO_FP_CONTRACT
#define DPC_SIM_NO_FP_CONTRACT_FN __attribute__((optimize("fp-contract=off")))
#else
#define DPC_SIM_NO_FP_CONTRACT
#define DPC_SIM_NO_FP_CONTRACT_FN
#endif

namespace dpc::sim {

/// SplitMix64's finalizer (Steele, Lea, Flood 2014): a bijection of the 64-bit words
/// whose output bits each depend on every input bit.
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/// The engine seed of one run's stream. For a fixed campaign seed and stream, distinct
/// run indices give distinct seeds (each stage is a bijection of the run index).
constexpr std::uint64_t substream_seed(std::uint64_t campaign_seed, std::uint64_t run_index, std::uint64_t stream = 0) {
    return splitmix64_mix(splitmix64_mix(splitmix64_mix(campaign_seed) ^ run_index) ^ stream);
}

/// ln x for finite x > 0, from basic IEEE operations only, in fdlibm's arrangement:
/// x = (1 + f) 2^e with 1 + f in [sqrt(1/2), sqrt(2)) (frexp, exact), s = f / (2 + f),
///   ln(1 + f) = 2 atanh(s) = f - (f^2/2 - s (f^2/2 + R)),  R = sum_j 2 s^(2j) / (2j + 1),
/// the series to s^22 (|s| <= 0.172: the next term is below 1e-20 of the result), and
/// e ln 2 in two parts so that e * ln2_hi is exact. Below one ulp in practice (tested).
DPC_SIM_NO_FP_CONTRACT_FN inline double portable_log(double x) {
    DPC_SIM_NO_FP_CONTRACT
    int e = 0;
    double m = std::frexp(x, &e);  // exact: m in [0.5, 1)
    if (m < 0.70710678118654752440) {
        m *= 2.0;
        --e;
    }
    const double f = m - 1.0;  // exact (Sterbenz)
    const double s = f / (2.0 + f), s2 = s * s;
    double series = 2.0 / 23.0;
    for (int j = 21; j >= 3; j -= 2) series = series * s2 + 2.0 / static_cast<double>(j);
    const double R = series * s2, half_f2 = 0.5 * f * f;
    const double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
    const double de = static_cast<double>(e);
    return de * ln2_hi - ((half_f2 - (s * (half_f2 + R) + de * ln2_lo)) - f);
}

/// One reproducible stream of uniform and standard normal deviates.
class NormalStream {
public:
    explicit NormalStream(std::uint64_t seed) : engine_(seed) {}

    /// [0, 1), 53 random bits.
    double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

    /// A standard normal deviate (mean 0, variance 1).
    DPC_SIM_NO_FP_CONTRACT_FN double normal() {
        DPC_SIM_NO_FP_CONTRACT
        if (has_spare_) {
            has_spare_ = false;
            return spare_;
        }
        double v1 = 0.0, v2 = 0.0, s = 0.0;
        do {
            v1 = 2.0 * uniform01() - 1.0;  // exact: a multiple of 2^-52 in [-1, 1)
            v2 = 2.0 * uniform01() - 1.0;
            s = v1 * v1 + v2 * v2;
        } while (!(s < 1.0) || s == 0.0);
        const double f = std::sqrt(-2.0 * portable_log(s) / s);
        spare_ = v2 * f;
        has_spare_ = true;
        return v1 * f;
    }

private:
    std::mt19937_64 engine_;
    double spare_ = 0.0;
    bool has_spare_ = false;
};

/// x measured = x true + n, n white and Gaussian: standard deviation sigma_angle on phi,
/// theta, psi and sigma_rate on p, q, r. Six deviates per sample in state order, drawn
/// whatever the deviations are (a zero one leaves its entry exactly as it was), so that
/// changing one deviation does not reshuffle the other channels' numbers.
template <typename Scalar>
class MeasurementNoise {
public:
    using VecX = typename HeliDims<Scalar>::VecX;

    explicit MeasurementNoise(std::uint64_t seed = 0) : stream_(seed) {}

    /// False (nothing changed) unless both deviations are finite and >= 0.
    bool configure(double sigma_angle_rad, double sigma_rate_rad_s, std::uint64_t seed) {
        const bool valid = std::isfinite(sigma_angle_rad) && sigma_angle_rad >= 0.0 && std::isfinite(sigma_rate_rad_s) &&
                           sigma_rate_rad_s >= 0.0;
        if (!valid) return false;
        for (int i = 0; i < 3; ++i) {
            sigma_[i] = sigma_angle_rad;
            sigma_[i + 3] = sigma_rate_rad_s;
        }
        stream_ = NormalStream(seed);
        return true;
    }

    /// The measurement of x_true for the next sample.
    DPC_SIM_NO_FP_CONTRACT_FN VecX measure(const VecX &x_true) {
        DPC_SIM_NO_FP_CONTRACT
        VecX measured = x_true;
        for (int i = 0; i < 6; ++i) {
            const double n = stream_.normal();
            if (sigma_[i] > 0.0) measured(i) += static_cast<Scalar>(sigma_[i] * n);
        }
        return measured;
    }

private:
    NormalStream stream_;
    double sigma_[6] = {0, 0, 0, 0, 0, 0};  ///< [rad] x3, then [rad/s] x3
};

}  // namespace dpc::sim
