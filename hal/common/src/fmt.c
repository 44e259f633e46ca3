/* Heap-free formatting (see fmt.h). */
#include "hal/fmt.h"

#include <string.h>

void fmt_init(fmt_t *f, char *buf, size_t cap)
{
    f->buf = buf;
    f->cap = cap;
    f->len = 0;
    if (cap > 0) buf[0] = '\0';
}

void fmt_char(fmt_t *f, char c)
{
    if (f->len + 1 >= f->cap) return; /* full: keep room for the NUL */
    f->buf[f->len++] = c;
    f->buf[f->len] = '\0';
}

void fmt_str(fmt_t *f, const char *s)
{
    while (*s != '\0') fmt_char(f, *s++);
}

/* Appends exactly `digits` decimal digits of v (leading zeros included). */
static void fmt_digits(fmt_t *f, uint32_t v, int digits)
{
    char tmp[10];
    for (int i = digits - 1; i >= 0; --i) {
        tmp[i] = (char)('0' + v % 10u);
        v /= 10u;
    }
    for (int i = 0; i < digits; ++i) fmt_char(f, tmp[i]);
}

void fmt_u32_width(fmt_t *f, uint32_t v, int min_digits)
{
    int digits = 1;
    for (uint32_t rest = v / 10u; rest != 0u; rest /= 10u) ++digits;
    if (min_digits > 10) min_digits = 10;
    fmt_digits(f, v, digits > min_digits ? digits : min_digits);
}

void fmt_u32(fmt_t *f, uint32_t v)
{
    fmt_u32_width(f, v, 1);
}

void fmt_i32(fmt_t *f, int32_t v)
{
    /* Negate in unsigned arithmetic: -INT32_MIN does not exist as an int32_t. */
    uint32_t magnitude = (uint32_t)v;
    if (v < 0) {
        fmt_char(f, '-');
        magnitude = 0u - magnitude;
    }
    fmt_u32(f, magnitude);
}

void fmt_hex32(fmt_t *f, uint32_t v)
{
    static const char hex[] = "0123456789abcdef";
    for (int shift = 28; shift >= 0; shift -= 4) fmt_char(f, hex[(v >> shift) & 0xFu]);
}

/* The bits of v; memcpy is the defined way to reinterpret (compiled to one move). */
static uint32_t f32_bits(float v)
{
    uint32_t bits = 0u;
    memcpy(&bits, &v, sizeof bits);
    return bits;
}

void fmt_f32_bits(fmt_t *f, float v)
{
    fmt_hex32(f, f32_bits(v));
}

/* 10^n for 0 <= n <= 22: every such power is exact in double. */
static double pow10_exact(int n)
{
    double p = 1.0;
    while (n-- > 0) p *= 10.0;
    return p;
}

/* x * 10^k using only exact powers of ten, so at most three roundings for any float
 * (-30 <= k <= 53): far below the 1e-9 that the 9th digit needs. */
static double scale10(double x, int k)
{
    for (; k > 22; k -= 22) x *= 1e22;
    for (; k < -22; k += 22) x /= 1e22;
    return k >= 0 ? x * pow10_exact(k) : x / pow10_exact(-k);
}

/* floor(a / b) for b > 0 (C division truncates toward zero). */
static int floor_div(int a, int b)
{
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

void fmt_f32(fmt_t *f, float v)
{
    const uint32_t bits = f32_bits(v);
    const uint32_t biased = (bits >> 23) & 0xFFu;
    const uint32_t fraction = bits & 0x7FFFFFu;
    if (bits >> 31) fmt_char(f, '-');
    if (biased == 0xFFu) {
        fmt_str(f, fraction != 0u ? "nan" : "inf");
        return;
    }
    if (biased == 0u && fraction == 0u) {
        fmt_str(f, "0.00000000e+00");
        return;
    }

    /* |v| exactly, as a double (every float is a double). */
    const double x = (double)(bits >> 31 ? -v : v);

    /* floor(log2 x) from the bits (subnormals: from the highest fraction bit), then a
     * guess of floor(log10 x) = floor(e2 * log10(2)), corrected below. */
    int e2 = (int)biased - 127;
    if (biased == 0u) {
        e2 = -150;
        for (uint32_t m = fraction; m != 0u; m >>= 1) ++e2;
    }
    int e10 = floor_div(e2 * 1233, 4096); /* 1233 / 4096 = 0.30103 ~ log10(2) */

    /* s = x * 10^(8 - e10) lies in [1e8, 1e9) once e10 is right. */
    double s = scale10(x, 8 - e10);
    while (s >= 1e9) s = scale10(x, 8 - ++e10);
    while (s < 1e8) s = scale10(x, 8 - --e10);

    /* Round half to even, as printf does (exact ties only occur when s is exact). */
    uint32_t q = (uint32_t)s;
    const double rest = s - (double)q;
    if (rest > 0.5 || (rest == 0.5 && (q & 1u) != 0u)) ++q;
    if (q == 1000000000u) { /* 9.999999995 rounded up to 10.0 */
        q = 100000000u;
        ++e10;
    }

    fmt_digits(f, q / 100000000u, 1);
    fmt_char(f, '.');
    fmt_digits(f, q % 100000000u, 8);
    fmt_char(f, 'e');
    fmt_char(f, e10 < 0 ? '-' : '+');
    const uint32_t e10_abs = (uint32_t)(e10 < 0 ? -e10 : e10);
    fmt_digits(f, e10_abs, e10_abs >= 100u ? 3 : 2);
}
