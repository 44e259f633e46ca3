# cmake -DEMULATOR=<a|b|c> -DELF=<image> -DSTATUS=<n> [-DREGEX=<re>] -DTIMEOUT=<s> -P run_qemu.cmake
# Runs the image under the emulator, echoes its output, and fails unless the exit status
# is STATUS and the output (QEMU's stdout and stderr, where semihosting text goes)
# matches REGEX. ctest alone cannot require a particular nonzero status.
string(REPLACE "|" ";" emulator "${EMULATOR}")
execute_process(COMMAND ${emulator} "${ELF}"
                RESULT_VARIABLE status
                OUTPUT_VARIABLE output
                ERROR_VARIABLE output
                TIMEOUT ${TIMEOUT})
message("${output}")
if(NOT status STREQUAL "${STATUS}")
  message(FATAL_ERROR "exit status '${status}', expected ${STATUS}")
endif()
if(NOT "${REGEX}" STREQUAL "" AND NOT output MATCHES "${REGEX}")
  message(FATAL_ERROR "output does not match: ${REGEX}")
endif()
