// Whether this build runs the hand-scheduled VFP kernels (horizon_kernel.hpp,
// constant_time_kernel.hpp): Cortex-M4/M7 single-precision FPU with fused multiply-add.
// They fuse their multiply-adds in assembly, as the compiler does anyway at its default
// -ffp-contract=fast; define DPC_PORTABLE_KERNELS to force the portable forms (an exact
// -ffp-contract=off build, as the firmware-in-the-loop test uses, must).
#pragma once

#if !defined(DPC_PORTABLE_KERNELS) && defined(__arm__) && defined(__thumb2__) && defined(__ARM_FP) && \
    (__ARM_FP & 4) && defined(__ARM_FEATURE_FMA)
#define DPC_ARMV7EM_SP_KERNEL 1
#else
#define DPC_ARMV7EM_SP_KERNEL 0
#endif
