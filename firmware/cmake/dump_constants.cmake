# cmake -DEMULATOR=<a|b|c> -DELF=<constants_dump image> -DOUT=<header> -P dump_constants.cmake
# Runs the constants_dump image under the emulator and writes the header it prints (the
# lines between its BEGIN and END markers) to OUT. Fails, naming the cause, if the image
# does not exit 0 or prints no header.
string(REPLACE "|" ";" emulator "${EMULATOR}")
execute_process(COMMAND ${emulator} "${ELF}" RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output
                TIMEOUT 60)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "constants_dump exited with ${status}:\n${output}")
endif()
string(FIND "${output}" "/* BEGIN dpc_flash_constants.h */\n" begin)
string(FIND "${output}" "/* END dpc_flash_constants.h */" end)
if(begin LESS 0 OR end LESS begin)
  message(FATAL_ERROR "constants_dump printed no header:\n${output}")
endif()
string(LENGTH "/* BEGIN dpc_flash_constants.h */\n" marker)
math(EXPR first "${begin} + ${marker}")
math(EXPR length "${end} - ${first}")
string(SUBSTRING "${output}" ${first} ${length} header)
file(WRITE "${OUT}" "${header}")
