# mps2_add_image(<name> [ALLOW_HEAP] SOURCES <src>... [LIBRARIES <lib>...])
#
# One firmware image <name>.elf for the mps2 board: startup, linker script and heap ban
# come from board_mps2; a link map goes next to it. Registers the ctest <name>_no_heap
# (the nm check) and adds the image to the size report. Running it under QEMU is the
# caller's add_test(NAME ... COMMAND <name>): CMAKE_CROSSCOMPILING_EMULATOR prefixes it.
set(MPS2_CMAKE_DIR "${CMAKE_CURRENT_LIST_DIR}")

function(mps2_add_image name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "ALLOW_HEAP" "" "SOURCES;LIBRARIES")
  add_executable(${name} ${arg_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_link_libraries(${name} PRIVATE board_mps2 ${arg_LIBRARIES})
  target_compile_definitions(${name} PRIVATE "DPC_BOARD_NAME=\"${DPC_BOARD}\"")
  target_link_options(${name} PRIVATE "LINKER:-Map=$<TARGET_FILE_DIR:${name}>/${name}.map")
  dpc_set_warnings(${name})

  if(arg_ALLOW_HEAP)
    # Benchmark baselines only (dynamic-size Eigen): a heap, and no heap check.
    target_link_libraries(${name} PRIVATE mps2_bench_heap)
  else()
    target_link_libraries(${name} PRIVATE mps2_heap_ban)
    add_test(NAME ${name}_no_heap
             COMMAND "${CMAKE_COMMAND}" "-DNM=${CMAKE_NM}" "-DELF=$<TARGET_FILE:${name}>"
                     -P "${MPS2_CMAKE_DIR}/check_no_heap.cmake")
  endif()
  set_property(GLOBAL APPEND PROPERTY MPS2_IMAGES ${name})
endfunction()

# mps2_add_qemu_test(<test> <image> [SLEEP_OFF] [STATUS <n>] [REGEX <re>] [TIMEOUT <s>])
#
# Runs <image> under QEMU and passes iff QEMU's exit status (the guest's semihosting exit
# status) is STATUS (default 0) and, if given, the output matches REGEX. The QEMU command
# line is CMAKE_CROSSCOMPILING_EMULATOR, from the toolchain file; SLEEP_OFF adds
# -icount sleep=off, for images that idle in WFI: the idle virtual time is skipped instead
# of waited for in real time.
function(mps2_add_qemu_test test image)
  cmake_parse_arguments(PARSE_ARGV 2 arg "SLEEP_OFF" "STATUS;REGEX;TIMEOUT" "")
  if(NOT DEFINED arg_STATUS)
    set(arg_STATUS 0)
  endif()
  if(NOT DEFINED arg_TIMEOUT)
    set(arg_TIMEOUT 60)
  endif()
  # The emulator list travels as one |-separated argument: a ; would split it.
  set(emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
  if(arg_SLEEP_OFF)
    string(REPLACE ";shift=0;" ";shift=0,sleep=off;" emulator "${emulator}")
  endif()
  string(REPLACE ";" "|" emulator "${emulator}")
  add_test(NAME ${test}
           COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DELF=$<TARGET_FILE:${image}>"
                   "-DSTATUS=${arg_STATUS}" "-DREGEX=${arg_REGEX}" "-DTIMEOUT=${arg_TIMEOUT}"
                   -P "${MPS2_CMAKE_DIR}/run_qemu.cmake")
  # ctest's own limit is a backstop; run_qemu.cmake kills a hung QEMU first.
  math(EXPR backstop "${arg_TIMEOUT} + 10")
  set_tests_properties(${test} PROPERTIES TIMEOUT ${backstop} LABELS "qemu")
endfunction()
