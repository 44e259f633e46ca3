// sin and cos in float from basic IEEE operations only, so that the scenario computes the
// same bits on the host and on the Cortex-M target (glibc's and newlib's sinf differ in
// the last place now and then). Cody-Waite reduction by pi/2 and Taylor polynomials on
// [-pi/4, pi/4], where the truncation error (< 7e-11) is far below float rounding.
// Accurate to about 2 ulp for |x| below 1e5. Double keeps std::sin / std::cos.
#pragma once

#include <cmath>

namespace dpc::sim {

namespace detail {

/// x = n pi/2 + r with |r| <= pi/4 (about); returns n mod 4 and r.
inline int reduce_quarter_turns(float x, float &r) {
    const float two_over_pi = 0.636619772f;
    const float n = std::nearbyint(x * two_over_pi);
    // pi/2 = hi + mid + lo, hi and mid with trailing zero bits so that n * hi is exact.
    const float pio2_hi = 1.5703125f, pio2_mid = 4.83870506e-04f, pio2_lo = -4.37113883e-08f;
    r = ((x - n * pio2_hi) - n * pio2_mid) - n * pio2_lo;
    return static_cast<int>(static_cast<long>(n) & 3);
}

inline float sin_poly(float r) {  // r - r^3/3! + ... - r^11/11!
    const float r2 = r * r;
    float p = -2.50521084e-08f;  // -1/11!
    p = p * r2 + 2.75573192e-06f;
    p = p * r2 - 1.98412698e-04f;
    p = p * r2 + 8.33333333e-03f;
    p = p * r2 - 1.66666667e-01f;
    return r + r * r2 * p;
}

inline float cos_poly(float r) {  // 1 - r^2/2! + ... + r^10/10! (with the sign)
    const float r2 = r * r;
    float p = -2.75573192e-07f;  // -1/10!
    p = p * r2 + 2.48015873e-05f;
    p = p * r2 - 1.38888889e-03f;
    p = p * r2 + 4.16666667e-02f;
    p = p * r2 - 0.5f;
    return 1.0f + r2 * p;
}

}  // namespace detail

inline float scenario_sin(float x) {
    float r;
    switch (detail::reduce_quarter_turns(x, r)) {
        case 0: return detail::sin_poly(r);
        case 1: return detail::cos_poly(r);
        case 2: return -detail::sin_poly(r);
        default: return -detail::cos_poly(r);
    }
}

inline float scenario_cos(float x) {
    float r;
    switch (detail::reduce_quarter_turns(x, r)) {
        case 0: return detail::cos_poly(r);
        case 1: return -detail::sin_poly(r);
        case 2: return -detail::cos_poly(r);
        default: return detail::sin_poly(r);
    }
}

inline double scenario_sin(double x) { return std::sin(x); }
inline double scenario_cos(double x) { return std::cos(x); }

}  // namespace dpc::sim
