# cmake -DSIZE=<arm-none-eabi-size> -DLIB=<libdpc.a> -DIMAGES=<a.elf|b.elf> -P size_report.cmake
# Prints text/data/bss (Berkeley format) of the library, per object and in total, and of
# each image. In the images, bss includes the stack region.
function(run_size)
  execute_process(COMMAND "${SIZE}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  message("${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${SIZE} failed")
  endif()
endfunction()

string(REPLACE "|" ";" images "${IMAGES}")
run_size(-t "${LIB}")
run_size(${images})
