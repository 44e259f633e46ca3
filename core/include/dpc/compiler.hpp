// Code-generation hints for the real-time path, where the same arithmetic must compile
// to tight, branch-free, fully unrolled code on GCC's -O2 and -Os for Cortex-M.
//
//   DPC_UNROLL          before a loop with a compile-time trip count: unroll it fully.
//                       GCC at -O2/-Os does not, and a rolled loop over a small local
//                       array keeps that array in memory instead of in registers.
//   DPC_ALWAYS_INLINE   on the step's helpers: one frame for the whole step (small,
//                       known stack; no call overhead; locals stay in registers).
#pragma once

#if defined(__clang__)
#define DPC_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define DPC_UNROLL _Pragma("GCC unroll 32")
#else
#define DPC_UNROLL
#endif

#if defined(__GNUC__) || defined(__clang__)
#define DPC_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define DPC_ALWAYS_INLINE inline
#endif
