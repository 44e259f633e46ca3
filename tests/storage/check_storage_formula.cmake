# DPC_STORAGE_BYTES (dpc.h) must hold the controller for every capacity the build options
# allow: compiles core/src/dpc.cpp (syntax and static_asserts only) with a generated
# dpc_build_config.h for each (DPC_MAX_DELAY, DPC_MAX_ORDER) pair in CASES, with either
# horizon form (DPC_HORIZON_DIRECT 0 and 1).
#   CXX  the C++ compiler;  SOURCE_DIR  the repository;  EIGEN  Eigen's include directory
#   WORK scratch directory;  CASES  "delay:order|delay:order|..."
string(REPLACE "|" ";" cases "${CASES}")
foreach(c IN LISTS cases)
  string(REPLACE ":" ";" pair "${c}")
  list(GET pair 0 delay)
  list(GET pair 1 order)
  foreach(direct 0 1)
    set(dir "${WORK}/d${delay}_r${order}_h${direct}/dpc")
    file(MAKE_DIRECTORY "${dir}")
    file(WRITE "${dir}/dpc_build_config.h"
         "#define DPC_MAX_DELAY ${delay}\n#define DPC_MAX_ORDER ${order}\n#define DPC_HORIZON_DIRECT ${direct}\n")
    execute_process(COMMAND "${CXX}" -std=c++17 -fsyntax-only -I "${WORK}/d${delay}_r${order}_h${direct}"
                            -I "${SOURCE_DIR}/core/include" -isystem "${EIGEN}" "${SOURCE_DIR}/core/src/dpc.cpp"
                    RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "DPC_MAX_DELAY=${delay} DPC_MAX_ORDER=${order} DPC_HORIZON_DIRECT=${direct} does not compile:\n${err}")
    endif()
    message(STATUS "DPC_MAX_DELAY=${delay} DPC_MAX_ORDER=${order} DPC_HORIZON_DIRECT=${direct}: fits")
  endforeach()
endforeach()
