# cmake -DEXE=<dpc_campaign> -DWORK=<dir> -DRUNS=<n> -P check_shards.cmake
# The short campaign of CI, run whole and as two shards on different thread counts, merged:
# the merge must give the whole run's files bit for bit (runs, tables and figure).
file(REMOVE_RECURSE "${WORK}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()
run("${EXE}" --runs ${RUNS} --out "${WORK}/whole")
run("${EXE}" --runs ${RUNS} --shard 1/2 --threads 1 --out "${WORK}/shard1")
run("${EXE}" --runs ${RUNS} --shard 0/2 --threads 2 --out "${WORK}/shard0")
run("${EXE}" merge --out "${WORK}/merged" "${WORK}/shard1" "${WORK}/shard0")
foreach(f runs.csv campaign.md campaign.csv campaign.json campaign.png)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${WORK}/whole/${f}" "${WORK}/merged/${f}" RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "merged ${f} differs from the whole campaign's")
  endif()
endforeach()
# a shard set with a run missing is refused, naming it
execute_process(COMMAND "${EXE}" merge --no-plots --out "${WORK}/partial" "${WORK}/shard1"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "the shards hold")
  message(FATAL_ERROR "an incomplete shard set was not refused: exit ${rc}, '${err}'")
endif()
file(READ "${WORK}/whole/campaign.md" table)
message("${table}")
