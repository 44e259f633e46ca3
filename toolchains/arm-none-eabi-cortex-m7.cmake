# Cortex-M7 with the double-precision FPU, emulated by QEMU's mps2-an500 board.
#   cmake -S . -B /tmp/b7 -DCMAKE_TOOLCHAIN_FILE=toolchains/arm-none-eabi-cortex-m7.cmake
set(DPC_TARGET_CPU cortex-m7)
set(DPC_TARGET_FPU fpv5-d16)
set(DPC_BOARD_INIT mps2-an500)
include("${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake")
