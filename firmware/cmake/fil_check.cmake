# Firmware-in-the-loop equivalence: runs the host stub program and the target image of the
# same loop and scenario, then fil_compare on their row logs.
#   HOST      host program, then HOST_ARGS (|-separated)
#   EMULATOR  |-separated QEMU command line ending in -kernel;  ELF  the image
#   COMPARE   fil_compare;  MODE  "--exact" or "--tolerance|1e-5";  WORK  a scratch directory
string(REPLACE "|" ";" host_args "${HOST_ARGS}")
string(REPLACE "|" ";" emulator "${EMULATOR}")
string(REPLACE "|" ";" mode "${MODE}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${HOST}" ${host_args} OUTPUT_FILE "${WORK}/host.log" RESULT_VARIABLE host_rc TIMEOUT 120)
# Semihosting output arrives on QEMU's stderr.
execute_process(COMMAND ${emulator} "${ELF}" ERROR_FILE "${WORK}/target.log" OUTPUT_QUIET
                RESULT_VARIABLE target_rc TIMEOUT 300)
if(NOT host_rc EQUAL 0 OR NOT target_rc EQUAL 0)
  message(FATAL_ERROR "host exit ${host_rc}, target exit ${target_rc} (logs in ${WORK})")
endif()
execute_process(COMMAND "${COMPARE}" "${WORK}/host.log" "${WORK}/target.log" ${mode} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "host and target trajectories differ (logs in ${WORK})")
endif()
