# Cortex-M4F (single-precision FPU only: double is emulated in software), emulated by
# QEMU's mps2-an386 board.
#   cmake -S . -B /tmp/b4 -DCMAKE_TOOLCHAIN_FILE=toolchains/arm-none-eabi-cortex-m4.cmake
set(DPC_TARGET_CPU cortex-m4)
set(DPC_TARGET_FPU fpv4-sp-d16)
set(DPC_BOARD_INIT mps2-an386)
include("${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake")
