# Firmware images for QEMU's mps2 boards and their tests under the emulator
# (toolchains/arm-none-eabi-cortex-m7.cmake: mps2-an500, -cortex-m4.cmake: mps2-an386).
if(NOT DPC_BOARD MATCHES "^mps2-")
  message(STATUS "firmware: no board support for DPC_BOARD='${DPC_BOARD}'; no images")
  return()
endif()

include(cmake/Mps2Image.cmake)
add_subdirectory(board/mps2)

# smoke: libdpc on the target, timed with hal_cycle_counter(). A plain add_test of the
# image: the toolchain's CMAKE_CROSSCOMPILING_EMULATOR runs it under QEMU, and the guest's
# exit status is the test result.
mps2_add_image(smoke SOURCES app/smoke_main.c LIBRARIES dpc::dpc)
add_test(NAME smoke COMMAND smoke)
set_tests_properties(smoke PROPERTIES TIMEOUT 60 LABELS qemu
                     FAIL_REGULAR_EXPRESSION "FAULT:|assertion failed|abort[(][)] called")

# Deliberate faults: each must end in the fault report and BOARD_EXIT_FAULT (3), not in
# a hang or QEMU's own lockup abort; a failed assert() in BOARD_EXIT_ABORT (4).
mps2_add_image(fault_div0 SOURCES app/fault_main.c)
target_compile_definitions(fault_div0 PRIVATE FAULT_KIND=FAULT_DIV0)
mps2_add_qemu_test(fault_div0_reported fault_div0 STATUS 3
                   REGEX "FAULT: UsageFault.*CFSR=0x02000000.*DIVBYZERO.*PC=0x" TIMEOUT 30)

mps2_add_image(fault_bad_call SOURCES app/fault_main.c)
target_compile_definitions(fault_bad_call PRIVATE FAULT_KIND=FAULT_BAD_CALL)
mps2_add_qemu_test(fault_bad_call_reported fault_bad_call STATUS 3
                   REGEX "FAULT: UsageFault.*INVSTATE.*PC=0x00000100" TIMEOUT 30)

mps2_add_image(assert_fail SOURCES app/assert_main.c)
mps2_add_qemu_test(assert_fail_reported assert_fail STATUS 4
                   REGEX "assertion failed: zero == 1 [(].*assert_main[.]c:[0-9]+, main[)]" TIMEOUT 30)

# The SysTick-to-instruction factor that hal_cycle_counter() assumes, measured.
if(NOT HAL_MPS2_USE_DWT)
  mps2_add_image(systick_calibration SOURCES app/systick_calibration_main.c)
  mps2_add_qemu_test(systick_calibration systick_calibration
                     REGEX "short: .* tick: 40[.]000.*wrap: .*across a wrap: .* tick: 40[.]000" TIMEOUT 60)
endif()

# Sizes (text, data, bss) of libdpc.a per object and in total, and of every image. In
# the images, bss includes the stack region (MPS2_STACK_SIZE).
get_property(images GLOBAL PROPERTY MPS2_IMAGES)
set(image_files "")
foreach(image IN LISTS images)
  list(APPEND image_files "$<TARGET_FILE:${image}>")
endforeach()
list(JOIN image_files "|" image_files)
if(DPC_ARM_SIZE)
  set(size_command "${CMAKE_COMMAND}" "-DSIZE=${DPC_ARM_SIZE}" "-DLIB=$<TARGET_FILE:dpc>"
                   "-DIMAGES=${image_files}" -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/size_report.cmake")
  add_custom_target(size_report COMMAND ${size_command} DEPENDS dpc ${images} VERBATIM)
  add_test(NAME size_report COMMAND ${size_command})
endif()
