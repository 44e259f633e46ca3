# Shared part of the arm-none-eabi toolchain files. The including file sets, before
# include():
#   DPC_TARGET_CPU    -mcpu value, e.g. cortex-m7
#   DPC_TARGET_FPU    -mfpu value, e.g. fpv5-d16
#   DPC_BOARD_INIT    QEMU machine that emulates the board, e.g. mps2-an500
# Options (-D on the first configure of a build tree):
#   DPC_TARGET_FP_CONTRACT  fast (default, GCC's: a*b+c may become one fused VFMA) or
#                           off (no fusion, and the portable horizon kernel instead of the
#                           VLDM one: float results then match an x86-64 host build with
#                           EIGEN_DONT_VECTORIZE bit for bit, at a cost in instructions)

# Bare metal: no OS, no dynamic loader, and the compiler cannot link an executable
# without our startup code and linker script, so try_compile builds static libraries.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# The MCU flags are part of the compiler command itself (CMake's documented way for
# options the compiler needs to work correctly): every compile, every link and every
# try_compile gets them, and a -DCMAKE_C_FLAGS=... on the command line cannot drop them.
# A link without them picks the wrong multilib of newlib/libgcc (or fails with "uses VFP
# register arguments").
set(_dpc_mcu -mcpu=${DPC_TARGET_CPU} -mthumb -mfpu=${DPC_TARGET_FPU} -mfloat-abi=hard)
set(CMAKE_C_COMPILER arm-none-eabi-gcc ${_dpc_mcu})
set(CMAKE_CXX_COMPILER arm-none-eabi-g++ ${_dpc_mcu})
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc ${_dpc_mcu})

# Libraries and headers come from the cross toolchain only; programs (qemu, nm, size) from
# the host. Packages from both: Eigen is header-only, so the host's copy is valid here.
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

# Which board and core this build is for, for CMake code that must tell M7 from M4.
set(DPC_BOARD "${DPC_BOARD_INIT}" CACHE STRING "Target board (the QEMU machine name)" FORCE)
set(DPC_TARGET_CPU "${DPC_TARGET_CPU}" CACHE STRING "Target core (-mcpu)" FORCE)
set(DPC_TARGET_FP_CONTRACT fast CACHE STRING "Floating-point contraction on the target: fast or off")
set_property(CACHE DPC_TARGET_FP_CONTRACT PROPERTY STRINGS fast off)

# Each function and object in its own section so --gc-sections drops what is unused.
# -fno-math-errno: nothing reads errno, and without it sqrtf() is a libm call that drags
# in newlib's reentrancy data instead of one VSQRT.
set(_dpc_common "-ffunction-sections -fdata-sections -fno-math-errno -ffp-contract=${DPC_TARGET_FP_CONTRACT}")
if(DPC_TARGET_FP_CONTRACT STREQUAL "off")
  # The VLDM horizon kernel fuses its multiply-adds in assembly: use the portable one.
  string(APPEND _dpc_common " -DDPC_PORTABLE_KERNELS")
endif()
# No exceptions/RTTI (code size, no unwinder), no guard locks for function statics (no
# threads), and static destructors are never registered (firmware never returns).
set(_dpc_cxx "-fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
# Our code must be warning-free on the target; Eigen arrives as a SYSTEM include (an
# imported target), so these do not apply to it. -Wdouble-promotion: on the M4 a double
# is a slow software routine, so every implicit float->double is reported.
set(_dpc_warn "-Wall -Wextra -Wdouble-promotion -Werror")

set(CMAKE_C_FLAGS_INIT "${_dpc_common} ${_dpc_warn}")
set(CMAKE_CXX_FLAGS_INIT "${_dpc_common} ${_dpc_cxx} ${_dpc_warn}")
# nano: the small newlib; nosys: stub syscalls (no semihosted libc I/O, which would
# allocate); our own startup replaces crt0; unused sections are dropped.
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nano.specs --specs=nosys.specs -nostartfiles -Wl,--gc-sections")

# Release is -O2 (CMake's GNU default is -O3, which grows code for little gain on an MCU).
# Cache entries set here win over the compiler module's defaults; -D on the command line
# still wins over these.
foreach(_lang C CXX ASM)
  set(CMAKE_${_lang}_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags used by the compiler during release builds")
endforeach()

# add_test(NAME x COMMAND <executable target>) runs the ELF under QEMU: ctest appends the
# ELF path after -kernel. -icount shift=0 makes emulated time one instruction per ns, so
# timing with SysTick is deterministic. Semihosting carries output (to QEMU's stderr) and
# the exit status (QEMU's exit code). -nographic: no window; -monitor none -serial null:
# nothing of QEMU's on stdio, so it neither reads the terminal nor switches it to raw mode
# (parallel ctest runs share one terminal).
find_program(DPC_QEMU_SYSTEM_ARM qemu-system-arm)
if(DPC_QEMU_SYSTEM_ARM)
  set(CMAKE_CROSSCOMPILING_EMULATOR
      "${DPC_QEMU_SYSTEM_ARM};-M;${DPC_BOARD_INIT};-cpu;${DPC_TARGET_CPU}"
      "-nographic;-monitor;none;-serial;null"
      "-semihosting-config;enable=on,target=native;-icount;shift=0;-kernel")
endif()

find_program(DPC_ARM_SIZE arm-none-eabi-size)
