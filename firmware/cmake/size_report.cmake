# cmake -DSIZE=<arm-none-eabi-size> -DNM=<arm-none-eabi-nm> -DLIB=<libdpc.a>
#       -DPROBE=<sizeof_probe object> -DIMAGES=<a.elf|b.elf> -P size_report.cmake
# Prints text/data/bss (Berkeley format) of the library, per object and in total, and of
# each image (in the images, bss includes the stack region); then sizeof and alignment of
# the C API's types as the target compiler lays them out, read from the probe object.
function(run_tool)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGV0} failed: ${out}")
  endif()
  set(tool_output "${out}" PARENT_SCOPE)
endfunction()

string(REPLACE "|" ";" images "${IMAGES}")
run_tool("${SIZE}" -t "${LIB}")
message("${tool_output}")
run_tool("${SIZE}" ${images})
message("${tool_output}")

run_tool("${NM}" -S "${PROBE}")
foreach(kind sizeof alignof)
  foreach(type dpc_t dpc_config_t dpc_telemetry_t dpc_constants_t dpc_state_t)
    if(tool_output MATCHES "[0-9a-f]+ ([0-9a-f]+) [A-Za-z] dpc_${kind}_${type}\n")
      math(EXPR bytes "0x${CMAKE_MATCH_1}")
      message("${kind}(${type}) = ${bytes} B")
    elseif(kind STREQUAL "sizeof")
      message(FATAL_ERROR "no dpc_${kind}_${type} in ${PROBE}:\n${tool_output}")
    endif()
  endforeach()
endforeach()
