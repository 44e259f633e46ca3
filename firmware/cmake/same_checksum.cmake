# cmake -DEMULATOR=<a|b|c> -DELF=<image> -DSTATUS=<n> -DREFERENCE=<image> -DTIMEOUT=<s> -P same_checksum.cmake
# Runs both images under the emulator and fails unless ELF exits with STATUS, REFERENCE
# with 0, and both print the same "checksum XXXXXXXX" (the FNV-1a of every x(k) and u(k)):
# the two flew the same trajectory, bit for bit.
string(REPLACE "|" ";" emulator "${EMULATOR}")
function(run_for_checksum image expected_status out_checksum)
  execute_process(COMMAND ${emulator} "${image}" RESULT_VARIABLE status OUTPUT_VARIABLE output
                  ERROR_VARIABLE output TIMEOUT ${TIMEOUT})
  message("${image}:\n${output}")
  if(NOT status STREQUAL "${expected_status}")
    message(FATAL_ERROR "${image}: exit status '${status}', expected ${expected_status}")
  endif()
  if(NOT output MATCHES "checksum ([0-9a-f]+)")
    message(FATAL_ERROR "${image}: no checksum line")
  endif()
  set(${out_checksum} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()
run_for_checksum("${ELF}" "${STATUS}" image_checksum)
run_for_checksum("${REFERENCE}" 0 reference_checksum)
if(NOT image_checksum STREQUAL reference_checksum)
  message(FATAL_ERROR "checksum ${image_checksum} of ${ELF} differs from ${reference_checksum} of ${REFERENCE}")
endif()
message("same checksum ${image_checksum}")
