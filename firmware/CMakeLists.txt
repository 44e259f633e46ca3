# The flight-control loop, built for the host (against hal/host) and for the target, and
# the firmware images for QEMU's mps2 boards with their tests under the emulator
# (toolchains/arm-none-eabi-cortex-m7.cmake: mps2-an500, -cortex-m4.cmake: mps2-an386).

# Several targets here compile libdpc's sources themselves: its configuration for size too.
dpc_compile_configuration_for_size()

# fc_log: the report lines the loop and the deadline monitor share.
add_library(fc_log STATIC loop/fc_log.c)
target_include_directories(fc_log PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/loop")
target_link_libraries(fc_log PUBLIC hal::api PRIVATE hal::fmt)
dpc_set_warnings(fc_log)

# fc_loop: one source for host and target. It sees dpc.h and hal.h, nothing else.
add_library(fc_loop STATIC loop/fc_loop.cpp)
target_include_directories(fc_loop PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/loop")
target_link_libraries(fc_loop PUBLIC dpc::dpc hal::api fc_log PRIVATE hal::fmt)
dpc_set_warnings(fc_loop)

# fc_deadline: the deadline monitor of a timer-driven loop; it is fed times, so it builds
# (and cannot rot) on the host too.
add_library(fc_deadline STATIC loop/fc_deadline.c)
target_include_directories(fc_deadline PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/loop")
target_link_libraries(fc_deadline PUBLIC hal::api fc_log PRIVATE hal::fmt)
dpc_set_warnings(fc_deadline)

# fc_strict: libdpc, the airframe and the loop compiled together in plain IEEE evaluation
# order: no fused multiply-add (-ffp-contract=off) and no SIMD reordering of Eigen's sums
# (EIGEN_DONT_VECTORIZE). Built on host and target alike, the two compute the same bits,
# which is what the exact firmware-in-the-loop test checks. PUBLIC: the program's main,
# which evaluates the study's reference, is compiled the same way.
add_library(fc_strict STATIC ${DPC_C_API_SOURCES} ${PROJECT_SOURCE_DIR}/hal/sim/airframe.cpp
                             loop/fc_loop.cpp)
target_include_directories(fc_strict PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/loop")
target_include_directories(fc_strict PUBLIC "${PROJECT_SOURCE_DIR}/hal/sim/include")
target_link_libraries(fc_strict PUBLIC dpc::core dpc::sim hal::api fc_log PRIVATE hal::fmt)
target_compile_options(fc_strict PUBLIC -ffp-contract=off)
target_compile_definitions(fc_strict PUBLIC EIGEN_DONT_VECTORIZE DPC_PORTABLE_KERNELS)
dpc_set_warnings(fc_strict)

if(NOT CMAKE_CROSSCOMPILING)
  # The host stub programs: the same main as the target images, options on the command line.
  add_executable(fc_scenario_host app/fc_scenario_main.cpp)
  target_compile_definitions(fc_scenario_host PRIVATE FC_HOST)
  target_link_libraries(fc_scenario_host PRIVATE fc_loop hal::airframe hal::host hal::fmt)
  dpc_set_warnings(fc_scenario_host)
  add_executable(fc_scenario_host_strict app/fc_scenario_main.cpp)
  target_compile_definitions(fc_scenario_host_strict PRIVATE FC_HOST)
  target_link_libraries(fc_scenario_host_strict PRIVATE fc_strict hal::host hal::fmt)
  dpc_set_warnings(fc_scenario_host_strict)
  add_executable(fil_compare tools/fil_compare.cpp)
  dpc_set_warnings(fil_compare)
  return()
endif()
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

# switch_cost: what dpc_switch_config and dpc_state_switch cost on the target, with the
# stack they need (docs/switching.md).
mps2_add_image(switch_cost SOURCES app/switch_cost_main.c LIBRARIES dpc::dpc)
add_test(NAME switch_cost COMMAND switch_cost)
set_tests_properties(switch_cost PROPERTIES TIMEOUT 60 LABELS qemu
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

# ---------------------------------------------------------------------------------------
# The paper scenario through fc_loop on the target (firmware/app/fc_scenario_main.cpp,
# the host stub's main), one image per configuration.
function(fc_add_scenario_image name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "DEFINITIONS;LIBRARIES")
  mps2_add_image(${name} SOURCES app/fc_scenario_main.cpp LIBRARIES ${arg_LIBRARIES} hal::fmt)
  target_compile_definitions(${name} PRIVATE ${arg_DEFINITIONS})
endfunction()

set(fc_default_stack fc_loop hal::airframe)
fc_add_scenario_image(fc_scenario LIBRARIES ${fc_default_stack})
mps2_add_qemu_test(fc_scenario_proposed fc_scenario REGEX "steps 10000 rejected 0" TIMEOUT 120)
foreach(mode DOB_HOLD CORRECTED CLASSIC)
  string(TOLOWER "${mode}" lower)
  fc_add_scenario_image(fc_scenario_${lower} LIBRARIES ${fc_default_stack} DEFINITIONS FC_MODE=DPC_MODE_${mode})
  mps2_add_qemu_test(fc_scenario_${lower} fc_scenario_${lower} REGEX "steps 10000 rejected 0" TIMEOUT 120)
endforeach()
# Mode none diverges with the 0.3 s delay: float overflows and dpc_step says so.
fc_add_scenario_image(fc_scenario_none LIBRARIES ${fc_default_stack} DEFINITIONS FC_MODE=DPC_MODE_NONE)
mps2_add_qemu_test(fc_scenario_none fc_scenario_none STATUS 5
                   REGEX "rejected k=[0-9]+ status=-18 [(]step arithmetic overflowed" TIMEOUT 120)
fc_add_scenario_image(fc_scenario_continuous LIBRARIES ${fc_default_stack}
                      DEFINITIONS FC_PLANT_CONTINUOUS=1 FC_STEPS=2000)
mps2_add_qemu_test(fc_scenario_continuous fc_scenario_continuous REGEX "steps 2000 rejected 0" TIMEOUT 120)
# Fault drill: a NaN state at k = 500 is reported with its documented status, the safe
# command is applied and the loop carries on; the image ends with FC_EXIT_REJECTED (5).
fc_add_scenario_image(fc_fault_nan_state LIBRARIES ${fc_default_stack}
                      DEFINITIONS FC_INJECT_NAN_AT=500 FC_STEPS=1000)
mps2_add_qemu_test(fc_fault_nan_state fc_fault_nan_state STATUS 5
                   REGEX "rejected k=500 status=-15 [(]state x[(]k[)] holds a NaN or Inf; step rejected[)].*steps 1000 rejected 1 first_status -15 at 500"
                   TIMEOUT 60)

# The timer-driven loop (firmware/timed/fc_timed.h): TIMER0 at 100 Hz of a stated core
# clock starts each period, the core sleeps in WFI between them, and the deadline monitor
# reports. -icount sleep=off: the idle time is skipped, not slept, so the 10000 periods
# (100 s of flight) take the wall time of their work only.
if(DPC_TARGET_CPU STREQUAL "cortex-m7")
  set(FC_CORE_CLOCK_MHZ 216)  # an STM32H7-class M7
else()
  set(FC_CORE_CLOCK_MHZ 168)  # an STM32F4-class M4
endif()
add_library(fc_timed_loop STATIC timed/fc_timed.cpp)
target_include_directories(fc_timed_loop PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/timed")
target_link_libraries(fc_timed_loop PUBLIC fc_loop fc_deadline hal::airframe PRIVATE hal_mps2)
dpc_set_warnings(fc_timed_loop)
fc_add_scenario_image(fc_timed LIBRARIES fc_timed_loop ${fc_default_stack}
                      DEFINITIONS FC_TIMED FC_CORE_CLOCK_MHZ=${FC_CORE_CLOCK_MHZ})
mps2_add_qemu_test(fc_timed fc_timed SLEEP_OFF TIMEOUT 300
                   REGEX "period ${FC_CORE_CLOCK_MHZ}0000 instructions.*steps 10000 rejected 0.*deadline periods 10000 overruns 0 consecutive_max 0 late_starts 0 missed_ticks 0.*deadline tick spacing min ${FC_CORE_CLOCK_MHZ}0000 max ${FC_CORE_CLOCK_MHZ}0000.*deadline cpu share")

# fc_add_same_trajectory_test(<test> <image> <reference image> <status>): both fly the same
# x(k), u(k) bit for bit (the same checksum); <image> exits with <status>.
string(REPLACE ";shift=0;" ";shift=0,sleep=off;" fc_sleep_off_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
string(REPLACE ";" "|" fc_sleep_off_emulator "${fc_sleep_off_emulator}")
function(fc_add_same_trajectory_test test image reference status)
  add_test(NAME ${test}
           COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${fc_sleep_off_emulator}" "-DELF=$<TARGET_FILE:${image}>"
                   "-DREFERENCE=$<TARGET_FILE:${reference}>" "-DSTATUS=${status}" -DTIMEOUT=300
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/same_checksum.cmake")
  set_tests_properties(${test} PROPERTIES TIMEOUT 620 LABELS qemu)
endfunction()
# Driven by the timer, the loop flies the trajectory of the free-running fc_scenario.
fc_add_same_trajectory_test(fc_timed_same_trajectory fc_timed fc_scenario 0)

# Fault drills: the period of k = 500 burns 1.5 periods (an overrun; the next period starts
# late) or 2.5 periods (one tick is lost as well); a 5-sample sensor dropout at k = 700 is
# bridged by dpc_step_dropout. The reaction: the late command stands (the trajectory is
# that of fc_scenario_dropout, the same flight run free), the overrun, the late start and
# the missed tick are counted, and the run ends in FC_EXIT_OVERRUN (6).
set(fc_drill_definitions FC_STEPS=1000 FC_DROP_STATES_AT=700 FC_DROP_STATES=5)
fc_add_scenario_image(fc_scenario_dropout LIBRARIES ${fc_default_stack} DEFINITIONS ${fc_drill_definitions})
math(EXPR fc_burn_short "${FC_CORE_CLOCK_MHZ} * 15000")
math(EXPR fc_burn_long "${FC_CORE_CLOCK_MHZ} * 25000")
set(fc_missed_short 0)
set(fc_missed_long 1)
foreach(drill short long)
  set(image fc_timed_overrun_${drill})
  fc_add_scenario_image(${image} LIBRARIES fc_timed_loop ${fc_default_stack}
                        DEFINITIONS FC_TIMED FC_CORE_CLOCK_MHZ=${FC_CORE_CLOCK_MHZ} ${fc_drill_definitions}
                                    FC_BURN_AT=500 FC_BURN_INSTRUCTIONS=${fc_burn_${drill}})
  mps2_add_qemu_test(${image} ${image} SLEEP_OFF STATUS 6 TIMEOUT 120
                     REGEX "k=500 burns ${fc_burn_${drill}} instructions.*steps 1000 rejected 0 bridged 5.*deadline periods 1000 overruns 1 consecutive_max 1 late_starts 1 missed_ticks ${fc_missed_${drill}}.*deadline first overrun k=500 response")
  fc_add_same_trajectory_test(${image}_late_command ${image} fc_scenario_dropout 6)
endforeach()

# Two controllers in two contexts (one stepped in TIMER0's handler, one in thread mode
# under it) each compute the bits of a run alone.
mps2_add_image(isr_contexts SOURCES app/isr_contexts_main.cpp LIBRARIES dpc::dpc hal::fmt)
mps2_add_qemu_test(isr_contexts isr_contexts SLEEP_OFF TIMEOUT 120
                   REGEX "isr_contexts: isr steps 2000 match 1 thread steps 2000 match 1 preempted [1-9][0-9]* rejected 0")

# No static or global state in libdpc (so nothing shared between two controllers in two
# contexts), and the check of the check: it does find hal_mps2's SysTick wrap counter.
set(fc_state_check "${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_no_static_state.cmake")
add_test(NAME core_no_static_state
         COMMAND "${CMAKE_COMMAND}" "-DNM=${CMAKE_NM}" "-DLIB=$<TARGET_FILE:dpc>" -P "${fc_state_check}")
add_test(NAME core_no_static_state_check_finds_state
         COMMAND "${CMAKE_COMMAND}" "-DNM=${CMAKE_NM}" "-DLIB=$<TARGET_FILE:hal_mps2>" -DEXPECT=s_wraps
                 -P "${fc_state_check}")

# Constants in flash (docs/c-api.md, "Constants in flash"): a constants_dump image prints the bytes
# of a configuration's dpc_constants_t as computed on this target; at build time QEMU runs
# it and its output becomes a header (generated/<header>) defining
# DPC_FLASH_CONSTANTS_INITIALIZER, for a const object in the code region.
set(flash_constants_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
string(REPLACE ";" "|" dump_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
function(fc_add_flash_constants image header)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "DEFINITIONS")
  mps2_add_image(${image} SOURCES app/constants_dump_main.cpp LIBRARIES dpc::dpc hal::fmt)
  target_compile_definitions(${image} PRIVATE ${arg_DEFINITIONS})
  add_custom_command(OUTPUT "${flash_constants_dir}/${header}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${flash_constants_dir}"
    COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${dump_emulator}" "-DELF=$<TARGET_FILE:${image}>"
            "-DOUT=${flash_constants_dir}/${header}" -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/dump_constants.cmake"
    DEPENDS ${image} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/dump_constants.cmake"
    COMMENT "${image} under QEMU: ${header}"
    VERBATIM)
  add_custom_target(${image}_header ALL DEPENDS "${flash_constants_dir}/${header}")
endfunction()

# A design of one's own (docs/design.md, "Your own helicopter"): -DDPC_DESIGN_HEADER=design.h, a header
# dpc_design wrote, builds fc_design, the paper scenario flown with that configuration.
set(DPC_DESIGN_HEADER "" CACHE FILEPATH "Header written by dpc_design --header: builds the fc_design image and its QEMU test")
if(DPC_DESIGN_HEADER)
  if(NOT EXISTS "${DPC_DESIGN_HEADER}")
    message(FATAL_ERROR "DPC_DESIGN_HEADER: no such file '${DPC_DESIGN_HEADER}'")
  endif()
  fc_add_scenario_image(fc_design LIBRARIES ${fc_default_stack} DEFINITIONS "FC_DESIGN_HEADER=\"${DPC_DESIGN_HEADER}\"")
  mps2_add_qemu_test(fc_design fc_design REGEX "controller: dpc_design_config of .*steps 10000 rejected 0" TIMEOUT 120)
  # Its constants for flash: generated/dpc_design_constants.h.
  fc_add_flash_constants(constants_dump_design dpc_design_constants.h
                         DEFINITIONS "FC_DESIGN_HEADER=\"${DPC_DESIGN_HEADER}\"")
endif()

# The paper's configuration, and fc_flash_constants, which runs the split API on it from
# flash and checks it against dpc_step.
fc_add_flash_constants(constants_dump dpc_flash_constants.h)
mps2_add_image(fc_flash_constants SOURCES app/fc_flash_constants_main.cpp "${flash_constants_dir}/dpc_flash_constants.h"
               LIBRARIES ${fc_default_stack} hal::fmt)
target_include_directories(fc_flash_constants PRIVATE "${flash_constants_dir}")
mps2_add_qemu_test(fc_flash_constants fc_flash_constants
                   REGEX "flash constants: in_flash 1 bytes_equal 1 steps 2000 mismatches 0" TIMEOUT 120)

# The VFP (VLDM) horizon kernel computes the bits of the portable one.
mps2_add_image(kernel_check SOURCES app/kernel_check_main.cpp LIBRARIES dpc::core hal::fmt)
mps2_add_qemu_test(kernel_check kernel_check REGEX "kernel_check: runs 2800 mismatches 0" TIMEOUT 60)

# Firmware-in-the-loop equivalence against the host stub of the same loop: a host build
# of this source tree (the "host twin") runs fc_scenario_host{,_strict}; fil_compare
# checks the 2000 rows. Default build (fused multiply-add on the target): |dx| <= 1e-5.
# Strict build on both sides: bit-identical.
fc_add_scenario_image(fc_fil LIBRARIES ${fc_default_stack} DEFINITIONS FC_STEPS=2000 FC_LOG_ROWS=1)
fc_add_scenario_image(fc_fil_strict LIBRARIES fc_strict DEFINITIONS FC_STEPS=2000 FC_LOG_ROWS=1)

include(ExternalProject)
set(host_twin_dir "${CMAKE_BINARY_DIR}/host_twin")
ExternalProject_Add(host_twin
  SOURCE_DIR "${PROJECT_SOURCE_DIR}"
  BINARY_DIR "${host_twin_dir}"
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release -DDPC_MAX_DELAY=${DPC_MAX_DELAY} -DDPC_MAX_ORDER=${DPC_MAX_ORDER}
             -DDPC_BUILD_TESTS=OFF
  BUILD_COMMAND "${CMAKE_COMMAND}" --build "${host_twin_dir}" --target fc_scenario_host fc_scenario_host_strict fil_compare
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  USES_TERMINAL_BUILD ON)
add_custom_target(fil_images ALL DEPENDS host_twin fc_fil fc_fil_strict)

string(REPLACE ";" "|" fil_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
function(fc_add_fil_test test image host_program mode)
  add_test(NAME ${test}
           COMMAND "${CMAKE_COMMAND}" "-DHOST=${host_twin_dir}/firmware/${host_program}"
                   "-DHOST_ARGS=--steps|2000|--rows" "-DEMULATOR=${fil_emulator}" "-DELF=$<TARGET_FILE:${image}>"
                   "-DCOMPARE=${host_twin_dir}/firmware/fil_compare" "-DMODE=${mode}"
                   "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/${test}" -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/fil_check.cmake")
  set_tests_properties(${test} PROPERTIES TIMEOUT 400 LABELS qemu)
endfunction()
fc_add_fil_test(fil_equivalence_fused fc_fil fc_scenario_host "--tolerance|1e-5")
fc_add_fil_test(fil_equivalence_exact fc_fil_strict fc_scenario_host_strict "--exact")

# Sizes (text, data, bss) of libdpc.a per object and in total, and of every image. In
# the images, bss includes the stack region (MPS2_STACK_SIZE).
get_property(images GLOBAL PROPERTY MPS2_IMAGES)
set(image_files "")
foreach(image IN LISTS images)
  list(APPEND image_files "$<TARGET_FILE:${image}>")
endforeach()
list(JOIN image_files "|" image_files)
if(DPC_ARM_SIZE)
  add_library(dpc_sizeof_probe OBJECT tools/sizeof_probe.c)
  target_link_libraries(dpc_sizeof_probe PRIVATE dpc::dpc)
  set(size_command "${CMAKE_COMMAND}" "-DSIZE=${DPC_ARM_SIZE}" "-DNM=${CMAKE_NM}" "-DLIB=$<TARGET_FILE:dpc>"
                   "-DPROBE=$<TARGET_OBJECTS:dpc_sizeof_probe>" "-DIMAGES=${image_files}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/size_report.cmake")
  add_custom_target(size_report COMMAND ${size_command} DEPENDS dpc dpc_sizeof_probe ${images} VERBATIM)
  add_test(NAME size_report COMMAND ${size_command})
endif()

# ---------------------------------------------------------------------------------------
# Benchmark images (figures, not tests): exact instructions per dpc_step and friends at
# -O2 and -Os. sim_host/bench/run_bench.sh runs them; ctest runs a short version so that
# they cannot rot. The dynamic-Eigen baseline needs a heap: these images link one.
function(fc_add_bench_image name opt steps baseline_steps)
  mps2_add_image(${name} ALLOW_HEAP
    SOURCES bench/bench_main.cpp bench/exact_count.c bench/copy_words.c
            ${DPC_C_API_SOURCES} ${PROJECT_SOURCE_DIR}/hal/sim/airframe.cpp
    LIBRARIES dpc::core dpc::sim hal::fmt)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/bench" "${PROJECT_SOURCE_DIR}/sim_host/bench"
                                             "${PROJECT_SOURCE_DIR}/hal/sim/include")
  target_compile_options(${name} PRIVATE -${opt})
  target_compile_definitions(${name} PRIVATE BENCH_OPT="${opt}" BENCH_STEPS=${steps} BENCH_BASELINE_STEPS=${baseline_steps})
endfunction()
set(DPC_BENCH_STEPS 10000 CACHE STRING "Scenario samples per mode in the benchmark images")
fc_add_bench_image(bench_O2 O2 ${DPC_BENCH_STEPS} 300)
fc_add_bench_image(bench_Os Os ${DPC_BENCH_STEPS} 300)
fc_add_bench_image(bench_quick O2 200 40)

# For the flash and stack figures: libdpc's source at -Os, and at the default -O2 with
# GCC's stack usage (.su) and call graph (.ci) next to the object.
add_library(dpc_Os STATIC ${DPC_C_API_SOURCES})
target_link_libraries(dpc_Os PRIVATE dpc::core)
target_compile_options(dpc_Os PRIVATE -Os)
add_library(dpc_stack_usage OBJECT ${DPC_C_API_SOURCES})
target_link_libraries(dpc_stack_usage PRIVATE dpc::core)
target_compile_options(dpc_stack_usage PRIVATE -fstack-usage -fcallgraph-info=su)
# Never through ccache: on a cache hit it restores the object and the .su but not the .ci
# call graph, so the static stack figure would come from an older source.
set_target_properties(dpc_stack_usage PROPERTIES CXX_COMPILER_LAUNCHER "")
mps2_add_qemu_test(bench_quick bench_quick REGEX "selfcheck ok.*mode proposed steps 200 accepted 200.*bench done" TIMEOUT 300)
