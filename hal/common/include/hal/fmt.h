/*
 * Heap-free text formatting into a caller's buffer, for hal_log() lines. C99.
 * newlib's printf family is not an option on the target: it links the heap (and %f costs
 * about 10 KB more). Every function appends to the buffer, truncates rather than
 * overflows, and keeps it NUL-terminated.
 *
 *     char line[96];
 *     fmt_t f;
 *     fmt_init(&f, line, sizeof line);
 *     fmt_str(&f, "u0 = ");
 *     fmt_f32(&f, u[0]);
 *     hal_log(line);
 */
#ifndef HAL_FMT_H
#define HAL_FMT_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    char *buf;  /* caller's storage */
    size_t cap; /* its size in bytes, including the NUL */
    size_t len; /* characters written so far (excluding the NUL) */
} fmt_t;

/** Starts an empty string in buf[0..cap); cap 0 makes every append a no-op. */
void fmt_init(fmt_t *f, char *buf, size_t cap);

/** Appends one character. */
void fmt_char(fmt_t *f, char c);

/** Appends a NUL-terminated string. */
void fmt_str(fmt_t *f, const char *s);

/** Appends v in decimal, e.g. "4294967295". */
void fmt_u32(fmt_t *f, uint32_t v);

/** Appends v in decimal, zero-padded to at least min_digits (at most 10), e.g. "007". */
void fmt_u32_width(fmt_t *f, uint32_t v, int min_digits);

/** Appends v in decimal with a '-' when negative, e.g. "-2147483648". */
void fmt_i32(fmt_t *f, int32_t v);

/** Appends v as exactly 8 lowercase hex digits, no prefix, e.g. "0000abcd". */
void fmt_hex32(fmt_t *f, uint32_t v);

/** Appends the IEEE-754 bit pattern of v as 8 hex digits (exact, e.g. 1.0f: "3f800000"). */
void fmt_f32_bits(fmt_t *f, float v);

/** Appends v like printf("%.8e"): 9 significant digits, enough to round-trip any float,
 *  e.g. "-1.23456791e-03"; "inf", "-inf", "nan". Scales in double (software on the M4:
 *  for logging, not for the control loop), so near a rounding tie the 9th digit can be one
 *  off from a correctly rounded printf: 168 of all 2^32 floats, checked exhaustively
 *  against glibc; every float reads back as itself. For exact comparisons use
 *  fmt_f32_bits. */
void fmt_f32(fmt_t *f, float v);

#ifdef __cplusplus
}
#endif

#endif /* HAL_FMT_H */
